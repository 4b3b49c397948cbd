#include "posetreefile.h"

#include "intern/treefile.h"

namespace kinema {

SpatialPoseTree PoseTreeFile::read(const std::string& path, const ReadOptions& options)
{
    return intern::readTreeFile(path, options);
}

void PoseTreeFile::write(const SpatialPoseTree& tree, const std::string& path, const WriteOptions& options)
{
    intern::writeTreeFile(tree, path, options);
}

PoseTreeFile::Staged PoseTreeFile::stage(const SpatialPoseTree& tree, const std::string& path,
                                         const WriteOptions& options)
{
    return intern::stageTreeFiles(tree, path, options);
}

SpatialPoseTree PoseTreeFile::readStaged(const std::map<std::string, std::string>& files, const std::string& rootPath,
                                         const ReadOptions& options)
{
    return intern::readStagedTree(files, rootPath, options);
}

}  // namespace kinema
