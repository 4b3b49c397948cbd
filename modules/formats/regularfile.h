#pragma once

#include <formats/bvhexport.h>

#include <cstdint>
#include <string>

namespace kinema {

// Files that may come from someone else (a clip a tree names, a tree file, an
// edit script) are read only when they are regular files: opening a pipe
// waits for a writer, a device such as /dev/zero never ends, and a folder
// has no bytes. Symbolic links are followed, as opening a file does. Plain
// std and POSIX in the BVH library (no Qt, no Assimp), so every reader above
// shares the one rule at little cost.

enum class FileKind { Missing, Regular, Other };

struct FileStatus {
    FileKind kind = FileKind::Missing;
    int64_t size = 0;  // of a Regular file
};

KINEMA_BVH_EXPORT FileStatus fileStatus(const std::string& path);

// How the readers say it, after the file's name.
inline constexpr const char* kNotRegularFile = "is not a regular file (a pipe, a device or a folder)";

// The bytes of a file, read only when it is a regular file of at most
// `maxBytes`. It is opened without blocking and checked once open, so a pipe
// put in its place after a fileStatus check is refused too; it is read up to
// one byte past the limit, so a file that grows while it is read is caught
// without reading it all. Nothing is sized by more than the limit.
struct RegularFileRead {
    enum class Outcome { Read, Missing, NotRegular, TooLarge, CannotOpen, CannotRead };
    Outcome outcome = Outcome::Missing;
    std::string text;  // Read
    int64_t size = 0;  // TooLarge: how large it is, at least
    int error = 0;     // CannotOpen, CannotRead: errno
};

KINEMA_BVH_EXPORT RegularFileRead readRegularFile(const std::string& path, int64_t maxBytes);

}  // namespace kinema
