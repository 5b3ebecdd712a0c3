#pragma once

// The editor as the UI tests drive it: a main window in the light theme at 1280x800, shown,
// whose errors go to the status line instead of message boxes, used through its actions.
// A test class derives from it (besides QObject), calls showEditorWindow() in initTestCase and
// closeEditorWindow() in cleanupTestCase.
#include <QAction>
#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include "core/mesh/tri_mesh.h"
#include "ui/main_window.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/stepper.h"
#include "ui/style/theme.h"

namespace fm::test {

class EditorWindow {
 protected:
  ui::MainWindow* window_ = nullptr;

  // False if the window was never exposed.
  bool showEditorWindow() {
    QStandardPaths::setTestModeEnabled(true);
    ui::applyLightTheme(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    window_ = new ui::MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1280, 800);
    window_->show();
    return QTest::qWaitForWindowExposed(window_);
  }
  void closeEditorWindow() {
    delete window_;
    window_ = nullptr;
  }

  ui::Stepper& stepper() { return window_->stepper(); }
  ui::StepController& controller() { return stepper().controller(); }
  const TriMesh& steppedMesh() { return controller().operation().mesh(); }
  // Triggers the window's action of this object name, as its menu item or shortcut would; the
  // test fails if there is no such action or it is disabled.
  void trigger(const char* action) {
    QAction* a = window_->action(action);
    QVERIFY2(a, action);
    QVERIFY2(a->isEnabled(), action);
    a->trigger();
  }
};

}  // namespace fm::test
