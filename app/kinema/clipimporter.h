#pragma once

#include <document/clip.h>
#include <formats/formaterror.h>

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>

class QWidget;

namespace kinema {

// Turns a motion file into a clip ready to add: the file is read, the clip's
// ground, joint limits and key poses computed (prepareClip), all off the GUI
// thread behind a cancellable progress dialog.
//
// BVH is read in this process by our own reader. Formats read through Assimp
// (FBX, glTF, GLB, Collada) are converted by `kinema-cli convert IN OUT.bvh`
// in a child process first, into a temporary folder: Assimp runs over
// untrusted files, and a crash or hang in it must cost the import, not the
// session. The child's exit code and stderr become the error message.
//
// A BVH file that ends before its declared frames is refused with its counts
// (Result::truncation), read here or by the child alike, so the caller can
// ask the user and import again with allowTruncated.
class ClipImporter {
    Q_DECLARE_TR_FUNCTIONS(ClipImporter)

public:
    struct Result {
        std::optional<Clip> clip;
        QString error;  // readable; empty on success and on cancel
        bool cancelled = false;
        // Set with `error` when the only problem is a file cut short.
        std::optional<Truncation> truncation;
        QStringList warnings;  // readable: what the reader accepted but the user should know
    };

    explicit ClipImporter(QWidget* parent) : m_parent(parent) {}

    Result import(const QString& path, bool allowTruncated = false);

    static bool canImport(const QString& path);
    static bool needsChildProcess(const QString& path);
    // For QFileDialog::setNameFilters.
    static QStringList nameFilters();

private:
    QWidget* m_parent;
};

}  // namespace kinema
