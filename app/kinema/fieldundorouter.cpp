#include "fieldundorouter.h"

#include <QAbstractSpinBox>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>

namespace kinema {

namespace {

enum class History { None, Undo, Redo };

History historyKey(const QKeyEvent& key)
{
    if (key.matches(QKeySequence::Undo))
        return History::Undo;
    if (key.matches(QKeySequence::Redo))
        return History::Redo;
    // Ctrl+Y is Redo on Windows and in most animation tools; it is not in
    // QKeySequence::Redo on Linux.
    if (key.key() == Qt::Key_Y && (key.modifiers() & ~Qt::KeypadModifier) == Qt::ControlModifier)
        return History::Redo;
    return History::None;
}

bool inSpinBox(const QObject* object)
{
    for (; object; object = object->parent())
        if (qobject_cast<const QAbstractSpinBox*>(object))
            return true;
    return false;
}

}  // namespace

FieldUndoRouter::FieldUndoRouter(QObject* parent) : QObject(parent) {}

bool FieldUndoRouter::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ShortcutOverride)
        return false;
    const History history = historyKey(*static_cast<QKeyEvent*>(event));
    if (history == History::None)
        return false;
    bool toDocument = inSpinBox(watched);
    if (!toDocument)
        if (const auto* edit = qobject_cast<const QLineEdit*>(watched))
            toDocument = history == History::Undo ? !edit->isUndoAvailable() : !edit->isRedoAvailable();
    // Swallowing the override leaves it unaccepted, so the shortcut map goes
    // on to the menu action bound to the key.
    return toDocument;
}

}  // namespace kinema
