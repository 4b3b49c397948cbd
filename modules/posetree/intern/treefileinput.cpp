#include "treefileinput.h"

#include <formats/formaterror.h>
#include <formats/motionio.h>

#include <QDir>
#include <QFileInfo>
#include <QString>

#include <cstring>

namespace kinema::intern {

namespace {

[[noreturn]] void ioError(const std::string& name, const std::string& what)
{
    throw FormatError(FormatError::Kind::Io, name, 0, what);
}

std::string tooLarge()
{
    return "the file is larger than a pose tree file may be (" + std::to_string(kMaxTreeFileBytes >> 20) + " MiB)";
}

std::string formatList()
{
    std::string list;
    for (const std::string& format : readableFormats())
        list += (list.empty() ? "." : ", .") + format;
    return list;
}

bool inside(const QString& folder, const QString& path)
{
    return path == folder || path.startsWith(folder.endsWith('/') ? folder : folder + '/');
}

}  // namespace

std::string readTreeText(const std::string& absolutePath, const std::string& name)
{
    RegularFileRead read = readRegularFile(absolutePath, kMaxTreeFileBytes);
    using Outcome = RegularFileRead::Outcome;
    switch (read.outcome) {
    case Outcome::Read:
        break;
    case Outcome::Missing:
        ioError(name, "no such file");
    case Outcome::NotRegular:
        ioError(name, std::string(kNotRegularFile) + ", which a pose tree never reads");
    case Outcome::TooLarge:
        throw FormatError(FormatError::Kind::BadInput, name, 0, tooLarge());
    case Outcome::CannotOpen:
        ioError(name, "cannot open: " + std::string(std::strerror(read.error)));
    case Outcome::CannotRead:
        ioError(name, "cannot read: " + std::string(std::strerror(read.error)));
    }
    return std::move(read.text);
}

std::string clipFileProblem(const std::string& absolutePath)
{
    const FileStatus status = fileStatus(absolutePath);
    const std::string where = "(" + absolutePath + ")";
    if (status.kind == FileKind::Missing)
        return "not found (looked for " + absolutePath + ")";
    if (status.kind == FileKind::Other)
        return where + " " + kNotRegularFile + ", which a pose tree never reads";
    if (status.size == 0)
        return where + " is empty";
    if (status.size > kMaxClipFileBytes)
        return where + " is larger than a clip of a pose tree may be (" + std::to_string(kMaxClipFileBytes >> 20) +
               " MiB)";
    if (!canReadMotion(absolutePath))
        return where + " is not a motion file (" + formatList() + ")";
    return {};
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
