#include "skeleton.h"

#include <algorithm>
#include <array>

namespace kinema {

namespace {
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                          "Xrotation", "Yrotation", "Zrotation"};
}

std::string_view channelName(Channel channel)
{
    return kChannelNames[static_cast<int>(channel)];
}

std::optional<Channel> channelFromName(std::string_view name)
{
    for (size_t i = 0; i < kChannelNames.size(); ++i)
        if (kChannelNames[i] == name)
            return static_cast<Channel>(i);
    return std::nullopt;
}

int Skeleton::addJoint(Joint joint)
{
    std::array<int, 3> axes{};
    int rotationCount = 0;
    bool hasPosition = false;
    for (Channel c : joint.channels) {
        if (isPositionChannel(c))
            hasPosition = true;
        else if (rotationCount < 3)
            axes[rotationCount++] = channelAxis(c);
    }
    // A layout with fewer than three rotation channels keeps the listed axes
    // first; the missing ones follow in X, Y, Z order and always hold zero.
    for (int axis = 0; axis < 3 && rotationCount < 3; ++axis) {
        if (std::find(axes.begin(), axes.begin() + rotationCount, axis) == axes.begin() + rotationCount)
            axes[rotationCount++] = axis;
    }
    if (auto order = rotationOrderFromAxes(axes[0], axes[1], axes[2]))
        joint.rotationOrder = *order;
    // Parents come first: anything else would make FK read a joint it has not
    // placed yet, so such a joint becomes a root.
    if (joint.parent < -1 || joint.parent >= jointCount())
        joint.parent = -1;
    joint.translationSlot = hasPosition ? m_translatedJoints++ : -1;
    m_joints.push_back(std::move(joint));
    return jointCount() - 1;
}

void Skeleton::addEndSite(EndSite site)
{
    // An end site hangs off an existing joint; one without is meaningless.
    if (site.parent < 0 || site.parent >= jointCount())
        return;
    m_endSites.push_back(site);
}

int Skeleton::channelCount() const
{
    int count = 0;
    for (const Joint& j : m_joints)
        count += static_cast<int>(j.channels.size());
    return count;
}

int Skeleton::findJoint(std::string_view name) const
{
    for (int i = 0; i < jointCount(); ++i)
        if (m_joints[i].name == name)
            return i;
    return -1;
}

std::vector<int> Skeleton::children(int joint) const
{
    std::vector<int> out;
    for (int i = joint + 1; i < jointCount(); ++i)
        if (m_joints[i].parent == joint)
            out.push_back(i);
    return out;
}

int Skeleton::depth(int joint) const
{
    if (joint < 0 || joint >= jointCount())
        return -1;
    int d = 0;
    for (int p = m_joints[joint].parent; p >= 0; p = m_joints[p].parent)
        ++d;
    return d;
}

std::vector<Eigen::Vector3d> Skeleton::restPositions() const
{
    std::vector<Eigen::Vector3d> positions(pointCount());
    for (int i = 0; i < jointCount(); ++i) {
        const int p = m_joints[i].parent;
        positions[i] = (p >= 0 ? positions[p] : Eigen::Vector3d::Zero()) + m_joints[i].offset;
    }
    for (int e = 0; e < endSiteCount(); ++e)
        positions[jointCount() + e] = positions[m_endSites[e].parent] + m_endSites[e].offset;
    return positions;
}

double Skeleton::height() const
{
    const auto positions = restPositions();
    if (positions.empty())
        return 0.0;
    Eigen::Vector3d lo = positions.front(), hi = positions.front();
    for (const auto& p : positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).maxCoeff();
}

}  // namespace kinema
