#pragma once

#include "clip.h"
#include "documenttree.h"

#include <document/documentexport.h>

#include <Eigen/Core>

#include <QObject>

#include <optional>
#include <string>
#include <vector>

namespace kinema {

class Document;

// Where the current node's cursor is, as a Control Space evaluates its
// figure there: every window showing the node's pose (the pose editor,
// another window's Control Space) evaluates the same and so agrees.
struct NodeCursor {
    PoseTreeId tree = kNoPoseTree;
    PoseTreeNodeId node = kNoPoseTreeNode;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();  // where the cross hairs are
    double time = 0.0;                             // seconds
    // Free: the pose is SpatialPoseTree::poseAt(node, at, time); else the
    // node plays along `branch` (empty: the main path): evaluate(node, time, branch).
    bool free = false;
    std::string branch;
    bool operator==(const NodeCursor&) const = default;
};

// The shared selection of a session: which clip, which key pose is being
// edited, which key poses an edit propagates to, the picked joint and the
// playhead. Not on the undo stack (an animator undoes edits, not clicks).
//
// It follows the document: the first clip added to a session without one
// becomes the selected clip; when the selected clip is removed, the first
// remaining one is selected (with nothing chosen); when its key poses change,
// selected frames that are no longer key frames are dropped. Edits to frames
// do not reselect: the set an edit propagates to stays what the user chose.
class KINEMA_DOCUMENT_EXPORT SelectionModel : public QObject {
    Q_OBJECT
public:
    explicit SelectionModel(Document& document);

    ClipId clip() const { return m_clip; }
    int chosenKeyFrame() const { return m_chosen; }                    // -1 when none
    const std::vector<int>& keyFrames() const { return m_keyFrames; }  // sorted, includes the chosen one
    bool isSelected(int keyFrame) const;
    int joint() const { return m_joint; }  // -1 when none
    int currentFrame() const { return m_currentFrame; }
    double threshold() const { return m_threshold; }

    void setClip(ClipId clip);  // resets key pose and joint selection
    // Chooses a key pose and selects every key pose similar to it (eq. 1 at
    // threshold(), standardised features: Document::similarity), as the
    // paper's editing propagation does, and moves the current frame to it. A
    // frame that is not a key frame is ignored; -1 deselects.
    void chooseKeyPose(int keyFrame);
    // Adds or removes one key pose from the set (shift-click); the chosen one
    // stays chosen unless it is removed, then the first remaining one is.
    void toggleKeyPose(int keyFrame);
    void setKeyFrames(std::vector<int> keyFrames);
    void setThreshold(double threshold);  // clamped to [-1, 1]; re-selects around the chosen key pose
    void setJoint(int joint);
    // All of it at once, as an edit left it (undo and redo bring it back):
    // no re-selection of similar key poses, the current frame kept unless
    // the clip changes.
    void restore(ClipId clip, int chosenKeyFrame, std::vector<int> keyFrames, int joint);
    void setCurrentFrame(int frame);  // clamped to the clip
    void clear();

    // --- pose trees: the tree shown, its selected nodes (the current one
    // among them: what the control-space viewports and the pose editor show)
    // and the current node's picked target. A tree that arrives in a session
    // without one is selected; a removed node leaves the selection.
    PoseTreeId tree() const { return m_tree; }
    PoseTreeNodeId node() const { return m_node; }                        // kNoPoseTreeNode when none
    const std::vector<PoseTreeNodeId>& nodes() const { return m_nodes; }  // sorted, includes node()
    int target() const { return m_target; }                               // -1 when none
    void setTree(PoseTreeId tree);                                        // clears the nodes
    void setNode(PoseTreeNodeId node);                                    // the only selected node
    void setNodes(std::vector<PoseTreeNodeId> nodes, PoseTreeNodeId current);
    void setTarget(int target);
    // The current node's cursor, as the last Control Space to move it left
    // it; none until one shows the node (a new current node drops it, without
    // a signal: nodeSelectionChanged says so). Set for another node than the
    // current one is ignored; an equal one changes nothing.
    const std::optional<NodeCursor>& nodeCursor() const { return m_nodeCursor; }
    void setNodeCursor(const NodeCursor& cursor);

signals:
    void clipChanged(kinema::ClipId clip);
    void keyPoseSelectionChanged();
    void jointChanged(int joint);
    void currentFrameChanged(int frame);
    void thresholdChanged(double threshold);
    void treeChanged(kinema::PoseTreeId tree);
    void nodeSelectionChanged();
    void targetChanged(int target);
    void nodeCursorChanged();

private:
    void reselectSimilar();
    void dropInvalid();  // after the document changed under the selection
    void dropInvalidNodes();

    Document& m_document;
    ClipId m_clip = kNoClip;
    int m_chosen = -1;
    std::vector<int> m_keyFrames;
    int m_joint = -1;
    int m_currentFrame = 0;
    double m_threshold = 0.7;
    PoseTreeId m_tree = kNoPoseTree;
    PoseTreeNodeId m_node = kNoPoseTreeNode;
    std::vector<PoseTreeNodeId> m_nodes;
    int m_target = -1;
    std::optional<NodeCursor> m_nodeCursor;
};

}  // namespace kinema
