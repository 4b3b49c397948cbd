#pragma once

#include <string>
#include <string_view>

namespace kinema::intern {

// A whole file as read-only bytes: mapped when the system allows it (a large
// clip is parsed straight from the page cache, with no copy), read into memory
// otherwise (pipes, special files, a failing mmap). Throws FormatError (Io).
class MappedFile {
public:
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::string_view text() const { return m_text; }
    bool isMapped() const { return m_mapping != nullptr; }

private:
    void* m_mapping = nullptr;
    size_t m_mappedSize = 0;
    std::string m_buffer;  // used only when the file could not be mapped
    std::string_view m_text;
};

}  // namespace kinema::intern
