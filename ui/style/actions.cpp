#include "ui/style/actions.h"

#include <QAction>

namespace fm::ui {

QIcon icon(const char* name) {
  return QIcon(QStringLiteral(":/icons/%1.svg").arg(name));
}

QAction* makeAction(QObject* parent, const QString& objectName, const QString& text,
                    const char* iconName, const QKeySequence& shortcut, const QString& tip) {
  auto* a = new QAction(text, parent);
  a->setObjectName(objectName);
  if (iconName) a->setIcon(icon(iconName));
  if (!shortcut.isEmpty()) a->setShortcut(shortcut);
  QString tooltip =
      tip.isEmpty() ? QString(text).remove('&').remove(QStringLiteral("\u2026")) : tip;
  if (!shortcut.isEmpty())
    tooltip += QStringLiteral(" (%1)").arg(shortcut.toString(QKeySequence::NativeText));
  a->setToolTip(tooltip);
  a->setStatusTip(tooltip);
  return a;
}

QAction* makeToggle(QObject* parent, const QString& objectName, const QString& text, bool on,
                    const QString& tip) {
  auto* a = makeAction(parent, objectName, text, nullptr, {}, tip);
  a->setCheckable(true);
  a->setChecked(on);
  return a;
}

}  // namespace fm::ui
