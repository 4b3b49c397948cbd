#pragma once

#include "../skeleton.h"
#include "jointnames.h"

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace kinema::intern {

// The skeleton as one tree of joints, then end sites, then a virtual root that
// adopts every root joint (a file may have several).
class Topology {
public:
    Topology(const Skeleton& skeleton, const std::vector<JointNameInfo>& names) : m_names(names)
    {
        m_joints = skeleton.jointCount();
        const int sites = skeleton.endSiteCount();
        m_root = m_joints + sites;
        const int n = m_root + 1;
        m_parent.assign(n, -1);
        m_children.assign(n, {});
        m_depth.assign(n, 0);
        m_length.assign(n, 0.0);
        m_cum.assign(n, 0.0);
        m_reach.assign(n, 0.0);
        m_position.assign(n, Eigen::Vector3d::Zero());
        for (int i = 0; i < n - 1; ++i) {
            const bool joint = i < m_joints;
            const int p = joint ? skeleton.joint(i).parent : skeleton.endSites()[i - m_joints].parent;
            const Eigen::Vector3d& offset = joint ? skeleton.joint(i).offset : skeleton.endSites()[i - m_joints].offset;
            m_parent[i] = p >= 0 && p < m_joints ? p : m_root;
            m_children[m_parent[i]].push_back(i);
            m_length[i] = offset.allFinite() ? offset.norm() : 0.0;
            m_depth[i] = m_depth[m_parent[i]] + 1;
            m_cum[i] = m_cum[m_parent[i]] + m_length[i];
            m_position[i] = m_position[m_parent[i]] + (offset.allFinite() ? offset : Eigen::Vector3d::Zero());
        }
        // Parents come before children, so one backward sweep gives each subtree's reach.
        for (int i = n - 2; i >= 0; --i)
            m_reach[m_parent[i]] = std::max(m_reach[m_parent[i]], branchReach(i));
        // Bones shorter than this are helpers sharing their parent's place
        // (the iClone rig has 1e-5 offsets where it means zero).
        m_eps = std::max(1e-3 * m_reach[m_root], 1e-9);
    }

    int root() const { return m_root; }
    int jointCount() const { return m_joints; }
    bool isJoint(int node) const { return node >= 0 && node < m_joints; }
    int parent(int node) const { return m_parent[node]; }
    const std::vector<int>& children(int node) const { return m_children[node]; }
    int depth(int node) const { return m_depth[node]; }
    double cum(int node) const { return m_cum[node]; }
    double branchReach(int node) const { return m_length[node] + m_reach[node]; }
    const Eigen::Vector3d& position(int node) const { return m_position[node]; }
    double eps() const { return m_eps; }
    bool helper(int node) const { return isJoint(node) && m_names[node].helper; }

    bool isAncestor(int ancestor, int node) const
    {
        if (ancestor < 0 || node < 0)
            return false;
        while (m_depth[node] > m_depth[ancestor])
            node = m_parent[node];
        return node == ancestor;
    }

    int lca(int a, int b) const
    {
        if (a < 0 || b < 0)
            return -1;
        while (m_depth[a] > m_depth[b])
            a = m_parent[a];
        while (m_depth[b] > m_depth[a])
            b = m_parent[b];
        while (a != b) {
            a = m_parent[a];
            b = m_parent[b];
        }
        return a;
    }

    // Nodes from `ancestor` down to `node`, both included.
    std::vector<int> path(int ancestor, int node) const
    {
        std::vector<int> nodes;
        for (int x = node; x >= 0; x = m_parent[x]) {
            nodes.push_back(x);
            if (x == ancestor)
                break;
        }
        std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }

    // The child of `ancestor` on the way to `node`; -1 unless `ancestor` is a proper ancestor.
    int childToward(int ancestor, int node) const
    {
        if (!isAncestor(ancestor, node) || ancestor == node)
            return -1;
        while (m_parent[node] != ancestor)
            node = m_parent[node];
        return node;
    }

    int heavyChild(int node) const
    {
        int best = -1;
        for (int c : m_children[node])
            if (best < 0 || branchReach(c) > branchReach(best))
                best = c;
        return best;
    }

    int chainLeaf(int node) const
    {
        for (int next = heavyChild(node); next >= 0; next = heavyChild(node))
            node = next;
        return node;
    }

    // The shallowest joint at the same place as `node` on its root path: of a
    // wrist and a zero-length "hand" child, the wrist.
    int placeHead(int node) const
    {
        int best = isJoint(node) ? node : -1;
        for (int x = node; m_parent[x] != m_root && m_cum[node] - m_cum[m_parent[x]] < m_eps; x = m_parent[x])
            best = m_parent[x];
        return best;
    }

    // The shallowest joint of the place before `node`'s on its root path,
    // passing over places taken only by helper joints.
    int previousPlace(int node) const
    {
        int x = placeHead(node);
        while (x >= 0 && m_parent[x] != m_root) {
            const int head = placeHead(m_parent[x]);
            if (head < 0)
                return -1;
            bool onlyHelpers = true;
            for (int y = m_parent[x];; y = m_parent[y]) {
                onlyHelpers = onlyHelpers && helper(y);
                if (y == head)
                    break;
            }
            if (!onlyHelpers)
                return head;
            x = head;
        }
        return -1;
    }

    // A joint where the limb splits into comparable branches: the hand into
    // fingers, the head into face bones. Twist helpers (a fifth to a third of
    // the limb below them) do not count.
    bool splits(int node, int onPathChild) const
    {
        const double main = branchReach(onPathChild);
        for (int c : m_children[node])
            if (c != onPathChild && branchReach(c) > m_eps && branchReach(c) >= 0.5 * main)
                return true;
        return false;
    }

private:
    const std::vector<JointNameInfo>& m_names;
    int m_joints = 0;
    int m_root = 0;
    std::vector<int> m_parent;
    std::vector<std::vector<int>> m_children;
    std::vector<int> m_depth;
    std::vector<double> m_length, m_cum, m_reach;
    std::vector<Eigen::Vector3d> m_position;
    double m_eps = 1e-9;
};

}  // namespace kinema::intern
