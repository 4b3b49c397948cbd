#include "relocation.h"

#include <synthesis/projection.h>

#include <algorithm>

namespace kinema {

CursorTrack carriedPath(const CursorTrack& path, const std::vector<Eigen::Vector3d>& origin,
                        const std::vector<Eigen::Vector3d>& now)
{
    if (path.empty() || origin.size() != now.size())
        return path;
    // Targets by position, so each key finds the one it sits on in log time
    // (an embedded path has a key per frame and a target per frame).
    std::vector<int> byPosition(origin.size());
    for (size_t t = 0; t < origin.size(); ++t)
        byPosition[t] = static_cast<int>(t);
    auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    };
    std::sort(byPosition.begin(), byPosition.end(),
              [&](int a, int b) { return less(origin[static_cast<size_t>(a)], origin[static_cast<size_t>(b)]); });
    const std::vector<Eigen::Vector3d>& keys = path.positions();
    const size_t count = keys.size();
    std::vector<int> pinnedTo(count, -1);
    bool anyMoved = false;
    for (size_t k = 0; k < count; ++k) {
        const auto found =
            std::lower_bound(byPosition.begin(), byPosition.end(), keys[k],
                             [&](int t, const Eigen::Vector3d& p) { return less(origin[static_cast<size_t>(t)], p); });
        if (found != byPosition.end() && origin[static_cast<size_t>(*found)] == keys[k]) {
            pinnedTo[k] = *found;
            anyMoved = anyMoved || now[static_cast<size_t>(*found)] != keys[k];
        }
    }
    if (!anyMoved)
        return path;
    const std::vector<double>& times = path.times();
    std::vector<Eigen::Vector3d> carried(keys);
    size_t previous = count;  // the last pinned key before k, count when none
    for (size_t k = 0; k < count; ++k) {
        if (pinnedTo[k] >= 0) {
            carried[k] = now[static_cast<size_t>(pinnedTo[k])];
            previous = k;
            continue;
        }
        size_t next = k + 1;
        while (next < count && pinnedTo[next] < 0)
            ++next;
        auto shift = [&](size_t pinned) {
            return Eigen::Vector3d(now[static_cast<size_t>(pinnedTo[pinned])] - keys[pinned]);
        };
        if (previous == count && next == count)
            continue;
        if (previous == count)
            carried[k] = keys[k] + shift(next);
        else if (next == count)
            carried[k] = keys[k] + shift(previous);
        else {
            const double u = (times[k] - times[previous]) / (times[next] - times[previous]);
            carried[k] = keys[k] + (1.0 - u) * shift(previous) + u * shift(next);
        }
    }
    CursorTrack out = path;
    out.setKeys(times, std::move(carried));
    return out;
}

std::string relocateWithLamp(SpatialPoseTree& tree, PoseTreeNodeId id, int target, const Eigen::Vector3d& to,
                             const std::vector<Eigen::Vector3d>& origin, const CursorTrack* originPath)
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
    std::string problem = tree.moveTargets(id, moved, positions);
    if (!problem.empty() || !originPath || originPath->empty())
        return problem;
    std::vector<Eigen::Vector3d> now;
    for (const PoseTarget& t : tree.node(id)->targets)
        now.push_back(t.at);
    return tree.setCursor(id, carriedPath(*originPath, origin, now));
}

}  // namespace kinema
