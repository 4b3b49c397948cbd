#include "treefileinput.h"

#include <formats/formaterror.h>

#include <QDir>
#include <QFileInfo>
#include <QString>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kinema::intern {

namespace {

[[noreturn]] void ioError(const std::string& name, const std::string& what)
{
    throw FormatError(FormatError::Kind::Io, name, 0, what);
}

const char* const kNotRegular = "is not a regular file (a pipe, a device or a folder), which a pose tree never reads";

std::string tooLarge()
{
    return "the file is larger than a pose tree file may be (" + std::to_string(kMaxTreeFileBytes >> 20) + " MiB)";
}

// Closes the descriptor on every way out.
struct Descriptor {
    int fd;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

bool inside(const QString& folder, const QString& path)
{
    return path == folder || path.startsWith(folder.endsWith('/') ? folder : folder + '/');
}

}  // namespace

FileKind fileKind(const std::string& path)
{
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0)
        return FileKind::Missing;
    return S_ISREG(status.st_mode) ? FileKind::Regular : FileKind::Other;
}

std::string readTreeText(const std::string& absolutePath, const std::string& name)
{
    if (absolutePath.find('\0') != std::string::npos)
        ioError(name, "no such file");
    // O_NONBLOCK: opening a pipe with no writer would wait for one. A
    // regular file reads as it always does.
    Descriptor file{::open(absolutePath.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (file.fd < 0)
        ioError(name,
                errno == ENOENT ? std::string("no such file") : "cannot open: " + std::string(std::strerror(errno)));
    struct stat status {};
    if (::fstat(file.fd, &status) != 0)
        ioError(name, "cannot read: " + std::string(std::strerror(errno)));
    if (!S_ISREG(status.st_mode))
        ioError(name, kNotRegular);
    if (status.st_size > kMaxTreeFileBytes)
        throw FormatError(FormatError::Kind::BadInput, name, 0, tooLarge());
    // Up to one byte past the limit, so a file that grew since fstat is
    // caught without reading it all.
    std::string text;
    text.resize(static_cast<size_t>(status.st_size) + 1);
    size_t used = 0;
    while (true) {
        if (used == text.size()) {
            if (text.size() > static_cast<size_t>(kMaxTreeFileBytes))
                throw FormatError(FormatError::Kind::BadInput, name, 0, tooLarge());
            text.resize(std::min(text.size() * 2, static_cast<size_t>(kMaxTreeFileBytes) + 1));
        }
        const ssize_t got = ::read(file.fd, text.data() + used, text.size() - used);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            ioError(name, "cannot read: " + std::string(std::strerror(errno)));
        if (got == 0)
            break;
        used += static_cast<size_t>(got);
    }
    text.resize(used);
    return text;
}

std::string outsideFolder(const std::string& folder, const std::string& path)
{
    const QString base = QString::fromStdString(folder);
    const QString target = QString::fromStdString(path);
    if (!inside(base, target))
        return "lies outside the folder of the tree file (" + folder + "); a tree's files must stay inside it";
    // The part that exists, with its links resolved, must stay inside too:
    // a link "parts" -> /etc would otherwise take a write there.
    QString existing = target;
    while (!QFileInfo::exists(existing) && !QFileInfo(existing).isSymLink() && existing != base) {
        const QString up = QFileInfo(existing).path();
        if (up == existing)
            break;
        existing = up;
    }
    const QString canonicalBase = QFileInfo(base).canonicalFilePath();
    const QString canonical = QFileInfo(existing).canonicalFilePath();
    // A dangling link resolves to nothing; where it points is not known, so
    // it is no place to read or write.
    if (canonical.isEmpty() || canonicalBase.isEmpty() || !inside(canonicalBase, canonical))
        return "leads outside the folder of the tree file (" + folder +
               ") through a symbolic link; a tree's files must stay inside it";
    return {};
}

bool isAbsoluteReference(const std::string& path)
{
    return !path.empty() && (path.front() == '/' || path.front() == '\\' || (path.size() > 1 && path[1] == ':') ||
                             QDir::isAbsolutePath(QString::fromStdString(path)));
}

}  // namespace kinema::intern
