#pragma once

#include "spatialposetree.h"

#include <formats/formaterror.h>
#include <posetree/posetreeexport.h>

#include <functional>
#include <optional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace kinema {

// Pose tree files: JSON, human readable, versioned.
//
//   {
//     "format": "kinema-posetree", "version": 1,
//     "frameTime": 0.0333, "joints": ["Hips", ...], "root": 0,
//     "clips": [{"path": "../mocap/walk.bvh"}],      relative to this file
//     "nodes": [
//       {"id": 0, "name": "walk", "dims": 2, "children": [1, 2],
//        "mask": ["LeftArm", "LeftForeArm"],           joint names; absent: all
//        "embedding": {"clip": 0, "firstFrame": 0, "rootPathFromClip": true},
//        "cursor": {"keys": [[t, x, y, z], ...], "timing": [[play, path], ...]},
//        "branches": [{"name": "e1", "mode": "interpolate", "from": 3, "to": 9,
//                      "cursor": {...}},
//                     {"name": "mix", ..., "sources": ["e1", "e2"]}],  a blend's
//        "targets": [
//          {"at": [x, y], "clip": 0, "frame": 12},      a clip's frame
//          {"at": [x, y], "pose": {"rotations": [[w, x, y, z], ...],
//                                  "translations": [[x, y, z], ...]}},
//          {"at": [x, y], "child": 1, "branch": "e1"}]}, a child's output
//       {"id": 2, "subtree": "arms.kptree.json"}]      a subtree in its own file
//   }
//
// Ids are labels local to one file (the tree numbers nodes as it reads
// them). A subtree file is a pose tree file of its own (its clips relative
// to it, its root the referring node), loaded recursively; a file that
// refers back to one being loaded is a cycle and refused. Explicit poses are
// written with the shortest decimal that reads back to the same double, so
// poses, positions and cursor keys round-trip bit for bit; a target whose
// pose is exactly its source clip frame is written as that reference.
//
// Tree files travel between people, and a subtree file may be someone
// else's: reading is a trust boundary. Refused with a FormatError naming the
// file, the line where there is one (a target's or a branch's own line for
// what is wrong with it), and what is wrong: JSON syntax, another format or
// version, wrong types, missing clips or subtree files, clips of another
// skeleton, poses of another layout, duplicate or dangling ids, nodes out of
// the tree, numbers beyond +-1e12 (positions, times, poses; the BVH reader's
// bound), coincident positions, cursor keys that do not increase, tracks
// longer than SpatialPoseTree::kMaxPlayFrames frames, branches outside their
// node's motion; subtree files that are absolute or lie outside the folder
// of the root tree file (by their path or through a symbolic link); files
// that are not regular files (a pipe, a device) or larger than 256 MiB,
// which are not opened for reading or read beyond the limit. Nothing is
// sized by a count the file claims. Clips are held to what is read rather
// than to where it is: a subtree file is written back when the tree is
// saved, a clip never is, and a shared tree's clips commonly live in a
// sibling folder (../mocap/walk.bvh) or, in a studio, at an absolute path
// that is the same on every machine (a mounted library). Refusing absolute
// clip paths would protect nothing, as enough ".." reach every folder an
// absolute path does. So a clip path, absolute or relative to the file that
// names it, is read only if it leads (links followed) to a regular file,
// not empty (the kernel's files under /proc claim a size of 0 and may never
// end), of at most 1 GiB, with an extension readMotion reads; all of it is
// checked before any loader opens the file.
class KINEMA_POSETREE_EXPORT PoseTreeFile {
public:
    static constexpr int kVersion = 1;
    static constexpr const char* kFormat = "kinema-posetree";
    // Nested subtree files and node levels beyond these are refused (deep
    // trees would exhaust the stack when evaluated).
    static constexpr int kMaxSubtreeDepth = 64;
    static constexpr int kMaxNodeDepth = 1000;
    // The largest magnitude of a number in a tree file (positions, times,
    // poses), the BVH reader's own bound: beyond it are typing errors or
    // corruption, and squares of such numbers (distances, quaternion
    // lengths) overflow.
    static constexpr double kMaxMagnitude = 1e12;

    struct ReadOptions {
        // Loads a clip from an absolute path; unset: readMotion (BVH by our
        // reader; FBX, glTF, Collada by Assimp). May throw FormatError.
        std::function<std::shared_ptr<const Motion>(const std::string& path)> loadClip;
        // The skeleton, when the caller has it: a tree file lists only its
        // joints' names and takes the skeleton from its clips, so a tree
        // without clips (kept in a project) needs it given. The file's joint
        // names and clips are checked against it.
        std::optional<Skeleton> skeleton;
    };
    // Clip paths in the tree are relative to the directory of `path` (those
    // of subtree files are rewritten to be so).
    static SpatialPoseTree read(const std::string& path, const ReadOptions& options);
    static SpatialPoseTree read(const std::string& path) { return read(path, ReadOptions{}); }

    struct WriteOptions {
        // The directory the tree's relative clip paths are relative to;
        // empty: the directory of the file written (right for a tree written
        // back beside the file it came from). Absolute clip paths are written
        // relative to each file.
        std::string clipBase;
    };
    // Writes `path` and every subtree file (PoseTreeNode::subtreeFile,
    // relative to the file that refers to it), all of them or none: each
    // text is checked first (numbers against the reader's bound, subtree
    // files inside the folder of `path`, one file per subtree) and read back
    // by the reader in memory, so what is written reads; then written to
    // temporaries that are renamed over the files once all are written.
    // Refused (nothing written, the old files as they were) with a
    // FormatError naming the value or the line the reader would refuse.
    static void write(const SpatialPoseTree& tree, const std::string& path, const WriteOptions& options);
    static void write(const SpatialPoseTree& tree, const std::string& path) { write(tree, path, WriteOptions{}); }

    // What write() would put on disk, checked and read back the same way,
    // but kept in memory (a project holds its trees' files): each file's
    // clean absolute path and text, and where each of the tree's clips is
    // (absolute, in the tree's clip order), which is the path a read of
    // the texts asks ReadOptions::loadClip for. `path` need not exist.
    struct Staged {
        std::vector<std::pair<std::string, std::string>> files;  // the root file first
        std::vector<std::string> clipPaths;
    };
    static Staged stage(const SpatialPoseTree& tree, const std::string& path, const WriteOptions& options);
    // Reads texts stage() made (or a project kept), the root at `rootPath`,
    // with every check of read(); nothing on disk is read but what
    // options.loadClip reads.
    static SpatialPoseTree readStaged(const std::map<std::string, std::string>& files, const std::string& rootPath,
                                      const ReadOptions& options);
};

}  // namespace kinema
