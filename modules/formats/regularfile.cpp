#include "regularfile.h"

#include <algorithm>
#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kinema {

namespace {

// Closes the descriptor on every way out.
struct Descriptor {
    int fd;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

RegularFileRead failed(RegularFileRead::Outcome outcome, int error = 0, int64_t size = 0)
{
    RegularFileRead read;
    read.outcome = outcome;
    read.error = error;
    read.size = size;
    return read;
}

}  // namespace

FileStatus fileStatus(const std::string& path)
{
    struct stat status {};
    if (path.find('\0') != std::string::npos || ::stat(path.c_str(), &status) != 0)
        return {};
    if (!S_ISREG(status.st_mode))
        return {FileKind::Other, 0};
    return {FileKind::Regular, static_cast<int64_t>(status.st_size)};
}

RegularFileRead readRegularFile(const std::string& path, int64_t maxBytes)
{
    using Outcome = RegularFileRead::Outcome;
    if (path.find('\0') != std::string::npos)
        return failed(Outcome::Missing, ENOENT);
    // O_NONBLOCK: opening a pipe with no writer would wait for one. A
    // regular file reads as it always does.
    Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (file.fd < 0)
        return failed(errno == ENOENT ? Outcome::Missing : Outcome::CannotOpen, errno);
    struct stat status {};
    if (::fstat(file.fd, &status) != 0)
        return failed(Outcome::CannotRead, errno);
    if (!S_ISREG(status.st_mode))
        return failed(Outcome::NotRegular);
    const auto limit = static_cast<size_t>(std::max<int64_t>(maxBytes, 0));
    if (status.st_size > static_cast<off_t>(limit))
        return failed(Outcome::TooLarge, 0, static_cast<int64_t>(status.st_size));
    RegularFileRead read;
    read.outcome = Outcome::Read;
    std::string& text = read.text;
    text.resize(static_cast<size_t>(status.st_size) + 1);
    size_t used = 0;
    while (true) {
        if (used == text.size()) {
            if (text.size() > limit)
                return failed(Outcome::TooLarge, 0, static_cast<int64_t>(text.size()));
            text.resize(std::min(text.size() * 2, limit + 1));
        }
        const ssize_t got = ::read(file.fd, text.data() + used, text.size() - used);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            return failed(Outcome::CannotRead, errno);
        if (got == 0)
            break;
        used += static_cast<size_t>(got);
    }
    text.resize(used);
    return read;
}

}  // namespace kinema
