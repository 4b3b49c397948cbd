#include "mappedfile.h"

#include "../formaterror.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kinema::intern {

namespace {

[[noreturn]] void throwIo(const std::string& path, const char* what, int error)
{
    throw FormatError(FormatError::Kind::Io, path, 0, std::string(what) + ": " + std::strerror(error));
}

// Closes the descriptor on every path out of the constructor, throws included.
struct Descriptor {
    int fd;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

}  // namespace

MappedFile::MappedFile(const std::string& path)
{
    Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (file.fd < 0)
        throwIo(path, "cannot open the file", errno);
    struct stat info {};
    if (::fstat(file.fd, &info) != 0)
        throwIo(path, "cannot read the file's status", errno);
    if (S_ISDIR(info.st_mode))
        throw FormatError(FormatError::Kind::Io, path, 0, "is a directory, not a file");

    if (S_ISREG(info.st_mode) && info.st_size > 0) {
        const size_t size = static_cast<size_t>(info.st_size);
        // MAP_POPULATE maps every page in one call: on a VM one fault per page costs
        // more than the parse of the page.
        void* mapping = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
        if (mapping != MAP_FAILED) {
            // The parse walks the file once from the front; read-ahead keeps
            // the page faults cheap (the advice values are not flags: two calls).
            ::madvise(mapping, size, MADV_SEQUENTIAL);
            ::madvise(mapping, size, MADV_WILLNEED);
            m_mapping = mapping;
            m_mappedSize = size;
            m_text = std::string_view(static_cast<const char*>(mapping), size);
            return;
        }
        m_buffer.reserve(size);
    }

    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(file.fd, chunk, sizeof chunk);
        if (n == 0)
            break;
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throwIo(path, "cannot read the file", errno);
        }
        m_buffer.append(chunk, static_cast<size_t>(n));
    }
    m_text = m_buffer;
}

MappedFile::~MappedFile()
{
    if (m_mapping)
        ::munmap(m_mapping, m_mappedSize);
}

}  // namespace kinema::intern
