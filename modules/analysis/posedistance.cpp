#include "posedistance.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

bool usable(double w)
{
    return std::isfinite(w) && w >= 0.0;
}

void mergeWeights(std::vector<double>& target, const std::vector<double>& defaults, std::vector<double> given)
{
    target = defaults;
    if (given.size() != defaults.size())
        return;
    for (size_t i = 0; i < given.size(); ++i)
        if (usable(given[i]))
            target[i] = given[i];
}

Eigen::Vector3d upVector(const Ground& ground)
{
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    up[std::clamp(ground.upAxis, 0, 2)] = ground.upSign < 0 ? -1.0 : 1.0;
    return up;
}

double heightOf(const Skeleton& skeleton)
{
    const double h = skeleton.height();
    return h > 0.0 && std::isfinite(h) ? h : 1.0;
}

int pelvisOf(const Skeleton& skeleton)
{
    const int pelvis = skeleton.roleJoint(JointRole::Pelvis);
    return pelvis >= 0 ? pelvis : 0;
}

}  // namespace

PoseDistance::PoseDistance(const Skeleton& skeleton)
    : m_pointWeights(hierarchyWeights(skeleton)),
      m_jointWeights(m_pointWeights.begin(), m_pointWeights.begin() + skeleton.jointCount()),
      m_defaultPointWeights(m_pointWeights), m_defaultJointWeights(m_jointWeights)
{
    const double h = heightOf(skeleton);
    m_defaultRootPositionWeight = m_rootPositionWeight = 1.0 / (h * h);
}

std::vector<double> PoseDistance::hierarchyWeights(const Skeleton& skeleton)
{
    std::vector<double> weights(skeleton.pointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.joint(j).parent;
        weights[j] = p >= 0 ? weights[p] + 1.0 : 1.0;
    }
    for (int e = 0; e < skeleton.endSiteCount(); ++e) {
        const int p = skeleton.endSites()[e].parent;
        weights[skeleton.jointCount() + e] = p >= 0 && p < skeleton.jointCount() ? weights[p] + 1.0 : 1.0;
    }
    return weights;
}

std::vector<double> PoseDistance::uniformWeights(const Skeleton& skeleton)
{
    return std::vector<double>(skeleton.pointCount(), 1.0);
}

void PoseDistance::setPointWeights(std::vector<double> weights)
{
    mergeWeights(m_pointWeights, m_defaultPointWeights, std::move(weights));
}

void PoseDistance::setJointWeights(std::vector<double> weights)
{
    mergeWeights(m_jointWeights, m_defaultJointWeights, std::move(weights));
}

void PoseDistance::setRootPositionWeight(double w0)
{
    m_rootPositionWeight = usable(w0) ? w0 : m_defaultRootPositionWeight;
}

double PoseDistance::positional(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b) const
{
    const size_t n = std::min({a.size(), b.size(), m_pointWeights.size()});
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i)
        sum += m_pointWeights[i] * (a[i] - b[i]).squaredNorm();
    return sum;
}

double PoseDistance::rotational(const Pose& a, const Pose& b) const
{
    double sum = 0.0;
    // The root's local position: its translation channels when it has them.
    if (!a.translations.empty() && !b.translations.empty())
        sum += m_rootPositionWeight * (a.translations[0] - b.translations[0]).squaredNorm();
    const size_t n = std::min({a.rotations.size(), b.rotations.size(), m_jointWeights.size()});
    for (size_t j = 0; j < n; ++j) {
        const double dot = a.rotations[j].normalized().dot(b.rotations[j].normalized());
        sum += m_jointWeights[j] * std::max(0.0, 1.0 - dot * dot);
    }
    return sum;
}

Eigen::Quaterniond PoseDistance::headingInverse(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                                                const Eigen::Quaterniond& rootRotation, const Ground& ground)
{
    const Eigen::Vector3d up = upVector(ground);
    const int n = static_cast<int>(positions.size());
    auto lateral = [&](JointRole left, JointRole right, Eigen::Vector3d& out) {
        const int l = skeleton.roleJoint(left), r = skeleton.roleJoint(right);
        if (l < 0 || r < 0 || l >= n || r >= n)
            return false;
        out = positions[r] - positions[l];
        return true;
    };
    Eigen::Vector3d side;
    if (!lateral(JointRole::LeftHip, JointRole::RightHip, side) &&
        !lateral(JointRole::LeftShoulder, JointRole::RightShoulder, side))
        side = rootRotation.normalized() * Eigen::Vector3d::UnitX();
    Eigen::Vector3d horizontal = side - side.dot(up) * up;
    if (!horizontal.allFinite() || horizontal.norm() < 1e-9)
        return Eigen::Quaterniond::Identity();
    horizontal.normalize();
    // A fixed horizontal direction for every frame and clip of this up axis.
    Eigen::Vector3d reference = Eigen::Vector3d::Zero();
    reference[(std::clamp(ground.upAxis, 0, 2) + 1) % 3] = 1.0;
    const double angle = std::atan2(up.dot(horizontal.cross(reference)), horizontal.dot(reference));
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, up));
}

void PoseDistance::transformPositions(const Skeleton& skeleton, std::span<Eigen::Vector3d> positions,
                                      const Eigen::Quaterniond& rootRotation, const Ground& ground, PoseSpace space)
{
    if (space.rootAligned && !positions.empty()) {
        const Eigen::Quaterniond turn = headingInverse(skeleton, positions, rootRotation, ground);
        const int axis = std::clamp(ground.upAxis, 0, 2);
        const int pelvis = std::min(pelvisOf(skeleton), static_cast<int>(positions.size()) - 1);
        // Origin: the pelvis dropped to the floor, so the vertical coordinate
        // is the height above the floor and the horizontal ones are relative.
        Eigen::Vector3d origin = positions[pelvis];
        origin[axis] = (ground.upSign < 0 ? -1.0 : 1.0) * ground.floorHeight;
        for (auto& p : positions)
            p = turn * (p - origin);
    }
    if (space.scaleFree) {
        const double inv = 1.0 / heightOf(skeleton);
        for (auto& p : positions)
            p *= inv;
    }
}

std::vector<Eigen::Vector3d> PoseDistance::positionsIn(const Motion& motion, int frame, const Ground& ground,
                                                       PoseSpace space)
{
    if (frame < 0 || frame >= motion.frameCount())
        return std::vector<Eigen::Vector3d>(motion.skeleton().pointCount(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> positions = forwardKinematics(motion, frame);
    const Eigen::Quaterniond root =
        motion.jointCount() > 0 ? motion.rotation(frame, 0) : Eigen::Quaterniond::Identity();
    transformPositions(motion.skeleton(), positions, root, ground, space);
    return positions;
}

double PoseDistance::positional(const Motion& a, int frameA, const Ground& groundA, const Motion& b, int frameB,
                                const Ground& groundB, PoseSpace space) const
{
    return positional(positionsIn(a, frameA, groundA, space), positionsIn(b, frameB, groundB, space));
}

double PoseDistance::positional(const Motion& a, int frameA, const Motion& b, int frameB) const
{
    return positional(a, frameA, Ground{}, b, frameB, Ground{}, PoseSpace{});
}

double PoseDistance::rotational(const Motion& a, int frameA, const Ground& groundA, const Motion& b, int frameB,
                                const Ground& groundB, PoseSpace space) const
{
    if (frameA < 0 || frameA >= a.frameCount() || frameB < 0 || frameB >= b.frameCount())
        return 0.0;
    Pose pa = a.pose(frameA), pb = b.pose(frameB);
    if (!space.rootAligned && !space.scaleFree)
        return rotational(pa, pb);
    // The root term compares the root joint's position in `space`; the root
    // rotation loses the same heading, the other joints are local already.
    auto prepare = [&](const Motion& m, int frame, const Ground& ground, Pose& pose, Eigen::Vector3d& rootPosition) {
        std::vector<Eigen::Vector3d> positions = forwardKinematics(m, frame);
        const Eigen::Quaterniond root = pose.rotations.empty() ? Eigen::Quaterniond::Identity() : pose.rotations[0];
        if (space.rootAligned && !pose.rotations.empty())
            pose.rotations[0] = headingInverse(m.skeleton(), positions, root, ground) * root;
        transformPositions(m.skeleton(), positions, root, ground, space);
        rootPosition = positions.empty() ? Eigen::Vector3d::Zero() : positions[0];
    };
    Eigen::Vector3d rootA, rootB;
    prepare(a, frameA, groundA, pa, rootA);
    prepare(b, frameB, groundB, pb, rootB);
    double w0 = m_rootPositionWeight;
    if (space.scaleFree) {
        const double h = heightOf(a.skeleton());
        w0 *= h * h;
    }
    pa.translations.clear();
    pb.translations.clear();
    return w0 * (rootA - rootB).squaredNorm() + rotational(pa, pb);
}

double PoseDistance::rotational(const Motion& a, int frameA, const Motion& b, int frameB) const
{
    if (frameA < 0 || frameA >= a.frameCount() || frameB < 0 || frameB >= b.frameCount())
        return 0.0;
    return rotational(a.pose(frameA), b.pose(frameB));
}

}  // namespace kinema
