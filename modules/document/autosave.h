#pragma once

#include <document/documentexport.h>

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include <vector>

namespace kinema {

class Document;

// An autosave another session left behind when it crashed or was killed.
struct RecoverableAutosave {
    QString path;             // the autosaved project: ProjectFile::load reads it
    QString ownerFile;        // the session's owner record (removeRecoverable deletes both)
    QString projectFileName;  // the file the session had open; empty when it was untitled
    QDateTime savedAt;        // when the autosave was written (UTC)
    qint64 ownerPid = 0;
};

// Periodic autosave of one session's document into a folder of autosaves.
//
// Each session writes its own project file there (never one another session
// owns), only when the document changed since the last autosave and differs
// from what was last saved by the user, plus a small owner record: the
// process id, its start time (from /proc, so a recycled pid is not mistaken
// for the owner) and the boot id. findRecoverable() offers the autosaves
// whose owner is no longer running: a session that crashed or was killed.
// The application calls discard() on a clean quit; destroying an Autosave
// keeps the files (it cannot tell a clean quit from unwinding after an error).
class KINEMA_DOCUMENT_EXPORT Autosave : public QObject {
    Q_OBJECT
public:
    explicit Autosave(Document& document, const QString& folder = defaultFolder(), QObject* parent = nullptr);
    ~Autosave() override;

    // QStandardPaths::AppDataLocation + "/autosave".
    static QString defaultFolder();

    QString folder() const { return m_folder; }
    QString sessionPath() const { return m_dataPath; }  // this session's autosave (may not exist yet)
    int intervalSeconds() const { return m_intervalSeconds; }
    void setIntervalSeconds(int seconds);  // default 120; at least 1
    void start();
    void stop();
    bool isActive() const { return m_timer.isActive(); }

    // What a timer tick does: writes the document when it changed since the
    // last autosave and is modified; when it is no longer modified (the user
    // saved), removes the autosave, since the project file holds it all.
    // Returns false when a write failed (*error and failed() say why).
    bool saveNow(QString* error = nullptr);
    // Whether the next tick would write.
    bool hasUnsavedChanges() const;

    // Removes this session's autosave (clean quit, or the user saved).
    void discard();

    // Autosaves in `folder` whose owner process is gone, newest first.
    static std::vector<RecoverableAutosave> findRecoverable(const QString& folder = defaultFolder());
    // Deletes a candidate's files once it was recovered or declined.
    static bool removeRecoverable(const RecoverableAutosave& candidate);

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    void noteChange() { ++m_changes; }
    bool writeOwnerRecord(QString* error);

    Document& m_document;
    QString m_folder;
    QString m_dataPath;
    QString m_ownerPath;
    QTimer m_timer;
    int m_intervalSeconds = 120;
    quint64 m_changes = 0;
    quint64 m_savedChanges = 0;
    bool m_written = false;  // this session's files exist
};

}  // namespace kinema
