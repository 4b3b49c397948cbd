#include "treefilecommit.h"

#include <formats/formaterror.h>

#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QString>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kinema::intern {

namespace {

[[noreturn]] void cannotWrite(const std::string& name, const std::string& why)
{
    throw FormatError(FormatError::Kind::Io, name, 0, "cannot write: " + why);
}

std::string systemError()
{
    return std::strerror(errno);
}

// What one save made, undone unless it completes.
class Transaction {
public:
    ~Transaction()
    {
        if (m_done)
            return;
        for (const std::string& temporary : m_temporaries)
            ::unlink(temporary.c_str());
        // Deepest first; rmdir leaves a folder that holds anything.
        for (auto it = m_folders.rbegin(); it != m_folders.rend(); ++it)
            ::rmdir(it->c_str());
    }

    // The folder of a file, made (with its missing parents) if needed.
    void makeFolder(const std::string& folder, const std::string& name)
    {
        std::vector<std::string> missing;
        for (QString at = QString::fromStdString(folder); !QFileInfo::exists(at);) {
            missing.push_back(at.toStdString());
            const QString up = QFileInfo(at).path();
            if (up == at)
                break;
            at = up;
        }
        for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
            if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
                cannotWrite(name, "cannot make the folder " + *it + ": " + systemError());
            m_folders.push_back(*it);
        }
    }

    // A new temporary beside `path`, holding `text`, synced and closed.
    std::string writeTemporary(const std::string& path, const std::string& name, const std::string& text)
    {
        const QFileInfo info(QString::fromStdString(path));
        struct stat existing {};
        const bool replaces = ::stat(path.c_str(), &existing) == 0;
        int fd = -1;
        std::string temporary;
        for (int attempt = 0; fd < 0; ++attempt) {
            temporary = (info.path() + "/." + info.fileName() + "." +
                         QString::number(QRandomGenerator::global()->generate64(), 36) + ".tmp")
                            .toStdString();
            fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && (errno != EEXIST || attempt > 16))
                cannotWrite(name, systemError());
        }
        m_temporaries.push_back(temporary);
        bool ok = !replaces || ::fchmod(fd, existing.st_mode & 07777) == 0;
        for (size_t written = 0; ok && written < text.size();) {
            const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
            if (n < 0 && errno == EINTR)
                continue;
            ok = n > 0;
            written += ok ? static_cast<size_t>(n) : 0;
        }
        // A full disk may only show when the data reaches it.
        ok = ok && ::fsync(fd) == 0;
        const std::string error = ok ? std::string() : systemError();
        if (::close(fd) != 0 && ok)
            cannotWrite(name, systemError());
        if (!ok)
            cannotWrite(name, error);
        return temporary;
    }

    // A temporary already renamed is gone from its name, so the cleanup
    // of a save that fails from here leaves it alone.
    void rename(size_t index, const std::string& path, const std::string& name)
    {
        if (::rename(m_temporaries[index].c_str(), path.c_str()) != 0)
            cannotWrite(name, systemError());
    }

    void complete() { m_done = true; }

private:
    std::vector<std::string> m_temporaries;
    std::vector<std::string> m_folders;
    bool m_done = false;
};

}  // namespace

void commitFiles(const std::vector<StagedFile>& files)
{
    Transaction transaction;
    for (const StagedFile& file : files) {
        transaction.makeFolder(QFileInfo(QString::fromStdString(file.writePath)).path().toStdString(), file.name);
        transaction.writeTemporary(file.writePath, file.name, file.text);
    }
    for (size_t i = 0; i < files.size(); ++i)
        transaction.rename(i, files[i].writePath, files[i].name);
    transaction.complete();
}

}  // namespace kinema::intern
