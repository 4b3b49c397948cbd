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

}  // namespace kinema
