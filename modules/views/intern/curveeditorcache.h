#pragma once

#include <document/motiondelta.h>
#include <motion/motion.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace kinema {

// The per-frame channel values of one joint that the curve editor draws: its
// local Euler angles in its own rotation order, unwrapped from frame to frame
// (each frame solved near the previous one, so a curve never jumps by 360),
// and its local translation when it has position channels.
//
// Kept between paints so that panning a 49,060-frame clip reads a flat array
// instead of converting quaternions, and updated span by span when frames
// change so that a drag costs what it touched.
class CurveEditorCache {
public:
    // Channel indices: 0..2 rotation X, Y, Z (degrees), 3..5 translation X, Y, Z.
    static constexpr int kChannelCount = 6;
    static bool isTranslation(int channel) { return channel >= 3; }

    void clear();
    void rebuild(const Motion& motion, int joint);
    // Recomputes the frames of `spans`. Past each span's end, frames are
    // recomputed only while the unwrapped solution differs from the cached one
    // (an edit that moved a curve across a 360 branch shifts what follows);
    // usually that is one frame. Returns the number of frames recomputed.
    // A motion whose frame count changed is rebuilt whole.
    int update(const Motion& motion, const std::vector<FrameSpan>& spans);

    bool isEmpty() const { return m_joint < 0; }
    int joint() const { return m_joint; }
    RotationOrder order() const { return m_order; }
    int frameCount() const { return static_cast<int>(m_euler.size()); }
    bool hasTranslation() const { return !m_translation.empty(); }
    bool hasChannel(int channel) const
    {
        return !isEmpty() && channel >= 0 && channel < kChannelCount && (!isTranslation(channel) || hasTranslation());
    }

    const Eigen::Vector3d& euler(int frame) const { return m_euler[frame]; }
    double value(int channel, int frame) const
    {
        return isTranslation(channel) ? m_translation[frame][channel - 3] : m_euler[frame][channel];
    }

    // Extremes and end samples of one channel over frames [first, last]
    // (clipped to the cache): what one pixel column of a decimated curve needs.
    struct Column {
        double min = 0.0;
        double max = 0.0;
        double first = 0.0;
        double last = 0.0;
    };
    Column column(int channel, int first, int last) const;
    // Min and max over all frames of the rotation (or translation) channels
    // whose flag in `shown` is set; {0, 0} when none.
    std::pair<double, double> extent(bool translation, const bool shown[kChannelCount]) const;

private:
    Eigen::Vector3d solve(const Motion& motion, int frame) const;

    int m_joint = -1;
    RotationOrder m_order = RotationOrder::ZYX;
    std::vector<Eigen::Vector3d> m_euler;
    std::vector<Eigen::Vector3d> m_translation;
};

}  // namespace kinema
