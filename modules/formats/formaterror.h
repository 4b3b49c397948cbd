#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace kinema {

// Why a file could not be read or written. `line` is 1-based, 0 when the
// problem has no line (a missing file, a binary format).
class FormatError : public std::runtime_error {
public:
    // Cancelled: the caller's progress callback asked to stop.
    enum class Kind { BadInput, Io, Cancelled };

    FormatError(Kind kind, std::string file, int line, std::string what)
        : std::runtime_error(compose(file, line, what)), m_kind(kind), m_file(std::move(file)), m_line(line),
          m_reason(std::move(what))
    {
    }

    Kind kind() const { return m_kind; }
    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& reason() const { return m_reason; }

private:
    static std::string compose(const std::string& file, int line, const std::string& what)
    {
        // Appends rather than operator+ chains: GCC 12 at -O3 warns falsely
        // (-Wrestrict) on those.
        std::string text = file;
        if (line > 0)
            text.append(":").append(std::to_string(line));
        return text.append(": ").append(what);
    }

    Kind m_kind;
    std::string m_file;
    int m_line;
    std::string m_reason;
};

}  // namespace kinema
