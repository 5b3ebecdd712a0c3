#pragma once

class QApplication;

namespace fm::ui {

// The editor's light theme: Fusion with a calm grey-blue palette and a little style sheet for
// docks, toolbars and the primary button.
void applyLightTheme(QApplication& app);

}  // namespace fm::ui
