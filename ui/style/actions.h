#pragma once

#include <QIcon>
#include <QKeySequence>
#include <QString>

class QAction;
class QObject;

namespace fm::ui {

// One of the editor's icons (resources/icons/NAME.svg).
QIcon icon(const char* name);

// An action whose tooltip and status tip name its shortcut, so the toolbar teaches the keyboard.
// No icon when iconName is null; the tip defaults to the text without '&' and the ellipsis.
QAction* makeAction(QObject* parent, const QString& objectName, const QString& text,
                    const char* iconName = nullptr, const QKeySequence& shortcut = {},
                    const QString& tip = {});

// A checkable action, checked or not.
QAction* makeToggle(QObject* parent, const QString& objectName, const QString& text, bool on,
                    const QString& tip);

}  // namespace fm::ui
