#pragma once

#include "clip.h"
#include "documenttree.h"
#include "motiondelta.h"

#include <motion/jointmask.h>

#include <vector>

namespace kinema {

// What one change to a document touched. Document::changed() carries one of
// these for every change, so a view subscribes once and redraws only what
// the change names: the frames and joints of an edit, the key poses that
// came, went or had their bars moved, a clip's joint limits, a clip that
// arrives or leaves, or everything (a reset).
struct DocumentChange {
    enum Kind : unsigned {
        Frames = 1u << 0,                // spans x joints of `clip` hold new values
        KeyPoses = 1u << 1,              // `clip`'s key pose set: keyFrames name the affected key poses
        JointLimits = 1u << 2,           // `clip`'s joint limits
        ClipAdded = 1u << 3,             // `clip` is new (or back, on undo)
        ClipAboutToBeRemoved = 1u << 4,  // `clip` is still readable, for the last time
        ClipRemoved = 1u << 5,           // `clip` is gone
        Reset = 1u << 6,                 // every clip may be new: read the document afresh
        Tree = 1u << 7,                  // nodes of `tree`: treeChanges says which and how
        TreeAdded = 1u << 8,             // `tree` is new (or back, on undo)
        TreeAboutToBeRemoved = 1u << 9,  // `tree` is still readable, for the last time
        TreeRemoved = 1u << 10,          // `tree` is gone
    };

    unsigned kinds = 0;
    ClipId clip = kNoClip;
    // Frames: the changed spans (sorted, disjoint) and joints.
    std::vector<FrameSpan> spans;
    JointMask joints;
    // KeyPoses: every key frame that was added, removed or whose moved bar
    // changed (sorted, unique). Bars resolved from their neighbours (the
    // automatic ones) change next to these too; a view drawing them
    // re-resolves the neighbours of each.
    std::vector<int> keyFrames;
    // Tree kinds: the tree, and for Tree every node change it reported, in
    // order (a node may appear more than once).
    PoseTreeId tree = kNoPoseTree;
    std::vector<PoseTreeChange> treeChanges;

    bool has(Kind kind) const { return (kinds & kind) != 0; }
    // True when the change may alter what a view of `id` shows.
    bool touches(ClipId id) const { return has(Reset) || (clip == id && id != kNoClip); }
    bool touchesTree(PoseTreeId id) const { return has(Reset) || (tree == id && id != kNoPoseTree); }
    // Whether node `node` of the tree is named by a change of `kind`.
    bool touchesNode(PoseTreeNodeId node, PoseTreeChange::Kind kind) const
    {
        for (const PoseTreeChange& c : treeChanges)
            if (c.node == node && c.kind == kind)
                return true;
        return false;
    }
    // Frames of the change inside [first, last], counted: what a view's
    // redraw after it may need to resample.
    int framesWithin(int first, int last) const
    {
        int count = 0;
        for (const FrameSpan& s : spans) {
            const int a = s.first > first ? s.first : first, b = s.end() - 1 < last ? s.end() - 1 : last;
            if (b >= a)
                count += b - a + 1;
        }
        return count;
    }
};

}  // namespace kinema
