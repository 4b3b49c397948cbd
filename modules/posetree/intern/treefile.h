#pragma once

#include "../posetreefile.h"

namespace kinema::intern {

// The two halves of PoseTreeFile, one file each (treefilereader.cpp,
// treefilewriter.cpp), so neither grows past a readable size.
SpatialPoseTree readTreeFile(const std::string& path, const PoseTreeFile::ReadOptions& options);
void writeTreeFile(const SpatialPoseTree& tree, const std::string& path, const PoseTreeFile::WriteOptions& options);

}  // namespace kinema::intern
