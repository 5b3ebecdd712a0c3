#pragma once

// The editor's docks: a panel in a scroll area, inside a dock with an objectName (so the window's
// saveState/restoreState keep it), added to `window` at `area`.
#include <QDockWidget>
#include <QFrame>
#include <QMainWindow>
#include <QScrollArea>

namespace fm::ui {

inline QDockWidget* addPanelDock(QMainWindow& window, const QString& objectName,
                                 const QString& title, QWidget* content, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, &window);
  dock->setObjectName(objectName);
  // Scrolls rather than holding the window to its contents' height on small screens.
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  dock->setWidget(scroll);
  dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea |
                        Qt::BottomDockWidgetArea);
  window.addDockWidget(area, dock);
  return dock;
}

}  // namespace fm::ui
