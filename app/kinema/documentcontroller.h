#pragma once

#include "recentfiles.h"

#include <document/clip.h>

#include <QObject>
#include <QString>
#include <QStringList>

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

    bool newDocument(QWidget* parent);
    bool open(QWidget* parent);
    // A project (.kinema) replaces the document; any other file is imported
    // as a clip (File ▸ Open Recent, `kinema FILE`). Asks to save first when
    // a project replaces a modified document.
    bool openFile(QWidget* parent, const QString& path);
    bool openRecent(QWidget* parent, const QString& path);
    bool openProject(QWidget* parent, const QString& path);  // no save question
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
    QString askFileName(QWidget* parent, DialogMode mode, const QString& title, const QStringList& filters,
                        const QString& defaultSuffix, const QString& suggestion = {});
    void showError(QWidget* parent, const QString& title, const QString& text);
    ClipId exportedClip() const;

    Application& m_app;
    RecentFiles m_recent;
};

}  // namespace kinema
