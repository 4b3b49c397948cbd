#pragma once

#include "../posetreefile.h"

#include <map>

namespace kinema::intern {

// The two halves of PoseTreeFile, one file each (treefilereader.cpp,
// treefilewriter.cpp), so neither grows past a readable size.
SpatialPoseTree readTreeFile(const std::string& path, const PoseTreeFile::ReadOptions& options);
void writeTreeFile(const SpatialPoseTree& tree, const std::string& path, const PoseTreeFile::WriteOptions& options);

// The files a write is about to put on disk (clean absolute path -> text),
// read as readTreeFile would read them from there, the root at `rootPath`:
// the writer's proof that what it writes reads back. Tree files come from
// `files` alone and clips from options.loadClip alone (the tree's own
// motions), so nothing on disk is read. Throws the reader's FormatError.
SpatialPoseTree readStagedTree(const std::map<std::string, std::string>& files, const std::string& rootPath,
                               const PoseTreeFile::ReadOptions& options);
PoseTreeFile::Staged stageTreeFiles(const SpatialPoseTree& tree, const std::string& path,
                                    const PoseTreeFile::WriteOptions& options);

}  // namespace kinema::intern
