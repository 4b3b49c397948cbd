#pragma once

#include <QObject>

namespace kinema {

// Lets Edit ▸ Undo and Redo (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) reach the
// document from every field. A focused QLineEdit claims those keys for its
// own text history (a ShortcutOverride it accepts), so after typing an angle
// and pressing Enter, Ctrl+Z silently undid nothing the user could see. An
// application-wide filter leaves the keys to the menu's actions when the
// focus is in a spin box (its value is committed on Enter: the document holds
// the edit) or in a text field with nothing of its own to undo or redo.
class FieldUndoRouter : public QObject {
    Q_OBJECT
public:
    explicit FieldUndoRouter(QObject* parent = nullptr);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace kinema
