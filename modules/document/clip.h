#pragma once

#include <analysis/keyposeextractor.h>
#include <analysis/movementspan.h>
#include <document/documentexport.h>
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
// the key (Timeline-based motion editing, §4.1.1: interval bars). A negative
// distance means "auto": the end follows the edited joint's own movement out
// to its neighbouring turning point, at least a quarter of a second and at
// most a second away (MovementSpanFinder), so an edit's default blend has the
// motion's time scale, not the key poses' spacing.
struct IntervalBar {
    double before = -1.0;
    double after = -1.0;
    bool isAuto() const { return before < 0.0 && after < 0.0; }
    bool operator==(const IntervalBar&) const = default;
};

// A clip's key poses: how they were chosen and the frames, plus any interval
// bar the user has moved (keyed by key frame; the others are auto).
struct KINEMA_DOCUMENT_EXPORT KeyPoseSet {
    KeyPoseMethod method = KeyPoseMethod::Features;
    KeyPoseTarget target = KeyPoseTarget::ratio(0.05);
    std::vector<int> frames;          // sorted, unique
    std::map<int, IntervalBar> bars;  // overrides only

    int indexOf(int frame) const;  // -1 when `frame` is not a key frame
    // The bar of key frame `frame` resolved to frame times (auto ends filled in
    // from the movement of `joint`, or of the whole pose when joint < 0;
    // clipped to the clip); `frame` need not be a key frame.
    // `asWas`, when given, is the joint's rotations to measure the movement
    // on instead of the motion's (a drag measures on the motion it began on).
    DisplacementKey resolvedBar(int frame, const Motion& motion, int joint,
                                const JointRotations* asWas = nullptr) const;
    // The bars an edit of `joint` at the sorted key frames `selected` blends
    // over: each one's resolvedBar, except where two consecutive selected key
    // poses' automatic ends meet or overlap. Neighbouring key poses (none
    // between them) and ones closer than half a second hold the offset
    // between them: the facing ends move onto each other's key, so the two
    // cubic blends are complements and the offset stays exactly whole from one
    // key to the next instead of dipping in between. Farther ones meet halfway
    // through the overlap, so their blends never add up past the offset. Ends
    // the user dragged stay put. Views draw these, so what a user sees is what
    // an edit touches.
    std::vector<DisplacementKey> editBars(const std::vector<int>& selected, const Motion& motion, int joint,
                                          const JointRotations* asWas = nullptr) const;
    // Every key frame's bar in `frames` order, the selected ones (sorted) as
    // editBars has them: what the timeline draws.
    std::vector<DisplacementKey> allBars(const std::vector<int>& selected, const Motion& motion, int joint) const;
    // Replaces, in `bars` (one per frame of `shown`, each key's own bar), the
    // selected key poses' bars by editBars'; selected frames not in `shown`
    // are left out. allBars is this over every key's resolvedBar.
    void overlayEditBars(const std::vector<int>& shown, std::vector<DisplacementKey>& bars,
                         const std::vector<int>& selected, const Motion& motion, int joint) const;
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
KINEMA_DOCUMENT_EXPORT Clip prepareClip(Motion motion, const QString& name, const QString& sourcePath,
                                        const std::function<bool(double)>& progress = {}, bool* cancelled = nullptr);

}  // namespace kinema
