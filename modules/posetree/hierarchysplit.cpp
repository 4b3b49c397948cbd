#include "hierarchysplit.h"

#include "intern/treechecks.h"

#include <analysis/kmeans.h>
#include <analysis/posedistance.h>

#include <algorithm>
#include <cmath>

namespace kinema {

Eigen::VectorXd poseClusterFeatures(const Skeleton& skeleton, const Pose& pose, const Ground& ground)
{
    std::vector<Eigen::Vector3d> positions = forwardKinematics(skeleton, pose);
    const Eigen::Quaterniond root =
        pose.rotations.empty() ? Eigen::Quaterniond::Identity() : pose.rotations.front().normalized();
    PoseSpace space;
    space.rootAligned = true;
    space.scaleFree = true;
    PoseDistance::transformPositions(skeleton, positions, root, ground, space);
    const std::vector<double> weights = PoseDistance::hierarchyWeights(skeleton);
    Eigen::VectorXd features(3 * static_cast<Eigen::Index>(positions.size()));
    for (size_t p = 0; p < positions.size(); ++p) {
        const double w = p < weights.size() ? std::sqrt(weights[p]) : 1.0;
        features.segment<3>(3 * static_cast<Eigen::Index>(p)) = w * positions[p];
    }
    return features;
}

std::string splitNode(SpatialPoseTree& tree, PoseTreeNodeId id, int k, const HierarchySplitOptions& options,
                      std::vector<PoseTreeNodeId>* children)
{
    const PoseTreeNode* node = tree.node(id);
    if (!node)
        return "there is no node " + std::to_string(id) + " to split";
    const std::string where = "node " + std::to_string(id) + " (\"" + node->name + "\"): ";
    std::vector<int> movable;
    for (size_t t = 0; t < node->targets.size(); ++t)
        if (node->targets[t].pose && node->targets[t].branch.empty())
            movable.push_back(static_cast<int>(t));
    if (k < 1)
        return where + "cannot split into " + std::to_string(k) + " children";
    if (static_cast<int>(movable.size()) < k)
        return where + "cannot split " + std::to_string(movable.size()) + " poses into " + std::to_string(k) +
               " children";

    Ground ground;
    if (options.ground)
        ground = *options.ground;
    else if (!tree.clips().empty() && tree.clips().front().motion)
        ground = estimateGround(*tree.clips().front().motion);
    const Skeleton& skeleton = tree.skeleton();
    Eigen::MatrixXd features;
    for (size_t i = 0; i < movable.size(); ++i) {
        const Eigen::VectorXd f =
            poseClusterFeatures(skeleton, *node->targets[static_cast<size_t>(movable[i])].pose, ground);
        if (i == 0)
            features.resize(f.size(), static_cast<Eigen::Index>(movable.size()));
        features.col(static_cast<Eigen::Index>(i)) = f;
    }
    KMeansOptions kmeansOptions;
    kmeansOptions.seed = options.seed;
    const KMeansResult clusters = kMeans(features, k, kmeansOptions);
    if (clusters.labels.size() != movable.size())
        return where + "k-means gave no clustering";

    // Clusters in the order of their first target; k-means may cap k at the
    // number of distinct poses, so the count comes from the labels.
    std::vector<int> order;  // cluster label -> output position
    std::vector<std::vector<int>> members;
    {
        std::vector<int> position(
            static_cast<size_t>(*std::max_element(clusters.labels.begin(), clusters.labels.end()) + 1), -1);
        for (size_t i = 0; i < movable.size(); ++i) {
            const int label = clusters.labels[i];
            if (label < 0 || static_cast<size_t>(label) >= position.size())
                return where + "k-means gave a label out of range";
            if (position[static_cast<size_t>(label)] < 0) {
                position[static_cast<size_t>(label)] = static_cast<int>(members.size());
                members.emplace_back();
            }
            members[static_cast<size_t>(position[static_cast<size_t>(label)])].push_back(movable[i]);
        }
    }

    // Where the parent's new targets go, checked before anything changes so
    // a refusal leaves the tree as it was.
    std::vector<Eigen::Vector3d> centroids;
    for (const std::vector<int>& cluster : members) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int t : cluster)
            sum += node->targets[static_cast<size_t>(t)].at;
        centroids.push_back(sum / static_cast<double>(cluster.size()));
    }
    {
        std::vector<Eigen::Vector3d> positions;
        for (size_t t = 0; t < node->targets.size(); ++t)
            if (std::find(movable.begin(), movable.end(), static_cast<int>(t)) == movable.end())
                positions.push_back(node->targets[t].at);
        const int remaining = static_cast<int>(positions.size());
        positions.insert(positions.end(), centroids.begin(), centroids.end());
        const auto pair = intern::coincidentPair(positions, remaining, intern::coincidenceTolerance(positions));
        if (pair[0] >= 0)
            return where + "the centre of cluster " + std::to_string(pair[1] - remaining + 1) +
                   " coincides with another target of the node; move one of them first";
    }

    // Everything below is checked to succeed; the edits go through the
    // tree's API so its listener hears each of them.
    const std::string parentName = node->name;
    const int dims = node->dims;
    const JointMask mask = node->mask;
    std::vector<PoseTarget> moved;
    for (const PoseTarget& t : node->targets)
        moved.push_back(t);
    std::vector<PoseTreeNodeId> created;
    std::vector<PoseTarget> feeds;
    for (size_t c = 0; c < members.size(); ++c) {
        PoseTreeNodeId child = kNoPoseTreeNode;
        std::string problem = tree.addNode(parentName + "/" + std::to_string(c + 1), dims, id, &child);
        if (problem.empty() && !mask.empty())
            problem = tree.setMask(child, mask);
        std::vector<PoseTarget> targets;
        for (int t : members[c])
            targets.push_back(moved[static_cast<size_t>(t)]);
        if (problem.empty())
            problem = tree.addTargets(child, std::move(targets));
        if (problem.empty())
            problem = tree.setCursor(child, CursorTrack({0.0}, {centroids[c]}));
        if (!problem.empty()) {
            for (PoseTreeNodeId made : created)
                tree.removeNode(made);
            if (child != kNoPoseTreeNode)
                tree.removeNode(child);
            return where + problem;
        }
        created.push_back(child);
        PoseTarget feed;
        feed.at = centroids[c];
        feed.child = child;
        feeds.push_back(std::move(feed));
    }
    std::sort(movable.begin(), movable.end());
    for (auto it = movable.rbegin(); it != movable.rend(); ++it)
        tree.removeTarget(id, *it);
    const std::string problem = tree.addTargets(id, std::move(feeds));
    if (!problem.empty())
        return where + problem;  // not reached: the positions were checked above
    if (children)
        *children = created;
    return {};
}

}  // namespace kinema
