#pragma once

#include <cstdint>
#include <string>

namespace kinema::intern {

// Pose tree files travel between people, and a tree's subtree files may be
// someone else's: these are the rules for which files a tree may name and
// how much of one is read, shared by the reader and the writer.

// Larger tree files are refused before they are read: a 49,000-frame clip
// embedded with explicit poses is about 120 MB, and the JSON document of a
// file takes a few times its size in memory.
inline constexpr int64_t kMaxTreeFileBytes = int64_t(256) << 20;

enum class FileKind { Missing, Regular, Other };
// What `path` names once symbolic links are followed: a pipe, a device or a
// folder is Other, which a tree never reads (a pipe blocks, /dev/zero never
// ends).
FileKind fileKind(const std::string& path);

// The bytes of a tree file that fileKind calls Regular, at most
// kMaxTreeFileBytes of them. Opened without blocking and checked again once
// open, so a pipe put in the file's place in between is refused too. Throws
// FormatError naming `name`.
std::string readTreeText(const std::string& absolutePath, const std::string& name);

// Empty when `path` lies inside `folder` (both absolute and clean), also once
// the symbolic links of the part of `path` that exists are resolved; else
// what is wrong, to follow the path's name in a message.
std::string outsideFolder(const std::string& folder, const std::string& path);

// Whether a path as a tree file gives it is absolute ("/x", "\x", "C:x").
bool isAbsoluteReference(const std::string& path);

}  // namespace kinema::intern
