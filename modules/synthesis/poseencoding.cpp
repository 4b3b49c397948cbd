#include "poseencoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kinema {

namespace {

// Blends of sign-aligned unit quaternions stay far from zero; a vector this
// short comes from a caller's zeros (or an extrapolation far outside the
// targets) and carries no direction to normalise.
constexpr double kMinimumQuaternionNorm = 1e-12;

}  // namespace

PoseEncoding::PoseEncoding(const Skeleton& skeleton, const Pose& reference, JointMask mask)
    : m_reference(reference), m_mask(std::move(mask))
{
    const int joints = skeleton.jointCount();
    if (m_mask.empty())
        m_mask = JointMask::all(joints);
    // The reference fills whatever the caller left out, so encode and decode
    // never index past it.
    m_reference.rotations.resize(joints, Eigen::Quaterniond::Identity());
    m_reference.translations.resize(skeleton.translatedJointCount(), Eigen::Vector3d::Zero());
    for (auto& q : m_reference.rotations) {
        const double norm = q.norm();
        q = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q.coeffs() / norm)
                                                                   : Eigen::Quaterniond::Identity();
    }
    for (int j = 0; j < joints; ++j) {
        if (!m_mask.contains(j))
            continue;
        m_joints.push_back(j);
        const int slot = skeleton.joint(j).translationSlot;
        if (slot >= 0 && slot < static_cast<int>(m_reference.translations.size()))
            m_translationSlots.push_back(slot);
    }
    m_size = 4 * static_cast<int>(m_joints.size()) + 3 * static_cast<int>(m_translationSlots.size());
}

void PoseEncoding::encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out) const
{
    encodeAligned(pose, out, nullptr);
}

void PoseEncoding::encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out,
                          const Eigen::Ref<const Eigen::VectorXd>& alignWith) const
{
    if (alignWith.size() != m_size) {
        encodeAligned(pose, out, nullptr);
        return;
    }
    const Eigen::VectorXd copy = alignWith;  // `out` may be `alignWith`
    encodeAligned(pose, out, &copy);
}

void PoseEncoding::encodeAligned(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out,
                                 const Eigen::VectorXd* alignWith) const
{
    if (out.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Quaterniond& ref = m_reference.rotations[j];
        Eigen::Vector4d q = j < static_cast<int>(pose.rotations.size()) ? pose.rotations[j].coeffs() : ref.coeffs();
        const Eigen::Vector4d side = alignWith ? Eigen::Vector4d(alignWith->segment<4>(k)) : ref.coeffs();
        if (q.dot(side) < 0.0)
            q = -q;
        out.segment<4>(k) = q;
        k += 4;
    }
    for (int slot : m_translationSlots) {
        out.segment<3>(k) = slot < static_cast<int>(pose.translations.size()) ? pose.translations[slot]
                                                                              : m_reference.translations[slot];
        k += 3;
    }
}

Eigen::VectorXd PoseEncoding::encode(const Pose& pose) const
{
    Eigen::VectorXd out(m_size);
    encode(pose, out);
    return out;
}

namespace {

constexpr size_t Dims = 3;  // 2D layouts have zeros in the third

// Prim's tree over n points (packed Dims coordinates), dense: n^2 / 2
// distances. The points not yet in the tree stay packed (position, distance
// to the tree, nearest tree point) and are scanned in memory order.
void primTree(std::vector<double> at, std::vector<int>& parent, std::vector<int>* order)
{
    const size_t n = parent.size();
    std::array<double, Dims> c;
    std::copy_n(at.begin(), Dims, c.begin());
    size_t left = n - 1;
    at.erase(at.begin(), at.begin() + Dims);
    std::vector<double> distance(left, std::numeric_limits<double>::infinity());
    std::vector<int> index(left), nearest(left, -1);
    for (size_t r = 0; r < left; ++r)
        index[r] = static_cast<int>(r + 1);
    int current = 0;
    while (true) {
        if (order)
            order->push_back(current);
        if (left == 0)
            break;
        size_t best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (size_t r = 0; r < left; ++r) {
            double d = 0.0;
            for (size_t k = 0; k < Dims; ++k)
                d += (at[r * Dims + k] - c[k]) * (at[r * Dims + k] - c[k]);
            // Branch free (the comparisons are unpredictable); a non-finite
            // distance never links, such a point stays with the reference.
            const bool closer = d < distance[r];
            distance[r] = closer ? d : distance[r];
            nearest[r] = closer ? current : nearest[r];
            const bool better = distance[r] < bestDistance;
            bestDistance = better ? distance[r] : bestDistance;
            best = better ? r : best;
        }
        current = index[best];
        parent[static_cast<size_t>(current)] = nearest[best];
        std::copy_n(at.begin() + static_cast<std::ptrdiff_t>(best * Dims), Dims, c.begin());
        --left;
        index[best] = index[left];
        nearest[best] = nearest[left];
        distance[best] = distance[left];
        std::copy_n(at.begin() + static_cast<std::ptrdiff_t>(left * Dims), Dims,
                    at.begin() + static_cast<std::ptrdiff_t>(best * Dims));
    }
}

}  // namespace

std::vector<int> PoseEncoding::alignmentParents(const Eigen::MatrixXd& positions, std::vector<int>* order)
{
    const auto n = static_cast<size_t>(positions.cols());
    std::vector<int> parent(n, -1);
    if (order)
        order->clear();
    if (n == 0)
        return parent;
    // Control spaces are 2D or 3D; a third coordinate of zeros links a 2D
    // layout the same way.
    std::vector<double> at(Dims * n, 0.0);
    for (size_t i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < std::min<Eigen::Index>(Dims, positions.rows()); ++k)
            at[Dims * i + static_cast<size_t>(k)] = positions(k, static_cast<Eigen::Index>(i));
    primTree(std::move(at), parent, order);
    return parent;
}

Eigen::MatrixXd PoseEncoding::encodeTargets(std::span<const Pose> poses, const Eigen::MatrixXd& positions) const
{
    const auto n = static_cast<Eigen::Index>(poses.size());
    Eigen::MatrixXd rows(n, m_size);
    Eigen::VectorXd side(m_size), encoded(m_size);
    // Without one position per pose there are no neighbours: the reference.
    if (positions.cols() != n) {
        for (Eigen::Index i = 0; i < n; ++i) {
            encodeAligned(poses[static_cast<size_t>(i)], encoded, nullptr);
            rows.row(i) = encoded.transpose();
        }
        return rows;
    }
    std::vector<int> order;
    const std::vector<int> parent = alignmentParents(positions, &order);
    for (int i : order) {
        const int p = parent[static_cast<size_t>(i)];
        if (p >= 0) {
            side = rows.row(p).transpose();
            encodeAligned(poses[static_cast<size_t>(i)], encoded, &side);
        } else {
            encodeAligned(poses[static_cast<size_t>(i)], encoded, nullptr);
        }
        rows.row(i) = encoded.transpose();
    }
    return rows;
}

void PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector, Pose& pose) const
{
    if (pose.rotations.size() != m_reference.rotations.size())
        pose.rotations = m_reference.rotations;
    if (pose.translations.size() != m_reference.translations.size())
        pose.translations = m_reference.translations;
    if (vector.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Vector4d q = vector.segment<4>(k);
        const double norm = q.norm();
        // No direction to normalise (or non-finite input): the reference
        // rotation rather than a NaN quaternion.
        pose.rotations[j] = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q / norm)
                                                                                   : m_reference.rotations[j];
        k += 4;
    }
    for (int slot : m_translationSlots) {
        const Eigen::Vector3d t = vector.segment<3>(k);
        pose.translations[slot] = t.allFinite() ? t : m_reference.translations[slot];
        k += 3;
    }
}

Pose PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector) const
{
    Pose pose = m_reference;
    decode(vector, pose);
    return pose;
}

}  // namespace kinema
