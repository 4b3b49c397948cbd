#include "motiondelta.h"

#include <algorithm>
#include <cstring>

namespace kinema {

namespace {

template <typename T> std::size_t heapBytes(const std::vector<T>& v)
{
    return v.capacity() * sizeof(T);
}

}  // namespace

FrameSlots::FrameSlots(std::vector<FrameSpan> spans, int frameCount)
{
    std::vector<FrameSpan> clipped;
    clipped.reserve(spans.size());
    for (const FrameSpan& s : spans) {
        // 64-bit ends: a caller's huge count must not overflow first + count.
        const long long first = std::max<long long>(s.first, 0);
        const long long end = std::min<long long>(static_cast<long long>(s.first) + s.count, frameCount);
        if (end > first)
            clipped.push_back({static_cast<int>(first), static_cast<int>(end - first)});
    }
    std::sort(clipped.begin(), clipped.end(), [](const FrameSpan& a, const FrameSpan& b) { return a.first < b.first; });
    for (const FrameSpan& s : clipped) {
        if (!m_spans.empty() && s.first <= m_spans.back().end())
            m_spans.back().count = std::max(m_spans.back().end(), s.end()) - m_spans.back().first;
        else
            m_spans.push_back(s);
    }
    m_start.reserve(m_spans.size());
    for (const FrameSpan& s : m_spans) {
        m_start.push_back(m_covered);
        m_covered += s.count;
    }
}

int FrameSlots::slotOf(int frame) const
{
    auto it =
        std::upper_bound(m_spans.begin(), m_spans.end(), frame, [](int f, const FrameSpan& s) { return f < s.first; });
    if (it == m_spans.begin())
        return -1;
    --it;
    if (!it->contains(frame))
        return -1;
    const auto index = static_cast<std::size_t>(it - m_spans.begin());
    return m_start[index] + (frame - it->first);
}

int FrameSlots::frameOf(int slot) const
{
    if (slot < 0 || slot >= m_covered)
        return -1;
    auto it = std::upper_bound(m_start.begin(), m_start.end(), slot);
    const auto index = static_cast<std::size_t>(it - m_start.begin()) - 1;
    return m_spans[index].first + (slot - m_start[index]);
}

MotionDelta MotionDelta::capture(const Motion& motion, std::vector<FrameSpan> spans, const JointMask& joints)
{
    MotionDelta d;
    const Skeleton& skeleton = motion.skeleton();
    const int jointCount = skeleton.jointCount();
    d.m_frames = FrameSlots(std::move(spans), motion.frameCount());

    // The mask is kept at the skeleton's size whatever size the caller's had,
    // so slot look-ups never index past either.
    d.m_joints = JointMask(jointCount);
    d.m_slotOfJoint.assign(jointCount, -1);
    d.m_translationSlotOfJoint.assign(jointCount, -1);
    for (int j = 0; j < jointCount; ++j) {
        if (!joints.contains(j))
            continue;
        d.m_joints.set(j);
        d.m_slotOfJoint[j] = static_cast<int>(d.m_jointOfSlot.size());
        d.m_jointOfSlot.push_back(j);
        if (skeleton.joint(j).translationSlot >= 0) {
            d.m_translationSlotOfJoint[j] = static_cast<int>(d.m_translatedJointOfSlot.size());
            d.m_translatedJointOfSlot.push_back(j);
        }
    }

    const std::size_t jointSlots = d.m_jointOfSlot.size();
    const std::size_t trSlots = d.m_translatedJointOfSlot.size();
    d.m_before.reserve(d.coveredFrames() * jointSlots);
    d.m_beforeTr.reserve(d.coveredFrames() * trSlots);
    for (const FrameSpan& s : d.m_frames.spans()) {
        for (int f = s.first; f < s.end(); ++f) {
            const auto rotations = motion.frameRotations(f);
            for (int j : d.m_jointOfSlot)
                d.m_before.push_back(rotations[j]);
            const auto translations = motion.frameTranslations(f);
            for (int j : d.m_translatedJointOfSlot)
                d.m_beforeTr.push_back(translations[skeleton.joint(j).translationSlot]);
        }
    }
    d.m_after = d.m_before;
    d.m_afterTr = d.m_beforeTr;
    return d;
}

int MotionDelta::jointSlot(int joint) const
{
    if (joint < 0 || joint >= static_cast<int>(m_slotOfJoint.size()))
        return -1;
    return m_slotOfJoint[joint];
}

int MotionDelta::translationSlot(int joint) const
{
    if (joint < 0 || joint >= static_cast<int>(m_translationSlotOfJoint.size()))
        return -1;
    return m_translationSlotOfJoint[joint];
}

const Eigen::Quaterniond& MotionDelta::before(int frameSlot, int jointSlot) const
{
    return m_before[static_cast<std::size_t>(frameSlot) * m_jointOfSlot.size() + jointSlot];
}

const Eigen::Quaterniond& MotionDelta::after(int frameSlot, int jointSlot) const
{
    return m_after[static_cast<std::size_t>(frameSlot) * m_jointOfSlot.size() + jointSlot];
}

Eigen::Quaterniond& MotionDelta::after(int frameSlot, int jointSlot)
{
    return m_after[static_cast<std::size_t>(frameSlot) * m_jointOfSlot.size() + jointSlot];
}

const Eigen::Vector3d& MotionDelta::beforeTranslation(int frameSlot, int translationSlot) const
{
    return m_beforeTr[static_cast<std::size_t>(frameSlot) * m_translatedJointOfSlot.size() + translationSlot];
}

const Eigen::Vector3d& MotionDelta::afterTranslation(int frameSlot, int translationSlot) const
{
    return m_afterTr[static_cast<std::size_t>(frameSlot) * m_translatedJointOfSlot.size() + translationSlot];
}

Eigen::Vector3d& MotionDelta::afterTranslation(int frameSlot, int translationSlot)
{
    return m_afterTr[static_cast<std::size_t>(frameSlot) * m_translatedJointOfSlot.size() + translationSlot];
}

namespace {

// Writes one side of a delta. A motion whose layout does not match the one the
// delta was captured from (another clip, a resized one) is left untouched
// rather than written out of bounds.
void write(Motion& motion, const std::vector<FrameSpan>& spans, const std::vector<int>& jointOfSlot,
           const std::vector<int>& translatedJointOfSlot, std::size_t maskSize,
           const std::vector<Eigen::Quaterniond>& rotations, const std::vector<Eigen::Vector3d>& translations)
{
    if (spans.empty() || static_cast<std::size_t>(motion.jointCount()) != maskSize ||
        spans.back().end() > motion.frameCount())
        return;
    const Skeleton& skeleton = motion.skeleton();
    std::vector<int> trIndex;
    trIndex.reserve(translatedJointOfSlot.size());
    for (int j : translatedJointOfSlot)
        trIndex.push_back(skeleton.joint(j).translationSlot);
    const Eigen::Quaterniond* r = rotations.data();
    const Eigen::Vector3d* t = translations.data();
    for (const FrameSpan& s : spans) {
        for (int f = s.first; f < s.end(); ++f) {
            const auto frameRotations = motion.frameRotations(f);
            for (int j : jointOfSlot)
                frameRotations[j] = *r++;
            const auto frameTranslations = motion.frameTranslations(f);
            for (int slot : trIndex)
                frameTranslations[slot] = *t++;
        }
    }
}

}  // namespace

void MotionDelta::applyAfter(Motion& motion) const
{
    write(motion, m_frames.spans(), m_jointOfSlot, m_translatedJointOfSlot, m_slotOfJoint.size(), m_after, m_afterTr);
}

void MotionDelta::applyBefore(Motion& motion) const
{
    write(motion, m_frames.spans(), m_jointOfSlot, m_translatedJointOfSlot, m_slotOfJoint.size(), m_before, m_beforeTr);
}

bool MotionDelta::isIdentity() const
{
    // Bitwise comparison of the coefficients: -0.0 vs 0.0 or a NaN payload is a
    // change as far as bit-exact undo is concerned.
    auto same = [](const auto& a, const auto& b) {
        return a.size() == b.size() &&
               (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a.front())) == 0);
    };
    return same(m_before, m_after) && same(m_beforeTr, m_afterTr);
}

bool MotionDelta::mergeWith(const MotionDelta& newer)
{
    if (newer.m_frames.spans() != m_frames.spans() || !(newer.m_joints == m_joints) ||
        newer.m_after.size() != m_after.size() || newer.m_afterTr.size() != m_afterTr.size())
        return false;
    m_after = newer.m_after;
    m_afterTr = newer.m_afterTr;
    return true;
}

std::size_t MotionDelta::byteSize() const
{
    return m_frames.spans().capacity() * sizeof(FrameSpan) + m_frames.spans().size() * sizeof(int) +
           heapBytes(m_jointOfSlot) + heapBytes(m_slotOfJoint) + heapBytes(m_translatedJointOfSlot) +
           heapBytes(m_translationSlotOfJoint) + heapBytes(m_before) + heapBytes(m_after) + heapBytes(m_beforeTr) +
           heapBytes(m_afterTr) + (m_joints.size() + 7) / 8;
}

}  // namespace kinema
