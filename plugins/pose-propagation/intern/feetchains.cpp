#include "feetchains.h"

#include <algorithm>
#include <cmath>

namespace kinema::intern {

FeetChains::FeetChains(const Skeleton& skeleton)
{
    const int n = skeleton.jointCount();
    m_inChain.assign(n, 0);
    const int feet[2] = {skeleton.roleJoint(JointRole::LeftFoot), skeleton.roleJoint(JointRole::RightFoot)};
    std::vector<char> needed(n, 0);
    int roots[2] = {-1, -1};
    for (int side = 0; side < 2; ++side) {
        const int foot = feet[side];
        if (foot < 0 || foot >= n)
            continue;
        // The subtree: parents come before children, so one pass marks it.
        std::vector<char> inside(n, 0);
        inside[foot] = 1;
        m_footPoints[side].push_back(foot);
        for (int j = foot + 1; j < n; ++j) {
            const int p = skeleton.joint(j).parent;
            if (p >= 0 && inside[p]) {
                inside[j] = 1;
                m_footPoints[side].push_back(j);
            }
        }
        for (int e = 0; e < skeleton.endSiteCount(); ++e) {
            const EndSite& site = skeleton.endSites()[e];
            if (site.parent >= 0 && site.parent < n && inside[site.parent]) {
                m_footPoints[side].push_back(n + e);
                m_sites.push_back({n + e, site.parent, site.offset});
            }
        }
        for (int j = 0; j < n; ++j)
            if (inside[j])
                needed[j] = 1;
        int j = foot;
        for (; skeleton.joint(j).parent >= 0; j = skeleton.joint(j).parent)
            needed[j] = 1;
        needed[j] = 1;
        roots[side] = j;
    }
    for (int j = 0; j < n; ++j) {
        if (!needed[j])
            continue;
        const Joint& joint = skeleton.joint(j);
        m_nodes.push_back({j, joint.parent, joint.translationSlot, joint.offset});
        m_inChain[j] = 1;
    }
    const int root = roots[0] >= 0 ? roots[0] : roots[1];
    const bool shared = roots[0] < 0 || roots[1] < 0 || roots[0] == roots[1];
    if (root >= 0 && shared && skeleton.joint(root).translationSlot >= 0)
        m_liftJoint = root;
    m_positions.resize(skeleton.pointCount());
    m_global.resize(n);
}

std::array<double, 2> FeetChains::footHeights(const Ground& ground, std::span<const Eigen::Quaterniond> rotations,
                                              std::span<const Eigen::Vector3d> translations, int joint,
                                              const Eigen::Quaterniond& jointRotation,
                                              const Eigen::Vector3d& liftTranslation) const
{
    for (const Node& node : m_nodes) {
        const Eigen::Quaterniond& r = node.joint == joint ? jointRotation : rotations[node.joint];
        const Eigen::Vector3d& local = node.joint == m_liftJoint   ? liftTranslation
                                       : node.translationSlot >= 0 ? translations[node.translationSlot]
                                                                   : node.offset;
        if (node.parent < 0) {
            m_positions[node.joint] = local;
            m_global[node.joint] = r;
        } else {
            const Eigen::Quaterniond& g = m_global[node.parent];
            m_positions[node.joint] = m_positions[node.parent] + g * local;
            m_global[node.joint] = g * r;
        }
    }
    for (const Site& site : m_sites)
        m_positions[site.point] = m_positions[site.parent] + m_global[site.parent] * site.offset;
    std::array<double, 2> heights = {INFINITY, INFINITY};
    for (int side = 0; side < 2; ++side)
        for (int point : m_footPoints[side])
            heights[side] = std::min(heights[side], ground.height(m_positions[point]));
    return heights;
}

}  // namespace kinema::intern
