#pragma once

#include <document/clip.h>

#include <QListWidget>

namespace kinema {

class Document;

// The clips of the document, in the order they were added; the current row
// is the selection's clip (the one the views show and Export writes).
class ClipList : public QListWidget {
    Q_OBJECT
public:
    explicit ClipList(Document& document, QWidget* parent = nullptr);

private:
    void rebuild();
    void followSelection();
    void itemChosen();

    Document& m_document;
};

}  // namespace kinema
