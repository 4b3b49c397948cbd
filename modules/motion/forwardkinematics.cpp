#include "forwardkinematics.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace kinema {

namespace {

struct FkNode {
    int parent;
    int slot;    // translation slot, -1 for a fixed offset
    bool moves;  // false when the local position is zero: no rotation needed
    Eigen::Vector3d offset;
};

// Skeleton::addJoint and addEndSite guarantee parents before children and
// end sites on existing joints, so the nodes need no checks here.
inline FkNode jointNode(const Joint& j)
{
    return {j.parent, j.translationSlot, j.translationSlot >= 0 || !j.offset.isZero(0.0), j.offset};
}

inline FkNode siteNode(const EndSite& e)
{
    return {e.parent, -1, !e.offset.isZero(0.0), e.offset};
}

// One frame. Quaternions compose in 16 multiplications against 27 for
// matrices and rotate a vector in 15, and the world rotations are wanted as
// quaternions anyway. Zero offsets (ten of CMU's 31 joints) skip the rotation.
// `jointAt(i)` and `siteAt(e)` give FkNodes; `global` needs jointCount entries.
template <typename JointAt, typename SiteAt>
inline void runFrame(int jointCount, JointAt&& jointAt, int siteCount, SiteAt&& siteAt,
                     const Eigen::Quaterniond* rotations, const Eigen::Vector3d* translations,
                     Eigen::Vector3d* positions, Eigen::Quaterniond* global)
{
    for (int i = 0; i < jointCount; ++i) {
        const FkNode& node = jointAt(i);
        const Eigen::Vector3d& local = node.slot >= 0 ? translations[node.slot] : node.offset;
        if (node.parent < 0) {
            positions[i] = local;
            global[i] = rotations[i];
        } else {
            const Eigen::Quaterniond& g = global[node.parent];
            positions[i] = node.moves ? Eigen::Vector3d(positions[node.parent] + g * local) : positions[node.parent];
            global[i] = g * rotations[i];
        }
    }
    for (int e = 0; e < siteCount; ++e) {
        const FkNode& site = siteAt(e);
        positions[jointCount + e] = site.moves
                                        ? Eigen::Vector3d(positions[site.parent] + global[site.parent] * site.offset)
                                        : positions[site.parent];
    }
}

// The skeleton flattened for the many-frame loop (Joint carries names and
// channel lists that would otherwise ride through the cache every frame).
struct FkPlan {
    std::vector<FkNode> joints;
    std::vector<FkNode> sites;

    explicit FkPlan(const Skeleton& skeleton)
    {
        joints.reserve(skeleton.jointCount());
        for (const Joint& j : skeleton.joints())
            joints.push_back(jointNode(j));
        sites.reserve(skeleton.endSiteCount());
        for (const EndSite& e : skeleton.endSites())
            sites.push_back(siteNode(e));
    }

    void run(const Eigen::Quaterniond* rotations, const Eigen::Vector3d* translations, Eigen::Vector3d* positions,
             Eigen::Quaterniond* global) const
    {
        runFrame(
            static_cast<int>(joints.size()), [this](int i) -> const FkNode& { return joints[i]; },
            static_cast<int>(sites.size()), [this](int e) -> const FkNode& { return sites[e]; }, rotations,
            translations, positions, global);
    }
};

// Prepares a large output buffer for its first write. On the VMs we measure
// on a 4 KB page fault costs about 10 us of CPU, so first touching the 45 MB
// of a 49,060-frame result page by page takes 120 ms, ten times the whole
// computation. Transparent huge pages (2 MB, asked for only inside the
// buffer, so no memory beyond it is taken) bring that to about 5 ms, and
// MADV_POPULATE_WRITE faults the rest in with one call per piece of the
// loop, each on the thread that then writes it. Both are hints: failure
// changes nothing.
constexpr size_t kPrefaultBytes = size_t(1) << 20;

#if defined(__linux__)
inline uintptr_t roundDown(uintptr_t p, uintptr_t size)
{
    return p & ~(size - 1);
}
inline uintptr_t roundUp(uintptr_t p, uintptr_t size)
{
    return roundDown(p + size - 1, size);
}
#endif

void adviseHugePages([[maybe_unused]] void* data, [[maybe_unused]] size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr uintptr_t kHuge = uintptr_t(2) << 20;
    const auto begin = reinterpret_cast<uintptr_t>(data), end = begin + bytes;
    if (roundDown(end, kHuge) > roundUp(begin, kHuge))
        madvise(reinterpret_cast<void*>(roundUp(begin, kHuge)), roundDown(end, kHuge) - roundUp(begin, kHuge),
                MADV_HUGEPAGE);
#endif
}

void populate([[maybe_unused]] void* data, [[maybe_unused]] size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    constexpr uintptr_t kPage = 4096;
    const auto begin = reinterpret_cast<uintptr_t>(data), end = begin + bytes;
    if (roundDown(end, kPage) > roundUp(begin, kPage))
        madvise(reinterpret_cast<void*>(roundUp(begin, kPage)), roundDown(end, kPage) - roundUp(begin, kPage),
                MADV_POPULATE_WRITE);
#endif
}

}  // namespace

void forwardKinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> rotations,
                       std::span<const Eigen::Vector3d> translations, std::span<Eigen::Vector3d> positions,
                       std::span<Eigen::Quaterniond> globalRotations)
{
    const int jointCount = skeleton.jointCount();
    // Short buffers are a caller bug; leave the output alone rather than read past them.
    if (static_cast<int>(rotations.size()) < jointCount
        || static_cast<int>(translations.size()) < skeleton.translatedJointCount()
        || static_cast<int>(positions.size()) < skeleton.pointCount())
        return;
    // No plan here: callers run single frames in loops, and a plan costs two
    // allocations; reading the joints in place costs nothing extra.
    constexpr int kStackJoints = 256;
    Eigen::Quaterniond stackGlobal[kStackJoints];
    std::vector<Eigen::Quaterniond> heapGlobal;
    Eigen::Quaterniond* global = stackGlobal;
    if (static_cast<int>(globalRotations.size()) >= jointCount) {
        global = globalRotations.data();
    } else if (jointCount > kStackJoints) {
        heapGlobal.resize(jointCount);
        global = heapGlobal.data();
    }
    const auto& joints = skeleton.joints();
    const auto& sites = skeleton.endSites();
    runFrame(
        jointCount, [&](int i) { return jointNode(joints[i]); }, skeleton.endSiteCount(),
        [&](int e) { return siteNode(sites[e]); }, rotations.data(), translations.data(), positions.data(), global);
}

std::vector<Eigen::Vector3d> forwardKinematics(const Motion& motion, int frame)
{
    std::vector<Eigen::Vector3d> positions(motion.skeleton().pointCount(), Eigen::Vector3d::Zero());
    if (frame >= 0 && frame < motion.frameCount())
        forwardKinematics(motion.skeleton(), motion.frameRotations(frame), motion.frameTranslations(frame), positions);
    return positions;
}

std::vector<Eigen::Vector3d> forwardKinematics(const Skeleton& skeleton, const Pose& pose)
{
    std::vector<Eigen::Vector3d> positions(skeleton.pointCount(), Eigen::Vector3d::Zero());
    forwardKinematics(skeleton, pose.rotations, pose.translations, positions);
    return positions;
}

void forwardKinematicsRange(const Motion& motion, int first, int count, std::span<Eigen::Vector3d> positions)
{
    first = std::clamp(first, 0, motion.frameCount());
    count = std::clamp(count, 0, motion.frameCount() - first);
    const Skeleton& skeleton = motion.skeleton();
    const size_t points = skeleton.pointCount();
    const size_t joints = skeleton.jointCount();
    const size_t translated = skeleton.translatedJointCount();
    if (positions.size() < points * count || count == 0)
        return;
    const FkPlan plan(skeleton);
    const Eigen::Quaterniond* rotations = motion.rotations().data() + first * joints;
    const Eigen::Vector3d* translations = motion.translations().data() + first * translated;
    const bool prefault = points * count * sizeof(Eigen::Vector3d) >= kPrefaultBytes;
    if (prefault)
        adviseHugePages(positions.data(), points * count * sizeof(Eigen::Vector3d));
    // Frames are independent: pieces of frames over the cores.
    runtime::parallelFor(count, runtime::grainFor(count, 10.0 * points), [&](long begin, long end) {
        if (prefault)
            populate(positions.data() + begin * points, (end - begin) * points * sizeof(Eigen::Vector3d));
        std::vector<Eigen::Quaterniond> global(joints);
        for (long f = begin; f < end; ++f)
            plan.run(rotations + f * joints, translations + f * translated, positions.data() + f * points,
                     global.data());
    });
}

std::vector<Eigen::Vector3d> forwardKinematicsRange(const Motion& motion, int first, int count)
{
    first = std::clamp(first, 0, motion.frameCount());
    count = std::clamp(count, 0, motion.frameCount() - first);
    // Eigen's Vector3d constructor leaves the memory untouched, so the pages
    // are first written by the workers, each on its own share.
    std::vector<Eigen::Vector3d> positions(static_cast<size_t>(motion.skeleton().pointCount()) * count);
    forwardKinematicsRange(motion, first, count, positions);
    return positions;
}

std::vector<Eigen::Vector3d> forwardKinematicsAll(const Motion& motion)
{
    return forwardKinematicsRange(motion, 0, motion.frameCount());
}

Ground estimateGround(const Motion& motion)
{
    return estimateGround(motion, forwardKinematicsAll(motion));
}

Ground estimateGround(const Motion& motion, std::span<const Eigen::Vector3d> allPositions)
{
    Ground ground;
    const Skeleton& skeleton = motion.skeleton();
    const int points = skeleton.pointCount();
    const int frames = motion.frameCount();
    // Positions that do not cover the clip (a caller bug) are not read.
    if (frames == 0 || points == 0 || allPositions.size() < static_cast<size_t>(frames) * points)
        return ground;

    // Up: the mean pelvis-to-head direction over the clip, snapped to an axis.
    // Without those roles, BVH's usual Y up.
    const int pelvis = skeleton.roleJoint(JointRole::Pelvis);
    const int head = skeleton.roleJoint(JointRole::Head);
    if (pelvis >= 0 && head >= 0) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int f = 0; f < frames; ++f)
        {
            const Eigen::Vector3d d = allPositions[size_t(f) * points + head] - allPositions[size_t(f) * points + pelvis];
            if (d.allFinite())
                sum += d.normalized();
        }
        if (sum.norm() > 1e-9) {
            Eigen::Index axis;
            sum.cwiseAbs().maxCoeff(&axis);
            ground.upAxis = static_cast<int>(axis);
            ground.upSign = sum[axis] < 0 ? -1.0 : 1.0;
        }
    }

    // Floor: the lowest point of each frame, preferring the feet and toes and
    // the end sites below them; a low percentile over frames so one glitched
    // frame or a jump does not move it.
    std::vector<int> lowPoints;
    for (JointRole role : {JointRole::LeftFoot, JointRole::RightFoot, JointRole::LeftToe, JointRole::RightToe}) {
        const int j = skeleton.roleJoint(role);
        if (j < 0)
            continue;
        lowPoints.push_back(j);
        for (int e = 0; e < skeleton.endSiteCount(); ++e) {
            for (int p = skeleton.endSites()[e].parent; p >= 0; p = skeleton.joint(p).parent) {
                if (p == j) {
                    lowPoints.push_back(skeleton.jointCount() + e);
                    break;
                }
            }
        }
    }
    if (lowPoints.empty()) {
        for (int i = 0; i < points; ++i)
            lowPoints.push_back(i);
    }
    std::sort(lowPoints.begin(), lowPoints.end());
    lowPoints.erase(std::unique(lowPoints.begin(), lowPoints.end()), lowPoints.end());
    std::vector<double> lowest(frames);
    for (int f = 0; f < frames; ++f) {
        double low = INFINITY;
        for (int i : lowPoints)
            low = std::min(low, ground.upSign * allPositions[size_t(f) * points + i][ground.upAxis]);
        lowest[f] = low;
    }
    const size_t k = static_cast<size_t>(0.05 * (frames - 1));
    std::nth_element(lowest.begin(), lowest.begin() + k, lowest.end());
    ground.floorHeight = std::isfinite(lowest[k]) ? lowest[k] : 0.0;
    return ground;
}

}  // namespace kinema
