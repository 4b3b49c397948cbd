#include "autosave.h"

#include "document.h"
#include "projectfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

#include <cerrno>
#include <csignal>
#include <unistd.h>

namespace kinema {

namespace {

constexpr const char* kOwnerFormat = "kinema-autosave";
constexpr int kOwnerVersion = 1;
constexpr const char* kOwnerSuffix = ".owner.json";

QByteArray readSmallFile(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.read(64 * 1024);
}

// The process's start time in clock ticks since boot: field 22 of
// /proc/PID/stat. With the pid it names a process uniquely for a boot, so
// a pid the kernel gave to a new process after a crash is not taken for the
// old session. Empty where /proc is not available. `state` gets field 3.
QString processStartTime(qint64 pid, char* state = nullptr)
{
    const QByteArray stat = readSmallFile(QStringLiteral("/proc/%1/stat").arg(pid));
    // The command name (field 2) is in parentheses and may hold spaces and
    // parentheses itself: the fields after it start after the last ')'.
    const qsizetype close = stat.lastIndexOf(')');
    if (close < 0)
        return {};
    const QList<QByteArray> fields = stat.mid(close + 1).simplified().split(' ');
    if (fields.size() < 20)
        return {};
    if (state && !fields[0].isEmpty())
        *state = fields[0][0];
    return QString::fromLatin1(fields[19]);
}

QString bootId()
{
    return QString::fromLatin1(readSmallFile(QStringLiteral("/proc/sys/kernel/random/boot_id")).trimmed());
}

bool ownerRunning(qint64 pid, const QString& startTime, const QString& boot)
{
    if (pid <= 0)
        return false;
    const QString currentBoot = bootId();
    if (!boot.isEmpty() && !currentBoot.isEmpty() && boot != currentBoot)
        return false;  // the machine restarted since: every owner is gone
    if (QFileInfo::exists(QStringLiteral("/proc/self/stat"))) {
        char state = 0;
        const QString now = processStartTime(pid, &state);
        if (now.isEmpty())
            return false;
        if (state == 'Z' || state == 'X')
            return false;  // killed, not yet reaped by its parent
        return startTime.isEmpty() || now == startTime;
    }
    // Without /proc: signal 0 only asks whether the pid exists.
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

Autosave::Autosave(Document& document, const QString& folder, QObject* parent)
    : QObject(parent), m_document(document), m_folder(folder)
{
    const QString base = QStringLiteral("session-%1-%2")
                             .arg(QCoreApplication::applicationPid())
                             .arg(QRandomGenerator::system()->generate64(), 16, 16, QLatin1Char('0'));
    m_dataPath = QDir(m_folder).filePath(base + QLatin1Char('.') + QLatin1String(ProjectFile::kSuffix));
    m_ownerPath = QDir(m_folder).filePath(base + QLatin1String(kOwnerSuffix));
    // A document that is already modified is written on the first tick.
    m_changes = 1;
    connect(&m_timer, &QTimer::timeout, this, [this] { saveNow(); });
    QUndoStack* stack = &m_document.undoStack();
    connect(stack, &QUndoStack::indexChanged, this, [this] { noteChange(); });
    connect(stack, &QUndoStack::cleanChanged, this, [this] { noteChange(); });
    connect(&m_document, &Document::changed, this, [this](const DocumentChange& change) {
        if (change.has(DocumentChange::Reset))
            noteChange();
    });
    connect(&m_document, &Document::fileNameChanged, this, [this] { noteChange(); });
    setIntervalSeconds(m_intervalSeconds);
}

Autosave::~Autosave() = default;

QString Autosave::defaultFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

void Autosave::setIntervalSeconds(int seconds)
{
    m_intervalSeconds = std::max(seconds, 1);
    m_timer.setInterval(m_intervalSeconds * 1000);
}

void Autosave::start()
{
    m_timer.start();
}

void Autosave::stop()
{
    m_timer.stop();
}

bool Autosave::hasUnsavedChanges() const
{
    return m_document.isModified() && m_changes != m_savedChanges;
}

bool Autosave::saveNow(QString* error)
{
    if (!m_document.isModified()) {
        // Everything is in the project file the user saved (or there is
        // nothing worth keeping): an autosave would only offer old news.
        if (m_written)
            discard();
        m_savedChanges = m_changes;
        return true;
    }
    if (m_changes == m_savedChanges)
        return true;
    QString message;
    if (!QDir().mkpath(m_folder)) {
        message = tr("Could not create the autosave folder %1.").arg(m_folder);
    } else if (ProjectFile::writeFile(m_dataPath, ProjectFile::encode(m_document), &message) &&
               writeOwnerRecord(&message)) {
        m_written = true;
        m_savedChanges = m_changes;
        emit saved(m_dataPath);
        return true;
    }
    if (error)
        *error = message;
    emit failed(message);
    return false;
}

bool Autosave::writeOwnerRecord(QString* error)
{
    const qint64 pid = QCoreApplication::applicationPid();
    const QJsonObject record{
        {QStringLiteral("format"), QLatin1String(kOwnerFormat)},
        {QStringLiteral("version"), kOwnerVersion},
        {QStringLiteral("pid"), pid},
        {QStringLiteral("startTime"), processStartTime(pid)},
        {QStringLiteral("bootId"), bootId()},
        {QStringLiteral("data"), QFileInfo(m_dataPath).fileName()},
        {QStringLiteral("project"), m_document.fileName()},
        {QStringLiteral("savedAt"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
    };
    return ProjectFile::writeFile(m_ownerPath, QJsonDocument(record).toJson(), error);
}

void Autosave::discard()
{
    QFile::remove(m_ownerPath);
    QFile::remove(m_dataPath);
    m_written = false;
}

std::vector<RecoverableAutosave> Autosave::findRecoverable(const QString& folder)
{
    std::vector<RecoverableAutosave> found;
    const QDir dir(folder);
    const QStringList owners = dir.entryList({QStringLiteral("*") + QLatin1String(kOwnerSuffix)}, QDir::Files);
    for (const QString& ownerName : owners) {
        const QString ownerPath = dir.filePath(ownerName);
        const QJsonObject record = QJsonDocument::fromJson(readSmallFile(ownerPath)).object();
        if (record.value(QStringLiteral("format")).toString() != QLatin1String(kOwnerFormat) ||
            record.value(QStringLiteral("version")).toInt() > kOwnerVersion)
            continue;
        const qint64 pid = record.value(QStringLiteral("pid")).toInteger();
        if (ownerRunning(pid, record.value(QStringLiteral("startTime")).toString(),
                         record.value(QStringLiteral("bootId")).toString()))
            continue;
        // The data file sits beside its record; a name with a path in it
        // would point elsewhere, so only a plain file name is accepted.
        const QString data = record.value(QStringLiteral("data")).toString();
        if (data.isEmpty() || data.contains(QLatin1Char('/')) || data.contains(QLatin1Char('\\')) || !dir.exists(data))
            continue;
        RecoverableAutosave candidate;
        candidate.path = dir.filePath(data);
        candidate.ownerFile = ownerPath;
        candidate.projectFileName = record.value(QStringLiteral("project")).toString();
        candidate.savedAt =
            QDateTime::fromString(record.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
        candidate.ownerPid = pid;
        found.push_back(candidate);
    }
    std::sort(found.begin(), found.end(),
              [](const RecoverableAutosave& a, const RecoverableAutosave& b) { return a.savedAt > b.savedAt; });
    return found;
}

bool Autosave::removeRecoverable(const RecoverableAutosave& candidate)
{
    const bool data = candidate.path.isEmpty() || QFile::remove(candidate.path) || !QFileInfo::exists(candidate.path);
    const bool owner =
        candidate.ownerFile.isEmpty() || QFile::remove(candidate.ownerFile) || !QFileInfo::exists(candidate.ownerFile);
    return data && owner;
}

}  // namespace kinema
