#include "ui/style/theme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace fm::ui {

void applyLightTheme(QApplication& app) {
  app.setStyle(QStyleFactory::create("Fusion"));
  QPalette p;
  const QColor window(0xf3, 0xf5, 0xf8);
  const QColor text(0x1f, 0x29, 0x33);
  const QColor accent(0x00, 0x78, 0xd4);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, Qt::white);
  p.setColor(QPalette::AlternateBase, QColor(0xf6, 0xf8, 0xfa));
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, QColor(0xfb, 0xfc, 0xfd));
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::Highlight, accent);
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::ToolTipBase, QColor(0xff, 0xff, 0xf4));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, QColor(0x8a, 0x94, 0xa0));
  p.setColor(QPalette::Link, accent);
  p.setColor(QPalette::Mid, QColor(0xc8, 0xcf, 0xd6));
  p.setColor(QPalette::Dark, QColor(0xa0, 0xa8, 0xb2));
  p.setColor(QPalette::Disabled, QPalette::Text, QColor(0xa0, 0xa8, 0xb2));
  p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0xa0, 0xa8, 0xb2));
  p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0xa0, 0xa8, 0xb2));
  app.setPalette(p);

  app.setStyleSheet(R"(
    QMainWindow::separator { background: #dde2e8; width: 1px; height: 1px; }
    QDockWidget { font-weight: 600; color: #33414f; }
    QDockWidget::title { background: #e8ecf1; padding: 5px 8px; border-bottom: 1px solid #d5dbe2; }
    QDockWidget > QWidget { font-weight: normal; }
    QToolBar { background: #f3f5f8; border: none; spacing: 2px; padding: 3px; }
    QToolBar::separator { background: #d5dbe2; width: 1px; height: 1px; margin: 4px 5px; }
    QToolButton { border: 1px solid transparent; border-radius: 4px; padding: 3px; }
    QToolButton:hover { background: #e3ebf5; border-color: #c9d7e8; }
    QToolButton:checked { background: #d4e5f7; border-color: #8fb8e6; }
    QToolButton:pressed { background: #c4dbf3; }
    QPushButton { padding: 4px 12px; border: 1px solid #c3cbd4; border-radius: 4px; background: #fbfcfd; }
    QPushButton:hover { background: #eef3f8; }
    QPushButton:disabled { color: #a0a8b2; border-color: #dde2e8; }
    QPushButton#primaryButton { background: #0078d4; color: white; border-color: #006abc; font-weight: 600; }
    QPushButton#primaryButton:hover { background: #1085de; }
    QPushButton#primaryButton:disabled { background: #9cc3e6; border-color: #9cc3e6; color: #eef5fb; }
    QGroupBox { border: 1px solid #dde2e8; border-radius: 5px; margin-top: 14px; padding-top: 6px; }
    QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 3px; color: #52606d; font-weight: 600; }
    QStatusBar { background: #e8ecf1; border-top: 1px solid #d5dbe2; }
    QStatusBar QLabel { padding: 0 6px; color: #33414f; }
    QStatusBar QLabel#problemLabel { color: #c0262d; font-weight: 600; }
    QLabel#resultLabel { color: #52606d; }
    QLabel#summaryLabel { color: #33414f; }
    QProgressBar { border: none; background: #dde2e8; border-radius: 4px; }
    QProgressBar::chunk { background: #0078d4; border-radius: 4px; }
    QTableWidget, QListWidget, QUndoView { border: 1px solid #dde2e8; }
    QHeaderView::section { background: #eef1f5; border: none; border-bottom: 1px solid #dde2e8; padding: 3px 6px; }
  )");
}

}  // namespace fm::ui
