#include "relocation.h"

#include <synthesis/projection.h>

#include <algorithm>

namespace kinema {

std::string relocateWithLamp(SpatialPoseTree& tree, PoseTreeNodeId id, int target, const Eigen::Vector3d& to,
                             const std::vector<Eigen::Vector3d>& origin)
{
    const PoseTreeNode* node = tree.node(id);
    if (!node)
        return "there is no node " + std::to_string(id);
    const int count = static_cast<int>(node->targets.size());
    if (target < 0 || target >= count)
        return "node " + std::to_string(id) + " has no target " + std::to_string(target);
    if (static_cast<int>(origin.size()) != count)
        return "node " + std::to_string(id) + ": the drag began with " + std::to_string(origin.size()) +
               " targets, the node has " + std::to_string(count);
    if (!to.allFinite())
        return "node " + std::to_string(id) + ": target " + std::to_string(target) +
               " cannot move to a position that is not finite";
    // The markers LAMP places: own targets with explicit poses.
    std::vector<int> markers;
    for (int t = 0; t < count; ++t) {
        const PoseTarget& pt = node->targets[static_cast<size_t>(t)];
        if (pt.pose && pt.branch.empty())
            markers.push_back(t);
    }
    const auto dragged = std::find(markers.begin(), markers.end(), target);
    if (dragged == markers.end())
        return "node " + std::to_string(id) + ": target " + std::to_string(target) +
               " is fed by a child or belongs to a branch, and LAMP places only the node's own poses";
    const int dims = node->dims;
    std::vector<int> moved{target};
    std::vector<Eigen::Vector3d> positions{to};
    // LAMP needs a few control points to fit its map to (three, as the
    // keyframe layout uses): with fewer the others stay.
    if (markers.size() >= 4) {
        Motion poses(tree.skeleton(), static_cast<int>(markers.size()), tree.frameTime());
        for (size_t m = 0; m < markers.size(); ++m)
            poses.setPose(static_cast<int>(m), *node->targets[static_cast<size_t>(markers[m])].pose);
        const Eigen::MatrixXd features = poseFeatureMatrix(poses, PoseMetric::Positional);
        const int draggedColumn = static_cast<int>(dragged - markers.begin());
        const int controls = static_cast<int>(markers.size()) - 1;
        Eigen::MatrixXd controlData(features.rows(), controls);
        Eigen::MatrixXd before(dims, controls), after(dims, controls);
        for (size_t m = 0; m < markers.size(); ++m) {
            if (static_cast<int>(m) == draggedColumn)
                continue;
            // Controls: every other marker as the drag began, the dragged one
            // where it was and where it goes.
            int c = 0;
            for (size_t o = 0; o < markers.size(); ++o) {
                if (o == m)
                    continue;
                controlData.col(c) = features.col(static_cast<Eigen::Index>(o));
                const Eigen::Vector3d& was = origin[static_cast<size_t>(markers[o])];
                const Eigen::Vector3d& now = static_cast<int>(o) == draggedColumn ? to : was;
                before.col(c) = was.head(dims);
                after.col(c) = now.head(dims);
                ++c;
            }
            const Eigen::MatrixXd x = features.col(static_cast<Eigen::Index>(m));
            const Eigen::MatrixXd shift = lamp(x, controlData, after) - lamp(x, controlData, before);
            Eigen::Vector3d p = origin[static_cast<size_t>(markers[m])];
            p.head(dims) += shift.col(0);
            moved.push_back(markers[m]);
            positions.push_back(p);
        }
    }
    return tree.moveTargets(id, moved, positions);
}

}  // namespace kinema
