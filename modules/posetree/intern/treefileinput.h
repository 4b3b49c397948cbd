#pragma once

#include <formats/regularfile.h>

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

// Larger clips are refused before they are read: a clip of
// SpatialPoseTree::kMaxPlayFrames frames (the longest track a tree plays) of
// a 31-joint skeleton is about 760 MB of BVH.
inline constexpr int64_t kMaxClipFileBytes = int64_t(1) << 30;

// The writer's name for the check (formats/regularfile.h): a pipe, a device
// or a folder is Other, which a tree never reads or writes over.
using kinema::FileKind;
inline FileKind fileKind(const std::string& path)
{
    return fileStatus(path).kind;
}

// Empty when the clip file `absolutePath` may be read; else what is wrong,
// to follow the clip's name in a message: it must be a regular file (links
// followed), not empty (the kernel's files under /proc claim a size of 0
// and may never end), at most kMaxClipFileBytes, in a format readMotion
// reads. Checked before any loader opens it.
std::string clipFileProblem(const std::string& absolutePath);

// The bytes of a tree file, a regular file of at most kMaxTreeFileBytes
// (readRegularFile). Throws FormatError naming `name`.
std::string readTreeText(const std::string& absolutePath, const std::string& name);

// Empty when `path` lies inside `folder` (both absolute and clean), also once
// the symbolic links of the part of `path` that exists are resolved; else
// what is wrong, to follow the path's name in a message.
std::string outsideFolder(const std::string& folder, const std::string& path);

// Whether a path as a tree file gives it is absolute ("/x", "\x", "C:x").
bool isAbsoluteReference(const std::string& path);

}  // namespace kinema::intern
