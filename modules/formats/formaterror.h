#pragma once

#include <formats/bvhexport.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace kinema {

namespace intern {
// "file:line: what" (no line when it is 0), the form compilers use, so
// editors and terminals turn it into a link.
inline std::string composeLocated(const std::string& file, int line, const std::string& what)
{
    // Appends rather than operator+ chains: GCC 12 at -O3 warns falsely
    // (-Wrestrict) on those.
    std::string text = file;
    if (line > 0)
        text.append(":").append(std::to_string(line));
    return text.append(": ").append(what);
}
}  // namespace intern

// A file that ends before the frames its header declares. Callers that can
// ask the user (the GUI) or were told to (kinema-cli --allow-truncated) read
// it again with truncation allowed, which keeps the complete frames.
struct Truncation {
    int completeFrames = 0;
    int64_t declaredFrames = 0;
};

// Why a file could not be read or written. `line` is 1-based, 0 when the
// problem has no line (a missing file, a binary format).
class KINEMA_BVH_EXPORT FormatError : public std::runtime_error {
public:
    // Cancelled: the caller's progress callback asked to stop.
    enum class Kind { BadInput, Io, Cancelled };

    FormatError(Kind kind, std::string file, int line, std::string what,
                std::optional<Truncation> truncation = std::nullopt)
        : std::runtime_error(intern::composeLocated(file, line, what)), m_kind(kind), m_file(std::move(file)),
          m_line(line), m_reason(std::move(what)), m_truncation(truncation)
    {
    }

    Kind kind() const { return m_kind; }
    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& reason() const { return m_reason; }
    // Set when the only thing wrong is that the file ends early (BadInput).
    const std::optional<Truncation>& truncation() const { return m_truncation; }

private:
    Kind m_kind;
    std::string m_file;
    int m_line;
    std::string m_reason;
    std::optional<Truncation> m_truncation;
};

// Something a reader accepted but the user should know about (a header that
// miscounts its frames, frames dropped from a truncated file).
struct FormatWarning {
    std::string file;
    int line = 0;
    std::string reason;

    std::string text() const { return intern::composeLocated(file, line, reason); }
};

}  // namespace kinema
