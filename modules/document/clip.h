#pragma once

#include <analysis/keyposeextractor.h>
#include <motion/displacementcurve.h>
#include <motion/forwardkinematics.h>
#include <motion/jointlimits.h>
#include <motion/motion.h>

#include <QString>

#include <map>
#include <vector>

namespace kinema {

// Stable id of a clip in a document; ids are never reused within a document,
// so commands and views can hold them across undo and redo.
using ClipId = int;
inline constexpr ClipId kNoClip = -1;

// The ends of one key pose's interval bar, as frame distances before and after
// the key (the timeline seed's §4.1.1 interval bars). A negative distance means
// "auto": halfway to the neighbouring key pose (to the clip's end for the first
// and last key pose).
struct IntervalBar {
    double before = -1.0;
    double after = -1.0;
    bool isAuto() const { return before < 0.0 && after < 0.0; }
    bool operator==(const IntervalBar&) const = default;
};

// A clip's key poses: how they were chosen and the frames, plus any interval
// bar the user has moved (keyed by key frame; the others are auto).
struct KeyPoseSet {
    KeyPoseMethod method = KeyPoseMethod::Features;
    KeyPoseTarget target = KeyPoseTarget::ratio(0.05);
    std::vector<int> frames;          // sorted, unique
    std::map<int, IntervalBar> bars;  // overrides only

    int indexOf(int frame) const;  // -1 when `frame` is not a key frame
    // The bar of key frame `frame` resolved to frame times (auto ends filled in,
    // clipped to [0, frameCount - 1]); `frame` need not be a key frame, then its
    // neighbours are the nearest key frames on each side.
    DisplacementKey resolvedBar(int frame, int frameCount) const;
    // Not defaulted: KeyPoseTarget has no operator== of its own.
    bool operator==(const KeyPoseSet& other) const;
};

// One clip of a document. `ground` is estimated once when the clip is made
// (the floor does not move when a joint is edited, and estimating it reads
// every frame).
struct Clip {
    QString name;
    QString sourcePath;  // the file it was imported from; empty when made in Kinema
    Motion motion;
    KeyPoseSet keyPoses;
    JointLimits limits;
    Ground ground;
};

// A clip ready to add: ground, default joint limits and key poses computed.
// `progress` (fraction done; return false to cancel) may be empty; a
// cancelled preparation returns a clip without key poses and sets *cancelled.
Clip prepareClip(Motion motion, const QString& name, const QString& sourcePath,
                 const std::function<bool(double)>& progress = {}, bool* cancelled = nullptr);

}  // namespace kinema
