// Help: Keyboard Shortcuts lists the window's own actions with their keys and filters as one
// types; the User Guide is the README's editor sections, built in; after the dialog the keys go
// to the view again.
#include <QComboBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include "support/editor_window.h"
#include "ui/help/help_dialogs.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

class TestHelp : public QObject, private test::EditorWindow {
  Q_OBJECT

  // The visible rows' first two columns, "Action: keys".
  static QStringList visibleRows(const QTableWidget& table) {
    QStringList rows;
    for (int r = 0; r < table.rowCount(); ++r)
      if (!table.isRowHidden(r)) rows << table.item(r, 0)->text() + ": " + table.item(r, 1)->text();
    return rows;
  }

 private slots:
  void initTestCase() { QVERIFY(showEditorWindow()); }
  void cleanupTestCase() { closeEditorWindow(); }

  void shortcutsComeFromTheActions() {
    QStringList all;
    QStringList filtered;
    QTimer::singleShot(0, this, [&] {
      QWidget* dialog = QApplication::activeModalWidget();
      QVERIFY(dialog && dialog->objectName() == "shortcutsDialog");
      auto* table = dialog->findChild<QTableWidget*>("shortcutTable");
      all = visibleRows(*table);
      dialog->findChild<QLineEdit*>("shortcutFilter")->setText("save");
      filtered = visibleRows(*table);
      dialog->close();
    });
    // The keys elsewhere before the dialog: after it they go to the view.
    window_->findChild<QComboBox*>("colouringBox")->setFocus();
    window_->action("actionShortcuts")->trigger();
    const QString saveAs =
        "Save As: " +
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S).toString(QKeySequence::NativeText);
    QVERIFY2(all.contains(saveAs), qPrintable(all.join('\n')));
    // The stepper's actions are the window's too.
    QVERIFY2(
        all.contains("Step: " + QKeySequence(Qt::Key_Right).toString(QKeySequence::NativeText)),
        qPrintable(all.join('\n')));
    QVERIFY(filtered.contains(saveAs));
    QVERIFY(filtered.size() < all.size());
    for (const QString& row : filtered)
      QVERIFY2(row.contains("save", Qt::CaseInsensitive), qPrintable(row));
    // The window's focus widget (the window itself need not be active without a window manager).
    QCOMPARE(window_->focusWidget(), &window_->view());
  }

  void userGuideIsTheReadmesEditorSections() {
    const QString guide = userGuideMarkdown();
    QVERIFY(guide.startsWith("## The editor"));
    QVERIFY(guide.contains("\n## Stepping the front"));
    QVERIFY(!guide.contains("\n## Layout"));
    QVERIFY(!guide.contains("\n## Building"));
  }
};

QTEST_MAIN(TestHelp)
#include "test_help.moc"
