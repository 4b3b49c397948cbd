#include "curveeditorcache.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema {

void CurveEditorCache::clear()
{
    m_joint = -1;
    m_euler.clear();
    m_translation.clear();
}

Eigen::Vector3d CurveEditorCache::solve(const Motion& motion, int frame) const
{
    const Eigen::Vector3d* near = frame > 0 ? &m_euler[frame - 1] : nullptr;
    return eulerFromQuaternion(motion.rotation(frame, m_joint), m_order, near);
}

void CurveEditorCache::rebuild(const Motion& motion, int joint)
{
    clear();
    if (joint < 0 || joint >= motion.jointCount())
        return;
    m_joint = joint;
    m_order = motion.skeleton().joint(joint).rotationOrder;
    const int n = motion.frameCount();
    m_euler.resize(n);
    for (int f = 0; f < n; ++f)
        m_euler[f] = solve(motion, f);
    if (motion.skeleton().joint(joint).translationSlot >= 0) {
        m_translation.resize(n);
        for (int f = 0; f < n; ++f)
            m_translation[f] = motion.localTranslation(f, joint);
    }
}

int CurveEditorCache::update(const Motion& motion, const std::vector<FrameSpan>& spans)
{
    if (isEmpty())
        return 0;
    if (motion.frameCount() != frameCount() || m_joint >= motion.jointCount()) {
        rebuild(motion, m_joint);
        return frameCount();
    }
    const int n = frameCount();
    int recomputed = 0;
    for (const FrameSpan& span : spans) {
        const int first = std::clamp(span.first, 0, n);
        const int end = std::clamp(span.end(), first, n);
        for (int f = first; f < end; ++f) {
            m_euler[f] = solve(motion, f);
            if (hasTranslation())
                m_translation[f] = motion.localTranslation(f, m_joint);
            ++recomputed;
        }
        // The frames after the span did not change, but their unwrapping was
        // chosen near the old values.
        for (int f = end; f < n && end > first; ++f) {
            const Eigen::Vector3d solved = solve(motion, f);
            ++recomputed;
            if ((solved - m_euler[f]).cwiseAbs().maxCoeff() < 1e-9)
                break;
            m_euler[f] = solved;
        }
    }
    return recomputed;
}

CurveEditorCache::Column CurveEditorCache::column(int channel, int first, int last) const
{
    Column c;
    first = std::max(first, 0);
    last = std::min(last, frameCount() - 1);
    if (first > last || !hasChannel(channel))
        return c;
    c.first = value(channel, first);
    c.last = value(channel, last);
    c.min = c.max = c.first;
    if (isTranslation(channel)) {
        const int axis = channel - 3;
        for (int f = first + 1; f <= last; ++f) {
            const double v = m_translation[f][axis];
            c.min = std::min(c.min, v);
            c.max = std::max(c.max, v);
        }
    } else {
        for (int f = first + 1; f <= last; ++f) {
            const double v = m_euler[f][channel];
            c.min = std::min(c.min, v);
            c.max = std::max(c.max, v);
        }
    }
    return c;
}

std::pair<double, double> CurveEditorCache::extent(bool translation, const bool shown[kChannelCount]) const
{
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (int channel = translation ? 3 : 0; channel < (translation ? 6 : 3); ++channel) {
        if (!shown[channel] || !hasChannel(channel))
            continue;
        const Column c = column(channel, 0, frameCount() - 1);
        lo = std::min(lo, c.min);
        hi = std::max(hi, c.max);
    }
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi))
        return {0.0, 0.0};
    return {lo, hi};
}

}  // namespace kinema
