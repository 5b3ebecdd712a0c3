#pragma once

class QString;
class QWidget;

namespace fm::ui {

// Help > Keyboard Shortcuts: every action of `window` that has a shortcut (its menu text, the
// shortcuts, what it does), listed from the actions themselves and filtered as one types.
void showShortcutsDialog(QWidget* window);

// Help > User Guide: the README's editor sections ("The editor" and "Stepping the front"), built
// into the program as a resource, in a browsable dialog.
void showUserGuide(QWidget* window);

// The README's editor sections as Markdown (empty if the resource is missing).
QString userGuideMarkdown();

}  // namespace fm::ui
