#include "resample.h"

#include "quaternionspline.h"
#include "rotation.h"
#include "spline.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kinema {

namespace {

// Evaluates a motion between its frames. Frames are knots at unit spacing;
// the knot tangents (three-point, as QuaternionSpline computes them) are
// cached per frame the first time a sample needs them, since a retime
// evaluates each interval several times.
class FrameSampler {
public:
    FrameSampler(const Motion& motion, const ResampleOptions& options)
        : m_motion(motion), m_options(options), m_joints(motion.jointCount()),
          m_translated(motion.skeleton().translatedJointCount())
    {
        if (m_options.rotations == Interpolation::Cubic)
            m_rotationTangents.resize(static_cast<size_t>(motion.frameCount()) * m_joints);
        if (m_options.translations == Interpolation::Cubic)
            m_translationTangents.resize(static_cast<size_t>(motion.frameCount()) * m_translated);
        m_known.assign(motion.frameCount(), false);
    }

    // Writes the pose at frame time t into the rotation and translation arrays.
    void sample(double t, Eigen::Quaterniond* rotations, Eigen::Vector3d* translations)
    {
        const int frames = m_motion.frameCount();
        if (frames == 0)
            return;
        if (std::isnan(t))
            t = 0.0;
        t = std::clamp(t, 0.0, frames - 1.0);
        const int i = std::min(static_cast<int>(std::floor(t)), frames - 1);
        const double u = t - i;
        const auto r0 = m_motion.frameRotations(i);
        const auto p0 = m_motion.frameTranslations(i);
        if (u == 0.0 || i + 1 >= frames) {
            std::copy(r0.begin(), r0.end(), rotations);
            std::copy(p0.begin(), p0.end(), translations);
            return;
        }
        const auto r1 = m_motion.frameRotations(i + 1);
        const auto p1 = m_motion.frameTranslations(i + 1);
        if (m_options.rotations == Interpolation::Cubic || m_options.translations == Interpolation::Cubic) {
            tangents(i);
            tangents(i + 1);
        }
        for (int j = 0; j < m_joints; ++j) {
            if (m_options.rotations == Interpolation::Cubic)
                rotations[j] = QuaternionSpline::hermite(r0[j], rotationTangent(i, j), r1[j], rotationTangent(i + 1, j), u);
            else
                rotations[j] = slerpShortest(r0[j], r1[j], u);
        }
        for (int s = 0; s < m_translated; ++s) {
            if (m_options.translations == Interpolation::Cubic)
                translations[s] = hermite(p0[s], translationTangent(i, s), p1[s], translationTangent(i + 1, s), u);
            else
                translations[s] = p0[s] + u * (p1[s] - p0[s]);
        }
    }

private:
    Eigen::Vector3d& rotationTangent(int frame, int joint)
    {
        return m_rotationTangents[static_cast<size_t>(frame) * m_joints + joint];
    }
    Eigen::Vector3d& translationTangent(int frame, int slot)
    {
        return m_translationTangents[static_cast<size_t>(frame) * m_translated + slot];
    }

    void tangents(int f)
    {
        if (m_known[f])
            return;
        m_known[f] = true;
        const int frames = m_motion.frameCount();
        if (m_options.rotations == Interpolation::Cubic) {
            for (int j = 0; j < m_joints; ++j) {
                Eigen::Vector3d& v = rotationTangent(f, j);
                auto q = [&](int frame) -> const Eigen::Quaterniond& { return m_motion.rotation(frame, j); };
                if (frames < 3)
                    v = quaternionLog(q(0).conjugate() * q(1));
                else if (f == 0)
                    v = QuaternionSpline::startVelocity(q(0), 1.0, q(1), 1.0, q(2));
                else if (f == frames - 1)
                    v = QuaternionSpline::endVelocity(q(f - 2), 1.0, q(f - 1), 1.0, q(f));
                else
                    v = QuaternionSpline::knotVelocity(q(f - 1), 1.0, q(f), q(f + 1), 1.0);
            }
        }
        if (m_options.translations == Interpolation::Cubic) {
            for (int s = 0; s < m_translated; ++s) {
                auto p = [&](int frame) -> const Eigen::Vector3d& { return m_motion.frameTranslations(frame)[s]; };
                Eigen::Vector3d& m = translationTangent(f, s);
                if (frames < 3)
                    m = p(1) - p(0);
                else if (f == 0)
                    m = 0.5 * (-3.0 * p(0) + 4.0 * p(1) - p(2));
                else if (f == frames - 1)
                    m = 0.5 * (3.0 * p(f) - 4.0 * p(f - 1) + p(f - 2));
                else
                    m = 0.5 * (p(f + 1) - p(f - 1));
            }
        }
    }

    const Motion& m_motion;
    ResampleOptions m_options;
    int m_joints = 0;
    int m_translated = 0;
    std::vector<bool> m_known;
    std::vector<Eigen::Vector3d> m_rotationTangents;
    std::vector<Eigen::Vector3d> m_translationTangents;
};

}  // namespace

Pose samplePose(const Motion& motion, double frameTime, const ResampleOptions& options)
{
    if (motion.frameCount() == 0)
        return motion.restPose();
    Pose pose;
    pose.rotations.resize(motion.jointCount());
    pose.translations.resize(motion.skeleton().translatedJointCount());
    FrameSampler(motion, options).sample(frameTime, pose.rotations.data(), pose.translations.data());
    return pose;
}

Motion sampleAt(const Motion& motion, std::span<const double> frameTimes, const ResampleOptions& options)
{
    const int count = motion.frameCount() == 0 ? 0 : static_cast<int>(frameTimes.size());
    Motion out(motion.skeleton(), count, motion.frameTime());
    FrameSampler sampler(motion, options);
    for (int k = 0; k < count; ++k)
        sampler.sample(frameTimes[k], out.frameRotations(k).data(), out.frameTranslations(k).data());
    return out;
}

Motion resampleRange(const Motion& motion, int first, int last, int count, const ResampleOptions& options)
{
    const int frames = motion.frameCount();
    if (frames == 0 || count < 1)
        return Motion(motion.skeleton(), 0, motion.frameTime());
    first = std::clamp(first, 0, frames - 1);
    last = std::clamp(last, first, frames - 1);
    std::vector<double> times(count);
    for (int k = 0; k < count; ++k)
        times[k] = count == 1 ? first : first + (last - first) * (static_cast<double>(k) / (count - 1));
    times.back() = count == 1 ? first : last;  // no rounding at the end
    return sampleAt(motion, times, options);
}

bool replaceRange(Motion& motion, int first, int last, const Motion& frames)
{
    const Skeleton& skeleton = motion.skeleton();
    if (frames.jointCount() != motion.jointCount()
        || frames.skeleton().translatedJointCount() != skeleton.translatedJointCount())
        return false;
    const int total = motion.frameCount();
    first = std::clamp(first, 0, total);
    last = std::clamp(last, first - 1, total - 1);
    const int removed = last - first + 1;
    const int result = total - removed + frames.frameCount();
    const size_t joints = motion.jointCount();
    const size_t translated = skeleton.translatedJointCount();

    Motion out(skeleton, 0, motion.frameTime());
    out.resize(result);
    auto copy = [&](const Motion& from, int fromFrame, int count, int toFrame) {
        std::copy_n(from.rotations().begin() + fromFrame * joints, count * joints,
                    out.rotations().begin() + toFrame * joints);
        std::copy_n(from.translations().begin() + fromFrame * translated, count * translated,
                    out.translations().begin() + toFrame * translated);
    };
    copy(motion, 0, first, 0);
    copy(frames, 0, frames.frameCount(), first);
    copy(motion, last + 1, total - last - 1, first + frames.frameCount());
    motion = std::move(out);
    return true;
}

int retimeRange(Motion& motion, int first, int last, int count, const ResampleOptions& options)
{
    const int frames = motion.frameCount();
    if (frames == 0)
        return first - 1;
    first = std::clamp(first, 0, frames - 1);
    last = std::clamp(last, first, frames - 1);
    replaceRange(motion, first, last, resampleRange(motion, first, last, std::max(count, 0), options));
    return first + std::max(count, 0) - 1;
}

}  // namespace kinema
