#pragma once

#include <QObject>

class QMainWindow;

namespace fm::ui {

// Keeps the titles of a main window's tabbed docks whole: Qt elides them ("Qu…", "Impr…") when a
// column is narrower than its tabs, as it is in a window smaller than the default one. The tab
// bars scroll instead, each tab as wide as its title. Applies to every dock tab bar the window
// makes, now and later (restoring a layout or tabbing a dock makes new ones).
class DockTabTitles : public QObject {
  Q_OBJECT

 public:
  explicit DockTabTitles(QMainWindow& window);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void keepWhole();

  QMainWindow& window_;
};

}  // namespace fm::ui
