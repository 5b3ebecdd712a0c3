#include "ui/help/help_dialogs.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QHeaderView>
#include <QLineEdit>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <algorithm>
#include <vector>

namespace fm::ui {

namespace {

QDialog* makeDialog(QWidget* window, const QString& title, const QString& objectName) {
  auto* dialog = new QDialog(window);
  dialog->setObjectName(objectName);
  dialog->setWindowTitle(title);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  return dialog;
}

void addCloseButton(QDialog* dialog, QVBoxLayout* layout) {
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  layout->addWidget(buttons);
}

}  // namespace

void showShortcutsDialog(QWidget* window) {
  struct Row {
    QString name;
    QString keys;
    QString tip;
  };
  std::vector<Row> rows;
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->shortcuts().isEmpty() || a->text().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    QString tip = a->statusTip().isEmpty() ? a->toolTip() : a->statusTip();
    if (tip == QString(a->text()).remove('&')) tip.clear();
    rows.push_back({QString(a->text()).remove('&').remove(QChar(0x2026)).trimmed(),
                    keys.join(QStringLiteral(", ")), tip});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return QString::localeAwareCompare(a.name, b.name) < 0;
  });
  rows.erase(
      std::unique(rows.begin(), rows.end(),
                  [](const Row& a, const Row& b) { return a.name == b.name && a.keys == b.keys; }),
      rows.end());

  QDialog* dialog = makeDialog(window, QDialog::tr("Keyboard Shortcuts"), "shortcutsDialog");
  auto* filter = new QLineEdit;
  filter->setObjectName("shortcutFilter");
  filter->setPlaceholderText(QDialog::tr("Search actions and keys"));
  filter->setClearButtonEnabled(true);
  auto* table = new QTableWidget(static_cast<int>(rows.size()), 3);
  table->setObjectName("shortcutTable");
  table->setHorizontalHeaderLabels(
      {QDialog::tr("Action"), QDialog::tr("Shortcut"), QDialog::tr("What it does")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const Row& row = rows[static_cast<size_t>(r)];
    table->setItem(r, 0, new QTableWidgetItem(row.name));
    table->setItem(r, 1, new QTableWidgetItem(row.keys));
    table->setItem(r, 2, new QTableWidgetItem(row.tip));
  }
  QObject::connect(filter, &QLineEdit::textChanged, table, [table](const QString& text) {
    for (int r = 0; r < table->rowCount(); ++r) {
      bool match = text.isEmpty();
      for (int c = 0; c < 3 && !match; ++c)
        match = table->item(r, c)->text().contains(text, Qt::CaseInsensitive);
      table->setRowHidden(r, !match);
    }
  });
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(filter);
  layout->addWidget(table, 1);
  addCloseButton(dialog, layout);
  dialog->resize(720, 560);
  filter->setFocus();
  dialog->exec();
}

QString userGuideMarkdown() {
  QFile file(QStringLiteral(":/guide/README.md"));
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
  const QString readme = QString::fromUtf8(file.readAll());
  // From "## The editor" to the next section that is not the editor's.
  const qsizetype start = readme.indexOf(QStringLiteral("\n## The editor"));
  if (start < 0) return {};
  qsizetype end = start;
  while (true) {
    end = readme.indexOf(QStringLiteral("\n## "), end + 1);
    if (end < 0 || !readme.mid(end, 30).startsWith(QStringLiteral("\n## Stepping"))) break;
  }
  return readme.mid(start + 1, end < 0 ? -1 : end - start - 1);
}

void showUserGuide(QWidget* window) {
  QDialog* dialog = makeDialog(window, QDialog::tr("FrontMesh User Guide"), "userGuideDialog");
  auto* browser = new QTextBrowser;
  browser->setObjectName("userGuide");
  browser->setOpenExternalLinks(true);
  const QString guide = userGuideMarkdown();
  if (guide.isEmpty())
    browser->setPlainText(QDialog::tr("The user guide is missing from this build."));
  else
    browser->setMarkdown(guide);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(browser, 1);
  addCloseButton(dialog, layout);
  dialog->resize(820, 720);
  dialog->exec();
}

}  // namespace fm::ui
