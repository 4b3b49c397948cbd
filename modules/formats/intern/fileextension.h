#pragma once

#include <algorithm>
#include <cctype>
#include <string>

namespace kinema::intern {

// The extension of a path's last component, lower case, without the dot;
// empty when there is none. Formats are chosen by it, case-insensitively.
inline std::string lowerExtension(const std::string& path)
{
    const size_t slash = path.find_last_of("/\\");
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace kinema::intern
