#include "forwardkinematics.h"

#include <algorithm>
#include <thread>

namespace kinema {

void forwardKinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> rotations,
                       std::span<const Eigen::Vector3d> translations, std::span<Eigen::Vector3d> positions,
                       std::span<Eigen::Quaterniond> globalRotations)
{
    const int jointCount = skeleton.jointCount();
    const auto& joints = skeleton.joints();
    // Rotation matrices compose faster than quaternions when every joint also
    // transforms a vector, and 31 to 165 joints fit on the stack comfortably.
    constexpr int kStackJoints = 256;
    Eigen::Matrix3d stackGlobal[kStackJoints];
    std::vector<Eigen::Matrix3d> heapGlobal;
    Eigen::Matrix3d* global = stackGlobal;
    if (jointCount > kStackJoints) {
        heapGlobal.resize(jointCount);
        global = heapGlobal.data();
    }
    for (int i = 0; i < jointCount; ++i) {
        const Joint& joint = joints[i];
        const Eigen::Vector3d local = joint.translationSlot >= 0 ? translations[joint.translationSlot] : joint.offset;
        const Eigen::Matrix3d localRotation = rotations[i].toRotationMatrix();
        if (joint.parent < 0) {
            positions[i] = local;
            global[i] = localRotation;
        } else {
            positions[i] = positions[joint.parent] + global[joint.parent] * local;
            global[i] = global[joint.parent] * localRotation;
        }
    }
    const auto& sites = skeleton.endSites();
    for (size_t e = 0; e < sites.size(); ++e)
        positions[jointCount + e] = positions[sites[e].parent] + global[sites[e].parent] * sites[e].offset;
    if (!globalRotations.empty()) {
        for (int i = 0; i < jointCount; ++i)
            globalRotations[i] = Eigen::Quaterniond(global[i]);
    }
}

std::vector<Eigen::Vector3d> forwardKinematics(const Motion& motion, int frame)
{
    std::vector<Eigen::Vector3d> positions(motion.skeleton().pointCount());
    forwardKinematics(motion.skeleton(), motion.frameRotations(frame), motion.frameTranslations(frame), positions);
    return positions;
}

std::vector<Eigen::Vector3d> forwardKinematics(const Skeleton& skeleton, const Pose& pose)
{
    std::vector<Eigen::Vector3d> positions(skeleton.pointCount());
    forwardKinematics(skeleton, pose.rotations, pose.translations, positions);
    return positions;
}

std::vector<Eigen::Vector3d> forwardKinematicsRange(const Motion& motion, int first, int count)
{
    first = std::clamp(first, 0, motion.frameCount());
    count = std::clamp(count, 0, motion.frameCount() - first);
    const size_t points = motion.skeleton().pointCount();
    std::vector<Eigen::Vector3d> positions(points * count);
    auto work = [&](int begin, int end) {
        for (int f = begin; f < end; ++f) {
            forwardKinematics(motion.skeleton(), motion.frameRotations(first + f), motion.frameTranslations(first + f),
                              std::span(positions.data() + f * points, points));
        }
    };
    // Threads pay off only when there is enough work to hide their start-up.
    const int threads = count * static_cast<long>(points) > 20000
                            ? std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8)
                            : 1;
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
    work(0, count / threads);
    for (auto& thread : pool)
        thread.join();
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
    if (frames == 0 || points == 0)
        return ground;

    // Up: the mean pelvis-to-head direction over the clip, snapped to an axis.
    // Without those roles, BVH's usual Y up.
    const int pelvis = skeleton.roleJoint(JointRole::Pelvis);
    const int head = skeleton.roleJoint(JointRole::Head);
    if (pelvis >= 0 && head >= 0) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int f = 0; f < frames; ++f)
            sum += (allPositions[f * points + head] - allPositions[f * points + pelvis]).normalized();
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
    std::vector<double> lowest(frames);
    for (int f = 0; f < frames; ++f) {
        double low = INFINITY;
        for (int i : lowPoints)
            low = std::min(low, ground.upSign * allPositions[f * points + i][ground.upAxis]);
        lowest[f] = low;
    }
    const size_t k = static_cast<size_t>(0.05 * (frames - 1));
    std::nth_element(lowest.begin(), lowest.begin() + k, lowest.end());
    ground.floorHeight = lowest[k];
    return ground;
}

}  // namespace kinema
