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

DisplacementKey KeyPoseSet::resolvedBar(int frame, const Motion& motion, int joint, const JointRotations* asWas) const
{
    const int frameCount = motion.frameCount();
    const double last = std::max(frameCount - 1, 0);
    const double key = std::clamp(static_cast<double>(frame), 0.0, last);
    const auto bar = bars.find(frame);
    const bool autoBefore = bar == bars.end() || bar->second.before < 0.0;
    const bool autoAfter = bar == bars.end() || bar->second.after < 0.0;
    double before = autoBefore ? 0.0 : bar->second.before;
    double after = autoAfter ? 0.0 : bar->second.after;
    if ((autoBefore || autoAfter) && frameCount > 0) {
        const MovementSpan span =
            asWas && *asWas && joint >= 0
                ? MovementSpanFinder::find(*asWas, frameCount, motion.frameTime(), static_cast<int>(key))
                : MovementSpanFinder::find(motion, joint, static_cast<int>(key));
        if (autoBefore)
            before = span.before;
        if (autoAfter)
            after = span.after;
    }
    DisplacementKey out;
    out.key = key;
    out.start = std::clamp(key - before, 0.0, key);
    out.end = std::clamp(key + after, key, last);
    return out;
}

std::vector<DisplacementKey> KeyPoseSet::editBars(const std::vector<int>& selected, const Motion& motion, int joint,
                                                  const JointRotations* asWas) const
{
    std::vector<DisplacementKey> out;
    out.reserve(selected.size());
    for (int key : selected)
        out.push_back(resolvedBar(key, motion, joint, asWas));
    auto autoSide = [&](int key, bool after) {
        const auto bar = bars.find(key);
        return bar == bars.end() || (after ? bar->second.after : bar->second.before) < 0.0;
    };
    // Too close to fade out and back in slowly: a gap shorter than two of
    // the movement span's floors would dip in a notch the floor exists to
    // prevent.
    const double frameTime = motion.frameTime() > 0.0 ? motion.frameTime() : 1.0 / 30.0;
    const double holdBelow = 2.0 * MovementSpanOptions{}.floorSeconds / frameTime;
    for (size_t i = 0; i + 1 < selected.size(); ++i) {
        const int a = selected[i], b = selected[i + 1];
        if (a >= b || !autoSide(a, true) || !autoSide(b, false) || out[i].end < out[i + 1].start)
            continue;
        const int ia = indexOf(a), ib = indexOf(b);
        const bool neighbours = ia >= 0 && ib == ia + 1;
        if (neighbours || b - a < holdBelow) {
            out[i].end = out[i + 1].key;
            out[i + 1].start = out[i].key;
        } else {
            // Overlapping blends would add up past the offset (two weights of
            // 0.8 make 1.6 of it): they meet halfway through the overlap, so
            // the offset fades out and back in over the motion's own span.
            const double meet = 0.5 * (out[i + 1].start + out[i].end);
            out[i].end = meet;
            out[i + 1].start = meet;
        }
    }
    return out;
}

std::vector<DisplacementKey> KeyPoseSet::allBars(const std::vector<int>& selected, const Motion& motion,
                                                 int joint) const
{
    std::vector<DisplacementKey> out;
    out.reserve(frames.size());
    for (int key : frames)
        out.push_back(resolvedBar(key, motion, joint));
    overlayEditBars(frames, out, selected, motion, joint);
    return out;
}

void KeyPoseSet::overlayEditBars(const std::vector<int>& shown, std::vector<DisplacementKey>& bars,
                                 const std::vector<int>& selected, const Motion& motion, int joint) const
{
    std::vector<int> chosen;
    std::vector<size_t> at;
    for (int key : selected) {
        const auto it = std::lower_bound(shown.begin(), shown.end(), key);
        if (indexOf(key) >= 0 && it != shown.end() && *it == key && size_t(it - shown.begin()) < bars.size()) {
            chosen.push_back(key);
            at.push_back(size_t(it - shown.begin()));
        }
    }
    const std::vector<DisplacementKey> edited = editBars(chosen, motion, joint);
    for (size_t i = 0; i < chosen.size(); ++i)
        bars[at[i]] = edited[i];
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
