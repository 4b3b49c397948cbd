#pragma once

#include "../formaterror.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace kinema::intern {

struct FilePiece {
    const void* data;
    std::size_t size;
};

// Writes a whole file from pieces in order (a GLB's header, JSON and binary
// chunk straight from where they are, without joining them in memory first),
// reporting a failure to create, write or close it (a full disk may show only
// at fclose) as FormatError::Kind::Io with the reason.
inline void writeWholeFile(const std::string& path, const std::vector<FilePiece>& pieces)
{
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        throw FormatError(FormatError::Kind::Io, path, 0, std::string("cannot create the file: ") + std::strerror(errno));
    int writeError = 0;
    for (const FilePiece& piece : pieces)
        if (writeError == 0 && piece.size > 0 && std::fwrite(piece.data, 1, piece.size, file) != piece.size)
            writeError = errno ? errno : EIO;
    if (std::fclose(file) != 0 && writeError == 0)
        writeError = errno ? errno : EIO;
    if (writeError != 0)
        throw FormatError(FormatError::Kind::Io, path, 0, std::string("cannot write the file: ") + std::strerror(writeError));
}

} // namespace kinema::intern
