#include "assimpimporter.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

namespace kinema {

namespace {

// Assimp's FBX importer splits a node with pivots, pre- and post-rotations into
// a chain "Name_$AssimpFbx$_Translation" -> ... -> "Name"; the chain is one joint.
constexpr std::string_view kPivotTag = "_$AssimpFbx$";
// More nodes than any rig has; stops a hostile file from exhausting memory here.
constexpr size_t kMaxNodes = 1'000'000;

[[noreturn]] void fail(const std::string& name, const std::string& why)
{
    throw FormatError(FormatError::Kind::BadInput, name, 0, why);
}

bool finite(const aiVector3D& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const aiQuaternion& q)
{
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

Eigen::Vector3d toEigen(const aiVector3D& v)
{
    return {v.x, v.y, v.z};
}

struct NodeInfo {
    const aiNode* node = nullptr;
    int parent = -1;
    std::string name;
    bool helper = false;
    std::string baseName; // the joint a pivot helper belongs to
};

// The keys of one component of a channel, sorted by time (ticks).
template <typename T> struct Keys {
    std::vector<double> times;
    std::vector<T> values;
    bool empty() const { return times.empty(); }
};

struct Track {
    Keys<Eigen::Vector3d> position;
    Keys<Eigen::Quaterniond> rotation;
    Keys<Eigen::Vector3d> scaling;
};

// A node's local transform split as Assimp composes it: T * R * S.
struct Local {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d scaling = Eigen::Vector3d::Ones();
};

template <typename T> T interpolate(const Keys<T>& keys, double time, size_t& cursor)
{
    const size_t n = keys.times.size();
    if (cursor >= n || keys.times[cursor] > time)
        cursor = 0;
    while (cursor + 1 < n && keys.times[cursor + 1] <= time)
        ++cursor;
    if (n == 1 || time <= keys.times[0])
        return keys.values[0];
    if (cursor + 1 >= n)
        return keys.values[n - 1];
    const double t0 = keys.times[cursor], t1 = keys.times[cursor + 1];
    const double u = t1 > t0 ? (time - t0) / (t1 - t0) : 0.0;
    if constexpr (std::is_same_v<T, Eigen::Quaterniond>)
        return slerpShortest(keys.values[cursor], keys.values[cursor + 1], u);
    else
        return keys.values[cursor] + u * (keys.values[cursor + 1] - keys.values[cursor]);
}

template <typename T> void sortKeys(Keys<T>& keys)
{
    if (std::is_sorted(keys.times.begin(), keys.times.end()))
        return;
    std::vector<size_t> order(keys.times.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return keys.times[a] < keys.times[b]; });
    Keys<T> sorted;
    for (size_t i : order) {
        sorted.times.push_back(keys.times[i]);
        sorted.values.push_back(keys.values[i]);
    }
    keys = std::move(sorted);
}

// Lower median spacing of distinct key times, 0 when there are fewer than two.
// The lower one, so that two keys close together and one far away (a lying
// time) read as a dense grid that the frame limit then refuses.
double medianSpacing(const std::vector<double>& times)
{
    std::vector<double> gaps;
    for (size_t i = 1; i < times.size(); ++i)
        if (times[i] > times[i - 1])
            gaps.push_back(times[i] - times[i - 1]);
    if (gaps.empty())
        return 0.0;
    const size_t middle = (gaps.size() - 1) / 2;
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(middle), gaps.end());
    return gaps[middle];
}

std::string formatNumber(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

class SceneConverter {
public:
    SceneConverter(const aiScene& scene, const std::string& name, const AssimpImporter::Options& options)
        : m_scene(scene), m_name(name), m_options(options)
    {
    }

    Motion convert()
    {
        if (!m_scene.mRootNode)
            fail(m_name, "the scene has no nodes");
        flattenNodes();
        const aiAnimation* animation = pickAnimation();
        readTracks(*animation);
        chooseJoints();
        chooseFrames();
        return buildMotion();
    }

private:
    void flattenNodes()
    {
        // Iterative, parent-first, children in file order: no recursion depth to exhaust.
        std::vector<std::pair<const aiNode*, int>> stack{{m_scene.mRootNode, -1}};
        while (!stack.empty()) {
            auto [node, parent] = stack.back();
            stack.pop_back();
            if (m_nodes.size() >= kMaxNodes)
                fail(m_name, "the scene has more than " + std::to_string(kMaxNodes) + " nodes");
            NodeInfo info;
            info.node = node;
            info.parent = parent;
            info.name = node->mName.C_Str();
            const size_t tag = info.name.find(kPivotTag);
            info.helper = tag != std::string::npos;
            info.baseName = info.helper ? info.name.substr(0, tag) : info.name;
            const int index = static_cast<int>(m_nodes.size());
            m_nodes.push_back(std::move(info));
            m_byName.emplace(m_nodes.back().name, index); // the first of equal names wins, as in aiNode::FindNode
            if (node->mNumChildren > 0 && !node->mChildren)
                fail(m_name, "node \"" + m_nodes.back().name + "\" lists children it does not have");
            for (unsigned c = node->mNumChildren; c-- > 0;)
                if (node->mChildren[c])
                    stack.emplace_back(node->mChildren[c], index);
        }
        m_children.assign(m_nodes.size(), {});
        for (size_t i = 1; i < m_nodes.size(); ++i)
            m_children[m_nodes[i].parent].push_back(static_cast<int>(i));
        for (unsigned i = 0; i < m_scene.mNumCameras; ++i)
            if (m_scene.mCameras && m_scene.mCameras[i])
                m_nonSkeleton.insert(m_scene.mCameras[i]->mName.C_Str());
        for (unsigned i = 0; i < m_scene.mNumLights; ++i)
            if (m_scene.mLights && m_scene.mLights[i])
                m_nonSkeleton.insert(m_scene.mLights[i]->mName.C_Str());
    }

    int findNode(const std::string& name) const
    {
        const auto it = m_byName.find(name);
        return it == m_byName.end() ? -1 : it->second;
    }

    // The node that stands for a joint: a pivot helper maps to its base node.
    int jointNodeOf(int node) const
    {
        if (node < 0 || !m_nodes[node].helper)
            return node;
        const int base = findNode(m_nodes[node].baseName);
        return base >= 0 ? base : node;
    }

    const aiAnimation* pickAnimation() const
    {
        if (m_scene.mNumAnimations == 0 || !m_scene.mAnimations)
            fail(m_name, "the file has no animation");
        for (unsigned i = 0; i < m_scene.mNumAnimations; ++i) {
            const aiAnimation* a = m_scene.mAnimations[i];
            if (a && a->mNumChannels > 0 && a->mChannels)
                return a;
        }
        fail(m_name, "the file's animations animate no node");
    }

    void readTracks(const aiAnimation& animation)
    {
        const double tps = animation.mTicksPerSecond;
        std::string missing;
        int missingCount = 0;
        if (!std::isfinite(tps) || tps < 0)
            fail(m_name, "the animation's ticks per second is not a valid number");
        for (unsigned c = 0; c < animation.mNumChannels; ++c) {
            const aiNodeAnim* channel = animation.mChannels[c];
            if (!channel)
                continue;
            const std::string nodeName = channel->mNodeName.C_Str();
            const int node = findNode(nodeName);
            if (node < 0) {
                // Animates something that is not in the scene: nothing to move.
                if (++missingCount <= 3)
                    missing += (missing.empty() ? "\"" : ", \"") + nodeName + "\"";
                else if (missingCount == 4)
                    missing += ", ...";
                continue;
            }
            Track track;
            auto where = [&](const char* what, unsigned k) {
                return std::string(what) + " key " + std::to_string(k) + " of node \"" + nodeName + "\"";
            };
            if (channel->mNumPositionKeys > 0 && !channel->mPositionKeys)
                fail(m_name, "node \"" + nodeName + "\" lists position keys it does not have");
            if (channel->mNumRotationKeys > 0 && !channel->mRotationKeys)
                fail(m_name, "node \"" + nodeName + "\" lists rotation keys it does not have");
            if (channel->mNumScalingKeys > 0 && !channel->mScalingKeys)
                fail(m_name, "node \"" + nodeName + "\" lists scaling keys it does not have");
            for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) {
                const aiVectorKey& key = channel->mPositionKeys[k];
                if (!std::isfinite(key.mTime) || !finite(key.mValue))
                    fail(m_name, where("position", k) + " is not a finite number");
                track.position.times.push_back(key.mTime);
                track.position.values.push_back(toEigen(key.mValue));
            }
            for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) {
                const aiQuatKey& key = channel->mRotationKeys[k];
                if (!std::isfinite(key.mTime) || !finite(key.mValue))
                    fail(m_name, where("rotation", k) + " is not a finite number");
                Eigen::Quaterniond q(key.mValue.w, key.mValue.x, key.mValue.y, key.mValue.z);
                if (q.norm() < 1e-6)
                    fail(m_name, where("rotation", k) + " is a zero quaternion");
                track.rotation.times.push_back(key.mTime);
                track.rotation.values.push_back(q.normalized());
            }
            for (unsigned k = 0; k < channel->mNumScalingKeys; ++k) {
                const aiVectorKey& key = channel->mScalingKeys[k];
                if (!std::isfinite(key.mTime) || !finite(key.mValue))
                    fail(m_name, where("scaling", k) + " is not a finite number");
                track.scaling.times.push_back(key.mTime);
                track.scaling.values.push_back(toEigen(key.mValue));
            }
            if (track.position.empty() && track.rotation.empty() && track.scaling.empty())
                continue;
            sortKeys(track.position);
            sortKeys(track.rotation);
            sortKeys(track.scaling);
            m_tracks[node] = std::move(track); // a later channel for the same node replaces an earlier one
        }
        if (m_tracks.empty() && !missing.empty())
            fail(m_name, "the animation's channels name nodes the scene does not have (" + missing + ")");
        if (m_tracks.empty())
            fail(m_name, "the animation has no keys");
        m_ticksPerSecond = tps > 0 ? tps : m_options.defaultFrameRate; // unknown: ticks are frames
    }

    bool isMeshOnly(int node) const
    {
        const aiNode* n = m_nodes[node].node;
        return n->mNumMeshes > 0 && !m_meshBones.count(node);
    }

    bool isFbxNull(int node) const
    {
        bool isNull = false;
        const aiNode* n = m_nodes[node].node;
        return n->mMetaData && n->mMetaData->Get("IsNull", isNull) && isNull;
    }

    void chooseJoints()
    {
        for (unsigned m = 0; m < m_scene.mNumMeshes; ++m) {
            const aiMesh* mesh = m_scene.mMeshes ? m_scene.mMeshes[m] : nullptr;
            if (!mesh || !mesh->mBones)
                continue;
            for (unsigned b = 0; b < mesh->mNumBones; ++b)
                if (mesh->mBones[b]) {
                    const int node = jointNodeOf(findNode(mesh->mBones[b]->mName.C_Str()));
                    if (node >= 0)
                        m_meshBones.insert(node);
                }
        }
        std::set<int> bones = m_meshBones;
        for (const auto& [node, track] : m_tracks) {
            const int joint = jointNodeOf(node);
            // A camera, a light or an animated prop is not part of the skeleton.
            if (m_nonSkeleton.count(m_nodes[joint].name) || isMeshOnly(joint))
                continue;
            bones.insert(joint);
        }
        if (bones.empty())
            fail(m_name, "the animation moves no skeleton: only cameras, lights or meshes");

        // The common ancestor of every bone is the root.
        auto chain = [&](int node) {
            std::vector<int> path;
            for (int n = node; n >= 0; n = m_nodes[n].parent)
                path.push_back(n);
            std::reverse(path.begin(), path.end());
            return path;
        };
        std::vector<int> common = chain(*bones.begin());
        for (int b : bones) {
            const std::vector<int> path = chain(b);
            size_t k = 0;
            while (k < common.size() && k < path.size() && common[k] == path[k])
                ++k;
            common.resize(k);
        }
        int root = common.back();
        while (m_nodes[root].helper && m_nodes[root].parent >= 0)
            root = m_nodes[root].parent;

        std::vector<char> isJoint(m_nodes.size(), 0);
        for (int b : bones)
            for (int n = b; n >= 0; n = m_nodes[n].parent) {
                if (!m_nodes[n].helper)
                    isJoint[n] = 1;
                if (n == root)
                    break;
            }
        // Fold an FBX Null holding one root joint (Blender's armature object):
        // it is a transform container, not a bone.
        for (;;) {
            if (!isFbxNull(root) || m_meshBones.count(root))
                break;
            std::vector<int> below;
            for (size_t n = root + 1; n < m_nodes.size(); ++n)
                if (isJoint[n] && nearestJointAncestor(static_cast<int>(n), isJoint) == root)
                    below.push_back(static_cast<int>(n));
            if (below.size() != 1)
                break;
            isJoint[root] = 0;
            root = below.front();
        }
        m_root = root;
        for (size_t n = 0; n < m_nodes.size(); ++n)
            if (isJoint[n])
                m_jointNodes.push_back(static_cast<int>(n)); // node order is parent-first
        std::vector<int> jointIndex(m_nodes.size(), -1);
        for (size_t j = 0; j < m_jointNodes.size(); ++j)
            jointIndex[m_jointNodes[j]] = static_cast<int>(j);
        for (int n : m_jointNodes) {
            const int parent = n == m_root ? -1 : nearestJointAncestor(n, isJoint);
            m_jointParents.push_back(parent < 0 ? -1 : jointIndex[parent]);
        }

        // End sites: the leaves under joints that nothing animates.
        for (size_t j = 0; j < m_jointNodes.size(); ++j) {
            for (int child : m_children[m_jointNodes[j]]) {
                int leaf = child;
                while (m_nodes[leaf].helper && m_children[leaf].size() == 1)
                    leaf = m_children[leaf].front();
                if (isJoint[leaf] || m_nodes[leaf].helper || !m_children[leaf].empty() ||
                    m_nodes[leaf].node->mNumMeshes > 0 || m_nonSkeleton.count(m_nodes[leaf].name))
                    continue;
                m_endNodes.push_back(leaf);
                m_endParents.push_back(static_cast<int>(j));
            }
        }

        // Nodes whose world transform is needed: joints, end sites and their ancestors.
        m_needed.assign(m_nodes.size(), 0);
        auto need = [&](int node) {
            for (int n = node; n >= 0 && !m_needed[n]; n = m_nodes[n].parent)
                m_needed[n] = 1;
        };
        for (int n : m_jointNodes)
            need(n);
        for (int n : m_endNodes)
            need(n);
        m_static.resize(m_nodes.size());
        for (size_t n = 0; n < m_nodes.size(); ++n) {
            if (!m_needed[n])
                continue;
            const aiMatrix4x4& m = m_nodes[n].node->mTransformation;
            for (unsigned r = 0; r < 4; ++r)
                for (unsigned c = 0; c < 4; ++c)
                    if (!std::isfinite(m[r][c]))
                        fail(m_name, "the transform of node \"" + m_nodes[n].name + "\" is not finite");
            aiVector3D s, t;
            aiQuaternion q;
            m.Decompose(s, q, t);
            Local local;
            local.translation = toEigen(t);
            local.scaling = toEigen(s);
            local.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
            if (!finite(s) || !finite(t) || !finite(q) || local.rotation.norm() < 1e-6)
                fail(m_name, "the transform of node \"" + m_nodes[n].name + "\" cannot be decomposed");
            local.rotation.normalize();
            m_static[n] = local;
        }
    }

    int nearestJointAncestor(int node, const std::vector<char>& isJoint) const
    {
        for (int n = m_nodes[node].parent; n >= 0; n = m_nodes[n].parent)
            if (isJoint[n])
                return n;
        return -1;
    }

    void chooseFrames()
    {
        double first = INFINITY, last = -INFINITY, spacing = INFINITY;
        size_t longest = 0;
        auto consider = [&](const std::vector<double>& times) {
            if (times.empty())
                return;
            first = std::min(first, times.front());
            last = std::max(last, times.back());
            longest = std::max(longest, times.size());
            const double d = medianSpacing(times);
            if (d > 0)
                spacing = std::min(spacing, d);
        };
        for (const auto& [node, track] : m_tracks) {
            if (!m_needed[node])
                continue;
            consider(track.position.times);
            consider(track.rotation.times);
            consider(track.scaling.times);
        }
        if (longest == 0)
            fail(m_name, "the animation has no keys on the skeleton");
        m_firstTick = first;
        const double span = last - first;
        const double defaultTicks = m_ticksPerSecond / m_options.defaultFrameRate;
        long long intervals = 0;
        double tick = defaultTicks;
        if (span > 0 && std::isfinite(spacing)) {
            const double n = std::round(span / spacing);
            // Keys on a grid give about one frame per key; far more frames than
            // keys means sparse hand-set keys (sample at the default rate) or a
            // lying time (refused below).
            if (std::abs(n - static_cast<double>(longest - 1)) <= 1e-3 * static_cast<double>(longest) + 1.0) {
                // One key per frame (every exporter that bakes a clip): float key
                // times at hundreds of seconds are 1 ULP uneven, which biases the
                // median spacing, so the key count is the frame count.
                intervals = static_cast<long long>(longest) - 1;
                tick = span / static_cast<double>(intervals);
            } else if (n <= 4.0 * static_cast<double>(longest) + 16.0) {
                intervals = std::max(1LL, static_cast<long long>(n));
                tick = span / static_cast<double>(intervals);
            } else {
                const double m = std::ceil(span / defaultTicks - 1e-9);
                intervals = m < 9e15 ? static_cast<long long>(m) : static_cast<long long>(9e15);
                tick = defaultTicks;
            }
        }
        const long long frames = intervals + 1;
        const long long points = static_cast<long long>(m_jointNodes.size() + m_endNodes.size());
        const long long keyLimit = std::max<long long>(100000, 1000LL * static_cast<long long>(longest));
        if (frames > keyLimit || frames > m_options.maxSamples / std::max(1LL, points))
            fail(m_name, "the animation's keys span " + formatNumber(span / m_ticksPerSecond) + " s, which at " +
                             formatNumber(m_ticksPerSecond / tick) + " fps would be " + std::to_string(frames) +
                             " frames from at most " + std::to_string(longest) + " keys per channel; refusing");
        m_frameCount = static_cast<int>(frames);
        m_tick = tick;
        m_frameTime = tick / m_ticksPerSecond;
        if (!(m_frameTime > 0) || !std::isfinite(m_frameTime))
            fail(m_name, "the animation's frame time is not a positive number");
    }

    Local localAt(int node, double time, std::vector<std::array<size_t, 3>>& cursors, int frame = -1) const
    {
        Local local = m_static[node];
        const auto it = m_tracks.find(node);
        if (it == m_tracks.end())
            return local;
        auto& cursor = cursors[node];
        const Track& track = it->second;
        // A channel keyed once per frame is read key by key: its float key
        // times are off the frame grid by up to half a float step, which
        // interpolation would turn into a blend with the next key.
        const auto perFrame = [&](const auto& keys) { return frame >= 0 && keys.times.size() == size_t(m_frameCount) && keys.times.front() == m_firstTick; };
        if (perFrame(track.position))
            local.translation = track.position.values[frame];
        else if (!track.position.empty())
            local.translation = interpolate(track.position, time, cursor[0]);
        if (perFrame(track.rotation))
            local.rotation = track.rotation.values[frame];
        else if (!track.rotation.empty())
            local.rotation = interpolate(track.rotation, time, cursor[1]);
        if (!track.scaling.empty())
            local.scaling = interpolate(track.scaling, time, cursor[2]);
        return local;
    }

    // World transforms of the needed nodes at a time (or at rest): positions
    // from the full matrices, rotations from the rotation chain alone so that
    // scales never leak into them.
    void worldPass(double time, bool rest, std::vector<std::array<size_t, 3>>& cursors,
                   std::vector<Eigen::Affine3d>& world, std::vector<Eigen::Quaterniond>& rotation, int frame = -1) const
    {
        for (size_t n = 0; n < m_nodes.size(); ++n) {
            if (!m_needed[n])
                continue;
            const Local local = rest ? m_static[n] : localAt(static_cast<int>(n), time, cursors, frame);
            Eigen::Affine3d matrix = Eigen::Affine3d::Identity();
            matrix.translate(local.translation);
            matrix.rotate(local.rotation);
            matrix.scale(local.scaling);
            const int p = m_nodes[n].parent;
            if (p >= 0) {
                world[n] = world[p] * matrix;
                rotation[n] = (rotation[p] * local.rotation).normalized();
            } else {
                world[n] = matrix;
                rotation[n] = local.rotation;
            }
        }
    }

    // Local rotation and translation of joint j relative to its parent joint.
    void jointLocal(size_t j, const std::vector<Eigen::Affine3d>& world,
                    const std::vector<Eigen::Quaterniond>& rotation, Eigen::Quaterniond& q, Eigen::Vector3d& t) const
    {
        const int n = m_jointNodes[j];
        const int p = m_jointParents[j];
        if (p < 0) {
            q = rotation[n];
            t = world[n].translation();
            return;
        }
        const int pn = m_jointNodes[p];
        const Eigen::Quaterniond inv = rotation[pn].conjugate();
        q = (inv * rotation[n]).normalized();
        t = inv * (world[n].translation() - world[pn].translation());
    }

    Motion buildMotion()
    {
        const size_t joints = m_jointNodes.size();
        std::vector<Eigen::Affine3d> world(m_nodes.size(), Eigen::Affine3d::Identity());
        std::vector<Eigen::Quaterniond> rotation(m_nodes.size(), Eigen::Quaterniond::Identity());
        std::vector<std::array<size_t, 3>> cursors(m_nodes.size(), {0, 0, 0});

        // Rest pass: offsets of the translated joints.
        worldPass(0, true, cursors, world, rotation);
        std::vector<Eigen::Vector3d> restOffset(joints);
        Eigen::Quaterniond q;
        for (size_t j = 0; j < joints; ++j)
            jointLocal(j, world, rotation, q, restOffset[j]);

        // First pass: which joints translate, frame 0's offsets and end sites.
        std::vector<Eigen::Vector3d> first(joints), lo(joints), hi(joints);
        std::vector<Eigen::Vector3d> endOffsets(m_endNodes.size());
        Eigen::Vector3d boxLo = Eigen::Vector3d::Constant(INFINITY), boxHi = -boxLo;
        for (int f = 0; f < m_frameCount; ++f) {
            worldPass(m_firstTick + f * m_tick, false, cursors, world, rotation, f);
            for (size_t j = 0; j < joints; ++j) {
                Eigen::Vector3d t;
                jointLocal(j, world, rotation, q, t);
                if (f == 0) {
                    first[j] = lo[j] = hi[j] = t;
                    boxLo = boxLo.cwiseMin(world[m_jointNodes[j]].translation());
                    boxHi = boxHi.cwiseMax(world[m_jointNodes[j]].translation());
                } else {
                    lo[j] = lo[j].cwiseMin(t);
                    hi[j] = hi[j].cwiseMax(t);
                }
            }
            if (f == 0)
                for (size_t e = 0; e < m_endNodes.size(); ++e) {
                    const int pn = m_jointNodes[m_endParents[e]];
                    endOffsets[e] =
                        rotation[pn].conjugate() * (world[m_endNodes[e]].translation() - world[pn].translation());
                    boxLo = boxLo.cwiseMin(world[m_endNodes[e]].translation());
                    boxHi = boxHi.cwiseMax(world[m_endNodes[e]].translation());
                }
        }
        // Float keys jitter translations by ~1e-7 of their size; a joint that
        // moves less than 1e-4 of the figure is treated as fixed.
        const double extent = (boxHi - boxLo).maxCoeff();
        const double tolerance = std::max(1e-4 * (std::isfinite(extent) ? extent : 0.0), 1e-9);

        Skeleton skeleton;
        std::set<std::string> used;
        const std::vector<Channel> sixChannels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                                  Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        const std::vector<Channel> threeChannels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        for (size_t j = 0; j < joints; ++j) {
            Joint joint;
            const NodeInfo& node = m_nodes[m_jointNodes[j]];
            joint.name = uniqueName(node.helper ? node.baseName : node.name, used, j);
            joint.parent = m_jointParents[j];
            const bool translated = joint.parent < 0 || (hi[j] - lo[j]).maxCoeff() > tolerance;
            joint.offset = translated ? restOffset[j] : first[j];
            joint.channels = translated ? sixChannels : threeChannels;
            skeleton.addJoint(std::move(joint));
        }
        for (size_t e = 0; e < m_endNodes.size(); ++e)
            skeleton.addEndSite(EndSite{m_endParents[e], endOffsets[e]});

        Motion motion(std::move(skeleton), m_frameCount, m_frameTime);
        const Skeleton& sk = motion.skeleton();
        for (int f = 0; f < m_frameCount; ++f) {
            worldPass(m_firstTick + f * m_tick, false, cursors, world, rotation, f);
            for (size_t j = 0; j < joints; ++j) {
                Eigen::Vector3d t;
                jointLocal(j, world, rotation, motion.rotation(f, static_cast<int>(j)), t);
                if (sk.joint(static_cast<int>(j)).translationSlot >= 0)
                    motion.setLocalTranslation(f, static_cast<int>(j), t);
            }
        }
        motion.skeleton().assignRoles();
        return motion;
    }

    static std::string uniqueName(std::string name, std::set<std::string>& used, size_t index)
    {
        // Names identify joints in role maps and edit scripts, so they must be unique and not empty.
        if (name.empty())
            name = "joint" + std::to_string(index);
        std::string candidate = name;
        for (int k = 2; used.count(candidate); ++k)
            candidate = name + "_" + std::to_string(k);
        used.insert(candidate);
        return candidate;
    }

    const aiScene& m_scene;
    const std::string& m_name;
    const AssimpImporter::Options& m_options;

    std::vector<NodeInfo> m_nodes;
    std::vector<std::vector<int>> m_children;
    std::map<std::string, int> m_byName;
    std::set<std::string> m_nonSkeleton;
    std::map<int, Track> m_tracks;
    std::set<int> m_meshBones;
    double m_ticksPerSecond = 1.0;

    int m_root = -1;
    std::vector<int> m_jointNodes, m_jointParents, m_endNodes, m_endParents;
    std::vector<char> m_needed;
    std::vector<Local> m_static;

    double m_firstTick = 0.0, m_tick = 1.0, m_frameTime = 1.0 / 30.0;
    int m_frameCount = 0;
};

void configure(Assimp::Importer& importer)
{
    // Blender and most tools put the bone names in Collada's name attribute;
    // the default would give the ids ("Armature_Hips").
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_TEXTURES, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_MATERIALS, false);
}

} // namespace

Motion AssimpImporter::fromScene(const aiScene& scene, const std::string& name, const Options& options)
{
    if (!(options.defaultFrameRate > 0) || !std::isfinite(options.defaultFrameRate))
        throw FormatError(FormatError::Kind::BadInput, name, 0, "the default frame rate must be positive");
    return SceneConverter(scene, name, options).convert();
}

Motion AssimpImporter::readFile(const std::string& path, const Options& options)
{
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe)
            throw FormatError(FormatError::Kind::Io, path, 0, "cannot open the file for reading");
    }
    Assimp::Importer importer;
    configure(importer);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene)
        throw FormatError(FormatError::Kind::BadInput, path, 0,
                          std::string("not a scene Assimp can read: ") + importer.GetErrorString());
    return fromScene(*scene, path, options);
}

Motion AssimpImporter::readData(const void* data, std::size_t size, const std::string& formatHint,
                                const std::string& name, const Options& options)
{
    if (!data || size == 0)
        throw FormatError(FormatError::Kind::BadInput, name, 0, "the data is empty");
    Assimp::Importer importer;
    configure(importer);
    const aiScene* scene = importer.ReadFileFromMemory(data, size, 0, formatHint.c_str());
    if (!scene)
        throw FormatError(FormatError::Kind::BadInput, name, 0,
                          std::string("not a scene Assimp can read: ") + importer.GetErrorString());
    return fromScene(*scene, name, options);
}

} // namespace kinema
