#pragma once

#include "cursortrack.h"

#include <motion/jointmask.h>
#include <motion/motion.h>
#include <motion/pose.h>
#include <posetree/posetreeexport.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kinema {

namespace intern {
struct TargetSolve;
}

using PoseTreeNodeId = int;
inline constexpr PoseTreeNodeId kNoPoseTreeNode = -1;

// A clip a tree takes poses from. `path` is as written in the tree file
// (relative to it); the motion shares the tree's skeleton layout.
struct PoseTreeClip {
    std::string path;
    std::shared_ptr<const Motion> motion;
};

// One target of a node: a control position and the pose it maps to, either
// an explicit pose or the current output of a child node.
struct PoseTarget {
    Eigen::Vector3d at = Eigen::Vector3d::Zero();  // z unused in a 2D space
    std::optional<Pose> pose;                      // explicit pose, or
    PoseTreeNodeId child = kNoPoseTreeNode;        // a child's output
    // Provenance of an explicit pose taken from a clip (-1 when drawn by hand).
    int sourceClip = -1;
    int sourceFrame = -1;
    // Empty for the node's own targets; the branch's name for the targets an
    // edit added (deleting the branch removes them).
    std::string branch;
};

// An edit of an embedded motion (Spatial pose trees, §4.2): a path of its own
// beside the node's main cursor path, over the same frames.
//
// Which targets a branch plays against: the node's own (those of no branch)
// everywhere, and over the frames firstFrame..lastFrame of each of its
// sources that source's targets too. Outside those frames its targets stay
// out, so there the branch plays exactly what the main path does: every
// target sways an RBF blend everywhere, and a node whose in-betweens are
// blends (spatial keyframes) would otherwise see the edit far from it.
struct PoseTreeBranch {
    enum class Mode : unsigned char { Interpolate, Displace };
    std::string name;
    Mode mode = Mode::Interpolate;
    int firstFrame = 0, lastFrame = 0;  // F0..F1 of the edit, 0-based frames of the node's clip
    CursorTrack track;                  // covers the whole motion, equal to the main path outside F0..F1
    // The edit branches whose targets this one plays against (a blend's:
    // those of what it blends); empty: its own, as an edit has.
    std::vector<std::string> sources;
};

struct PoseTreeNode {
    PoseTreeNodeId id = kNoPoseTreeNode;
    std::string name;
    PoseTreeNodeId parent = kNoPoseTreeNode;
    std::vector<PoseTreeNodeId> children;  // in order
    int dims = 3;                          // 2 or 3
    JointMask mask;                        // empty: every joint
    std::vector<PoseTarget> targets;
    CursorTrack cursor;  // the main path
    std::vector<PoseTreeBranch> branches;
    // An embedded motion: the clip and first frame the node's targets follow
    // (clip -1 when the node is not an embedding). Frames are 0-based.
    int clip = -1;
    int firstFrame = 0;
    // With an embedded clip: the root's horizontal position at time t is the
    // clip's own there (frame firstFrame + t / frameTime), not a blend; the
    // blend gives the root's height and every rotation. Similar poses from
    // different cycles sit at different places, and blending where they
    // stand makes the character slide.
    bool rootPathFromClip = false;
    // Non-empty when the subtree rooted here lives in a file of its own,
    // relative to the file of the tree that refers to it.
    std::string subtreeFile;
};

// What a change touched, for views and commands (no Qt here).
struct PoseTreeChange {
    enum class Kind : unsigned char {
        NodeAdded,
        NodeRemoved,
        NodeChanged,
        TargetsChanged,
        CursorChanged,
        BranchesChanged
    };
    Kind kind;
    PoseTreeNodeId node;
};

// The data of some nodes of a tree and of the tree around them, without
// their solves: what an undoable edit keeps to put the nodes it touched back
// bit for bit (SpatialPoseTree::snapshot, restore).
struct PoseTreeSnapshot {
    std::vector<PoseTreeNode> nodes;     // sorted by id: these nodes as they were
    std::vector<PoseTreeNodeId> absent;  // sorted: nodes asked for that did not exist
    PoseTreeNodeId root = kNoPoseTreeNode;
    PoseTreeNodeId nextId = 0;
    std::vector<PoseTreeClip> clips;  // cheap: paths and shared motions
};

// The spatial pose tree (Spatial pose trees, §3): a hierarchy of control spaces,
// each blending its targets by RBF interpolation (eq. 1) at its cursor.
// Evaluating at time t evaluates children first and feeds their poses to
// their parents as targets; the root's pose is the result.
//
// Edits go through the narrow API below; each returns an empty string on
// success or the reason it was refused (nothing changes then), and reports
// what changed to the listener. Interpolators are solved lazily and kept
// until an edit touches their node.
//
// Copies and moves take the nodes, clips and solved interpolators, never the
// listener: it belongs to the object it was set on.
class KINEMA_POSETREE_EXPORT SpatialPoseTree {
public:
    static constexpr int kMaxPlayFrames = 1'000'000;

    explicit SpatialPoseTree(Skeleton skeleton = {});
    ~SpatialPoseTree();
    SpatialPoseTree(const SpatialPoseTree&);
    SpatialPoseTree& operator=(const SpatialPoseTree&);
    SpatialPoseTree(SpatialPoseTree&&) noexcept;
    SpatialPoseTree& operator=(SpatialPoseTree&&) noexcept;

    const Skeleton& skeleton() const { return m_skeleton; }
    double frameTime() const { return m_frameTime; }
    void setFrameTime(double seconds);

    const std::vector<PoseTreeClip>& clips() const { return m_clips; }
    // Refused unless the motion's joint layout (names, parents, channels) is the tree's.
    std::string addClip(PoseTreeClip clip, int* index = nullptr);
    // Where a clip's file is said to be (e.g. relative to another tree file
    // when a subtree moves into it); its motion and every target stay.
    std::string setClipPath(int index, std::string path);

    PoseTreeNodeId root() const { return m_root; }
    std::vector<PoseTreeNodeId> nodeIds() const;  // depth first from the root
    const PoseTreeNode* node(PoseTreeNodeId id) const;
    const PoseTreeNode* findNode(std::string_view name) const;

    // A new node; parent kNoPoseTreeNode makes it the root (refused if one exists).
    std::string addNode(std::string name, int dims, PoseTreeNodeId parent, PoseTreeNodeId* id = nullptr);
    // Removes the node and its subtree; a parent's targets fed by them go too.
    std::string removeNode(PoseTreeNodeId id);
    std::string renameNode(PoseTreeNodeId id, std::string name);
    // Moves the node and its subtree under `parent` (appended to its
    // children); the old parent's target fed by the node goes (the new
    // parent gets a target from it by addTarget). Refused for the root and
    // for a parent inside the node's own subtree.
    std::string reparentNode(PoseTreeNodeId id, PoseTreeNodeId parent);
    // 2 or 3. Going to 2D flattens z of the targets, the cursor and the
    // branches' paths; refused when targets would then coincide.
    std::string setDims(PoseTreeNodeId id, int dims);
    std::string setMask(PoseTreeNodeId id, JointMask mask);
    std::string setSubtreeFile(PoseTreeNodeId id, std::string relativePath);
    std::string setEmbedding(PoseTreeNodeId id, int clip, int firstFrame);
    // Refused without an embedded clip (setEmbedding first) when turning on.
    std::string setRootPathFromClip(PoseTreeNodeId id, bool on);

    // Refused: NaN or infinite positions, a pose of another layout, a child
    // that is not a child of this node, a position that coincides with
    // another target's.
    // Details: a target has either a pose or a child, not both; a child feeds
    // at most one target of its parent; in a 2D node z is stored as 0;
    // two positions closer than 1e-9 x the larger of 1 and the largest
    // coordinate of either (in every coordinate and in distance) count as
    // coincident; a branch name must be one of the node's branches.
    // Adding own targets to a solved node that already has targets updates
    // its interpolator (RbfInterpolator::addTargets) instead of solving
    // again; if that update refuses, so does the edit. A branch's targets
    // leave it alone: they join the solves of the paths that play them, by
    // the same update, when those are first played.
    std::string addTarget(PoseTreeNodeId id, PoseTarget target);
    std::string addTargets(PoseTreeNodeId id, std::vector<PoseTarget> targets);
    // Moving an own target of a solved node, or giving it another pose
    // (target 0's pose is the node's reference: that one solves again),
    // updates the kept solve by a low-rank update
    // (RbfInterpolator::updateTargets: a move changes one row and column of
    // the system), with the targets whose alignment signs follow the edit;
    // the result is a fresh solve's to 1e-9. Moving a target back, or giving
    // its pose back, plays what the node played before, bit for bit (unless
    // in between the node's solve was renewed: RbfInterpolator says when).
    // A drag is a move per step, each as cheap.
    std::string moveTarget(PoseTreeNodeId id, int index, const Eigen::Vector3d& at);
    // `sourceClip` and `sourceFrame` say where the pose came from (-1: drawn
    // by hand).
    std::string setTargetPose(PoseTreeNodeId id, int index, Pose pose, int sourceClip = -1, int sourceFrame = -1);
    // Several targets at once (markers that follow a dragged one): checked
    // as a whole (no two of the final positions coincide), one update of
    // the kept solve. `targets` and `at` pair up.
    std::string moveTargets(PoseTreeNodeId id, const std::vector<int>& targets, const std::vector<Eigen::Vector3d>& at);
    std::string removeTarget(PoseTreeNodeId id, int index);

    std::string setCursor(PoseTreeNodeId id, CursorTrack track);
    // Refused: an empty or taken name, no range of frames, sources that are
    // not other branches of the node.
    std::string addBranch(PoseTreeNodeId id, PoseTreeBranch branch, std::vector<PoseTarget> newTargets);
    // Takes the branch's targets along; refused while another branch (a
    // blend) plays against them.
    std::string removeBranch(PoseTreeNodeId id, std::string_view branch);

    void setListener(std::function<void(const PoseTreeChange&)> listener);

    // The subtree under `node` becomes `source` (a subtree file read again
    // after its owner changed it): `node` keeps its id, parent, the parent's
    // target it feeds and its subtree file, and takes the source root's data;
    // the source's other nodes come in under fresh ids in place of the old
    // descendants. Source clips are matched to the tree's by path (equal
    // strings: the caller writes them as this tree's are written) and
    // appended where none matches. Refused: a source of another joint layout
    // or without a root.
    std::string replaceSubtree(PoseTreeNodeId node, const SpatialPoseTree& source);

    // The nodes `ids` as they are (those that do not exist are listed as
    // absent), with the root, the next id and the clips.
    PoseTreeSnapshot snapshot(const std::vector<PoseTreeNodeId>& ids) const;
    // Puts a snapshot back: its nodes replace (or come back as) the nodes of
    // their ids, its absent nodes are removed, and the root, next id and
    // clips become the snapshot's. The caller pairs snapshots so the tree is
    // whole afterwards (an edit's before and after of every node it touched).
    // The solves of the nodes put back (and of the ancestors that share
    // their reference) are dropped; the others stay. Every node put back is
    // announced as changed in every way, those removed as removed.
    void restore(const PoseTreeSnapshot& snapshot);

    // The pose a node gives with its cursor at `at`, its children evaluated at
    // `time` (their own cursors), blending all its targets, those of every
    // branch too (a free cursor). Joints outside the node's mask come from
    // the node's reference pose (its first target's).
    // The reference of a node whose first target is a child's output is that
    // child's reference; a node without targets gives the rest pose. At a
    // target's exact position the result is that target's pose (or the
    // child's current output) bit for bit, not the interpolant's rounding of
    // it. A node that cannot be solved gives its reference (solveAll() says
    // why). With rootPathFromClip, `time` picks the clip frame whose
    // horizontal root position replaces the blend's (linear between frames,
    // clamped to the clip; "horizontal" by estimateGround of the clip).
    // Not thread safe: interpolators are solved and cached on first use.
    Pose poseAt(PoseTreeNodeId id, const Eigen::Vector3d& at, double time) const;
    // poseAt for every column of `at` at one time, for searches that compare
    // thousands of cursors (suggestLocation): the blends are one
    // single-precision product (RbfInterpolator::SinglePrecision), so a
    // blended pose agrees with poseAt's to about 1e-4 of the values; a cursor
    // on a target gives that target's pose exactly.
    std::vector<Pose> posesAtApproximately(PoseTreeNodeId id, const Eigen::Matrix3Xd& at, double time) const;
    // The node's output at `time` along its main path (its own targets), or
    // along `branch` (see PoseTreeBranch for its targets; an unknown branch
    // name falls back to the main path).
    Pose evaluate(PoseTreeNodeId id, double time, std::string_view branch = {}) const;
    // The root's output.
    Pose evaluate(double time) const;
    // Every frame of the node's cursor track (or branch) played at frameTime().
    // Frames sit on the grid CursorTrack::frameTime(k, frameTime()) for every
    // k from the track's startTime() to its endTime(), so an embedded clip's
    // key times are hit exactly. Empty Motion (with the skeleton) for an
    // unknown node or branch, an empty track, more than kMaxPlayFrames
    // frames, or when `progress` returns false.
    Motion play(PoseTreeNodeId id, std::string_view branch = {},
                const std::function<bool(double)>& progress = {}) const;

    // Prepares (solves) every node's interpolator now, e.g. behind a progress
    // dialog; empty string or the first node's refusal.
    std::string solveAll(const std::function<bool(double)>& progress = {}) const;

private:
    struct Solved;
    int indexOf(PoseTreeNodeId id) const;
    Solved& solved(int index, const std::function<bool(double)>& progress = {}) const;
    // The solve over the node's own targets and those of `branches` (sorted names).
    const intern::TargetSolve& solvedWith(int index, const std::vector<std::string>& branches) const;
    // The branches whose targets `branch` plays against at `time`.
    std::vector<std::string> activeSources(const PoseTreeNode& node, const PoseTreeBranch& branch, double time) const;
    void invalidate(int index) const;
    // After a move or a new pose of an own target: updates the own solve, or drops it.
    void refreshOwn(int index);
    void invalidateReference(int index) const;  // the node and each ancestor whose reference is its
    void notify(PoseTreeChange::Kind kind, PoseTreeNodeId id) const;
    std::string checkTargets(const PoseTreeNode& node, std::vector<PoseTarget>& targets) const;
    std::string appendTargets(int index, std::vector<PoseTarget> targets);
    Pose referencePose(int index) const;
    Pose restPose() const;
    Pose output(int index, const Eigen::Vector3d& at, double time, const std::vector<std::string>& branches) const;
    // At a target of `set`: writes its pose (a child's current output) into
    // the node's joints of `out` and returns true.
    bool targetAt(const PoseTreeNode& node, const intern::TargetSolve& set, const Eigen::Vector3d& at, double time,
                  Pose& out) const;
    // The current outputs of a solve's child-fed targets, less the placeholder.
    std::vector<Eigen::VectorXd> childOffsets(const Solved& s, const intern::TargetSolve& set, double time) const;
    // Adds the child-fed targets' share to a blended value and decodes it.
    void decodeBlend(const Solved& s, Eigen::VectorXd& blended, const std::vector<Eigen::VectorXd>& childOffsets,
                     Pose& out) const;
    std::vector<std::string> allBranches(int index) const;  // sorted
    void applyRootPath(int index, double time, Pose& pose) const;
    void removeTargetsAt(int index, const std::vector<int>& sortedTargets);

    Skeleton m_skeleton;
    double m_frameTime = 1.0 / 30.0;
    std::vector<PoseTreeClip> m_clips;
    std::vector<PoseTreeNode> m_nodes;  // by position, which is by id; ids are stable
    PoseTreeNodeId m_root = kNoPoseTreeNode;
    PoseTreeNodeId m_nextId = 0;
    std::function<void(const PoseTreeChange&)> m_listener;
    mutable std::vector<std::unique_ptr<Solved>> m_solved;  // per node, lazily
};

}  // namespace kinema
