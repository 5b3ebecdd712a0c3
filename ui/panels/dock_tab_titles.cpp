#include "ui/panels/dock_tab_titles.h"

#include <QEvent>
#include <QMainWindow>
#include <QTabBar>

namespace fm::ui {

DockTabTitles::DockTabTitles(QMainWindow& window) : QObject(&window), window_(window) {
  window.installEventFilter(this);
  keepWhole();
}

bool DockTabTitles::eventFilter(QObject* watched, QEvent* event) {
  // The window's layout sets a new tab bar's elide mode after making it; by the time the bar is
  // polished (before it is first shown) that is done.
  if (watched == &window_ && event->type() == QEvent::ChildPolished) keepWhole();
  return QObject::eventFilter(watched, event);
}

void DockTabTitles::keepWhole() {
  for (QTabBar* bar : window_.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
    if (bar->elideMode() == Qt::ElideNone) continue;
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
}

}  // namespace fm::ui
