#include "clip.h"

#include <algorithm>

namespace kinema {

int KeyPoseSet::indexOf(int frame) const
{
    const auto it = std::lower_bound(frames.begin(), frames.end(), frame);
    return it != frames.end() && *it == frame ? static_cast<int>(it - frames.begin()) : -1;
}

bool KeyPoseSet::operator==(const KeyPoseSet& other) const
{
    return method == other.method && target.kind == other.target.kind && target.value == other.target.value &&
           frames == other.frames && bars == other.bars;
}

DisplacementKey KeyPoseSet::resolvedBar(int frame, int frameCount) const
{
    const double last = std::max(frameCount - 1, 0);
    const double key = std::clamp(static_cast<double>(frame), 0.0, last);
    // Neighbours: the nearest key frames strictly before and after `frame`.
    const auto next = std::upper_bound(frames.begin(), frames.end(), frame);
    auto previous = std::lower_bound(frames.begin(), frames.end(), frame);
    const bool hasPrevious = previous != frames.begin();
    const bool hasNext = next != frames.end();
    double before = hasPrevious ? 0.5 * (frame - *std::prev(previous)) : key;
    double after = hasNext ? 0.5 * (*next - frame) : last - key;
    if (const auto bar = bars.find(frame); bar != bars.end()) {
        if (bar->second.before >= 0.0)
            before = bar->second.before;
        if (bar->second.after >= 0.0)
            after = bar->second.after;
    }
    DisplacementKey out;
    out.key = key;
    out.start = std::clamp(key - before, 0.0, key);
    out.end = std::clamp(key + after, key, last);
    return out;
}

Clip prepareClip(Motion motion, const QString& name, const QString& sourcePath,
                 const std::function<bool(double)>& progress, bool* cancelled)
{
    if (cancelled)
        *cancelled = false;
    Clip clip;
    clip.name = name;
    clip.sourcePath = sourcePath;
    bool stopped = false;
    // Ground and limits are quick next to key pose extraction; they get the
    // first tenth of the bar.
    auto report = [&](double fraction) {
        if (!stopped && progress && !progress(std::clamp(fraction, 0.0, 1.0)))
            stopped = true;
        return !stopped;
    };
    clip.ground = estimateGround(motion);
    clip.limits = JointLimits::fromMotion(motion);
    if (report(0.1)) {
        KeyPoseOptions options;
        options.target = clip.keyPoses.target;
        options.progress = [&](double fraction) { return report(0.1 + 0.9 * fraction); };
        clip.keyPoses.frames = KeyPoseExtractor::extract(motion, clip.keyPoses.method, options);
    }
    if (stopped) {
        clip.keyPoses.frames.clear();
        if (cancelled)
            *cancelled = true;
    } else {
        report(1.0);
    }
    clip.motion = std::move(motion);
    return clip;
}

}  // namespace kinema
