#pragma once

#include <document/documentexport.h>
#include <motion/jointmask.h>
#include <motion/motion.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace kinema {

// A run of frames [first, first + count).
struct FrameSpan {
    int first = 0;
    int count = 0;
    int end() const { return first + count; }
    bool contains(int frame) const { return frame >= first && frame < first + count; }
    bool operator==(const FrameSpan&) const = default;
};

// Frames of sorted, disjoint spans numbered 0, 1, ... through the spans in
// order: how a MotionDelta numbers its frame slots, for a technique that
// computes values per slot before it captures the delta.
class KINEMA_DOCUMENT_EXPORT FrameSlots {
public:
    FrameSlots() = default;
    // Sorts `spans`, clips them to [0, frameCount) and merges those that
    // touch or overlap; empty spans are dropped.
    FrameSlots(std::vector<FrameSpan> spans, int frameCount);

    const std::vector<FrameSpan>& spans() const { return m_spans; }
    int covered() const { return m_covered; }
    int slotOf(int frame) const;  // -1 when no span covers it; O(log spans)
    int frameOf(int slot) const;  // inverse of slotOf; -1 outside
    template <typename F> void forEachFrame(F&& visit) const
    {
        int slot = 0;
        for (const FrameSpan& s : m_spans)
            for (int frame = s.first; frame < s.end(); ++frame)
                visit(slot++, frame);
    }

private:
    std::vector<FrameSpan> m_spans;
    std::vector<int> m_start;  // first slot of each span
    int m_covered = 0;
};

// What one edit changed in a clip: the joints of a mask over a set of frame
// spans, before and after. Commands keep this instead of a copy of the clip,
// so undo memory follows what an edit touched, not the clip's length.
//
// Translations are kept for the masked joints that have position channels
// (Joint::translationSlot >= 0); a mask without such joints keeps none.
//
// Slots: frames are numbered 0..coveredFrames()-1 through the spans in order,
// joints 0..joints().count()-1 in index order; frameSlot() and jointSlot()
// translate (O(log spans) and O(1)).
class KINEMA_DOCUMENT_EXPORT MotionDelta {
public:
    MotionDelta() = default;

    // Reads the current values of `joints` over `spans` into both before and
    // after; the technique then edits after(). Spans are normalised as
    // FrameSlots does, and frame slots are FrameSlots' numbers.
    static MotionDelta capture(const Motion& motion, std::vector<FrameSpan> spans, const JointMask& joints);

    const std::vector<FrameSpan>& spans() const { return m_frames.spans(); }
    const FrameSlots& frameSlots() const { return m_frames; }
    const JointMask& joints() const { return m_joints; }
    int coveredFrames() const { return m_frames.covered(); }
    int maskedJointCount() const { return static_cast<int>(m_jointOfSlot.size()); }
    int translatedSlotCount() const { return static_cast<int>(m_translatedJointOfSlot.size()); }
    bool empty() const { return coveredFrames() == 0 || m_jointOfSlot.empty(); }

    int frameSlot(int frame) const { return m_frames.slotOf(frame); }  // -1 when no span covers it
    int frameOfSlot(int frameSlot) const { return m_frames.frameOf(frameSlot); }
    int jointSlot(int joint) const;  // -1 when the mask does not hold it
    int jointOfSlot(int jointSlot) const { return m_jointOfSlot[jointSlot]; }
    int translationSlot(int joint) const;  // -1 when not masked or not translated

    const Eigen::Quaterniond& before(int frameSlot, int jointSlot) const;
    const Eigen::Quaterniond& after(int frameSlot, int jointSlot) const;
    Eigen::Quaterniond& after(int frameSlot, int jointSlot);
    const Eigen::Vector3d& beforeTranslation(int frameSlot, int translationSlot) const;
    const Eigen::Vector3d& afterTranslation(int frameSlot, int translationSlot) const;
    Eigen::Vector3d& afterTranslation(int frameSlot, int translationSlot);

    // Writes after (redo) or before (undo) into the motion; bit-exact.
    void applyAfter(Motion& motion) const;
    void applyBefore(Motion& motion) const;

    // True when after equals before everywhere (an edit that changed nothing).
    bool isIdentity() const;

    // Merging a continuous drag: keeps this delta's before and takes `newer`'s
    // after. Only deltas over the same spans and mask merge; returns false
    // (and changes nothing) otherwise.
    bool mergeWith(const MotionDelta& newer);

    // Heap bytes held, for undo memory reports.
    std::size_t byteSize() const;

private:
    FrameSlots m_frames;
    JointMask m_joints;
    std::vector<int> m_jointOfSlot;
    std::vector<int> m_slotOfJoint;                      // jointCount entries, -1 outside the mask
    std::vector<int> m_translatedJointOfSlot;            // masked joints with position channels
    std::vector<int> m_translationSlotOfJoint;           // jointCount entries
    std::vector<Eigen::Quaterniond> m_before, m_after;   // coveredFrames x maskedJointCount
    std::vector<Eigen::Vector3d> m_beforeTr, m_afterTr;  // coveredFrames x translatedSlotCount
};

}  // namespace kinema
