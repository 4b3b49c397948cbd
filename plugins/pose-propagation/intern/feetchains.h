#pragma once

#include <motion/forwardkinematics.h>
#include <motion/skeleton.h>

#include <Eigen/Geometry>

#include <array>
#include <span>
#include <vector>

namespace kinema::intern {

// Forward kinematics of the two feet only: the joints from the root down to
// each ankle and the ankle's subtree (toes, end sites). The floor check needs
// the lowest point of each foot (as PoseFeatures reads a foot's height) at the
// frames inside the bars; running full FK there would cost three times as
// much for the same two numbers.
class FeetChains {
public:
    explicit FeetChains(const Skeleton& skeleton);

    // False when the skeleton has no foot roles: there is nothing to keep
    // above the floor.
    bool hasFeet() const { return !m_footPoints[0].empty() || !m_footPoints[1].empty(); }
    // True when rotating `joint` can move a foot point.
    bool movedBy(int joint) const { return joint >= 0 && joint < int(m_inChain.size()) && m_inChain[joint]; }
    // The joint whose translation lifts both feet (their common root), or -1
    // when the feet hang from different roots or the root has no position
    // channels.
    int liftJoint() const { return m_liftJoint; }

    // Height above the ground of each foot's lowest point (left, right;
    // +infinity for a missing foot) in the pose given by a frame's rotations
    // and translations, with joint `joint` rotated by `jointRotation` instead
    // and the lift joint at `liftTranslation` (when there is one).
    std::array<double, 2> footHeights(const Ground& ground, std::span<const Eigen::Quaterniond> rotations,
                                      std::span<const Eigen::Vector3d> translations, int joint,
                                      const Eigen::Quaterniond& jointRotation,
                                      const Eigen::Vector3d& liftTranslation) const;

private:
    struct Node {
        int joint;
        int parent;
        int translationSlot;
        Eigen::Vector3d offset;
    };
    std::vector<Node> m_nodes;  // chain joints, parents first
    struct Site {
        int point;
        int parent;
        Eigen::Vector3d offset;
    };
    std::vector<Site> m_sites;
    std::array<std::vector<int>, 2> m_footPoints;  // point indices (joints, then jointCount + end site)
    std::vector<char> m_inChain;
    int m_liftJoint = -1;
    mutable std::vector<Eigen::Vector3d> m_positions;  // scratch, pointCount
    mutable std::vector<Eigen::Quaterniond> m_global;  // scratch, jointCount
};

}  // namespace kinema::intern
