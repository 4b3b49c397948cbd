#pragma once

#include "recentfiles.h"
#include "treefiles.h"

#include <document/clip.h>

#include <QObject>

#include <QString>
#include <QStringList>
#include <optional>

class QWidget;

namespace kinema {

class Application;

// The File menu's work for every window of a session: new, open, import,
// save, export, edit scripts, recent files, and the "save changes?" question.
// Each operation takes the window it was asked from (dialogs are parented to
// it) and returns whether it happened; failures are shown to the user in a
// message box that says what is wrong and what was left untouched.
class DocumentController : public QObject {
    Q_OBJECT
public:
    explicit DocumentController(Application& application);

    RecentFiles& recentFiles() { return m_recent; }
    PoseTreeFiles& trees() { return m_trees; }

    bool newDocument(QWidget* parent);
    // File ▸ Open and Open Recent: a project, or a clip in any format Kinema
    // reads, replaces the document (after the save question).
    bool open(QWidget* parent);
    bool openRecent(QWidget* parent, const QString& path);
    // `kinema FILE`: a project as Open; a clip is imported (an undoable step
    // that the autosave keeps, and that joins recovered work).
    bool openFile(QWidget* parent, const QString& path);
    bool openProject(QWidget* parent, const QString& path);  // no save question
    // A project, a pose tree or a clip by its kind, replacing the document
    // (no save question).
    bool openAny(QWidget* parent, const QString& path);
    // A new document of the clip alone, unmodified and named by the clip's
    // file (no save question).
    bool openClip(QWidget* parent, const QString& path);
    // Opens the bundled sample walk as an unmodified, untitled document.
    bool openSample(QWidget* parent);

    bool importClip(QWidget* parent);
    // Adds the clip as an undoable command (so the document is modified).
    bool importFile(QWidget* parent, const QString& path);

    bool save(QWidget* parent);
    bool saveAs(QWidget* parent);
    bool saveProject(QWidget* parent, const QString& path);

    bool exportClip(QWidget* parent);
    bool exportClipTo(QWidget* parent, ClipId clip, const QString& path);

    bool saveEditScript(QWidget* parent);
    bool saveEditScriptTo(QWidget* parent, const QString& path);

    // Save / Discard / Cancel when the document has unsaved changes; true when
    // the caller may go on (saved, discarded, or nothing to save).
    bool maybeSave(QWidget* parent);

signals:
    // A short note for the windows' status bars ("Saved walk.kinema").
    void statusMessage(const QString& message);

private:
    enum class DialogMode { Open, Save };
    // The clip of a file for Open or Import; a truncated file's complete
    // frames when the user agrees. Shows what went wrong; sets `warnings`.
    std::optional<Clip> readClip(QWidget* parent, const QString& path, const QString& title, QStringList* warnings);
    void reportDone(const QString& done, const QStringList& warnings);
    QString askFileName(QWidget* parent, DialogMode mode, const QString& title, const QStringList& filters,
                        const QString& defaultSuffix, const QString& suggestion = {});
    void showError(QWidget* parent, const QString& title, const QString& text);
    ClipId exportedClip() const;

    Application& m_app;
    RecentFiles m_recent;
    PoseTreeFiles m_trees;
};

}  // namespace kinema
