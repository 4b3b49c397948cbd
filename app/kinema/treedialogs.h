#pragma once

#include <document/clip.h>
#include <document/documenttree.h>

#include <QDialog>
#include <QJsonObject>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace kinema {

class Application;

// What both of the Pose Tree menu's build dialogs ask: the source clip (the
// selected one at first), the tree the node goes into (the selected tree,
// or a new tree of the clip's skeleton whose root the node becomes: a
// document without a tree gets one, as an animator embedding a first clip
// expects, rather than an entry greyed out until New Pose Tree was chosen),
// and the parent node (the tree's root at first). OK runs the operation
// behind a progress bar (TreeBuild) and closes on success with the new node
// selected; a refusal or a cancel keeps the dialog open and says why.
class TreeBuildDialog : public QDialog {
    Q_OBJECT

public:
    ClipId clip() const;
    PoseTreeId tree() const;  // kNoPoseTree: a new tree
    PoseTreeNodeId parentNode() const;
    // The operation OK runs (without "clip" and "tree", which TreeBuild fills in).
    virtual QJsonObject operation() const = 0;
    void accept() override;

protected:
    TreeBuildDialog(Application& application, QWidget* parent);
    // Adds the rows of the clip, the tree and the parent, then the status
    // line and the buttons below what the derived dialog adds in between.
    void finishLayout(const QString& okText);
    QFormLayout* form() const { return m_form; }
    const Clip* currentClip() const;
    virtual QString progressLabel() const = 0;
    // The clip changed: the rows that follow it (frames, joints, key count).
    virtual void clipChanged() {}
    // Re-checks whether OK can run, and says why not.
    void updateState();

    Application& m_app;

private:
    void fillTrees();
    void fillParents();

    QFormLayout* m_form;
    QComboBox* m_clip;
    QComboBox* m_tree;
    QComboBox* m_parent;
    QLabel* m_status;
    QDialogButtonBox* m_buttons;
};

// Pose Tree ▸ Embed Clip in Tree (Spatial pose trees, §4.1): frames from..to
// of the clip become a node's targets, placed by PCA of the poses (2D or 3D)
// or along a joint's world path, with a cursor path that plays the clip.
class EmbedClipDialog : public TreeBuildDialog {
    Q_OBJECT

public:
    EmbedClipDialog(Application& application, QWidget* parent);
    QJsonObject operation() const override;

protected:
    QString progressLabel() const override;
    void clipChanged() override;

private:
    void updateFrameInfo();

    QSpinBox* m_from;
    QSpinBox* m_to;
    QComboBox* m_layout;
    QComboBox* m_joint;
    QLabel* m_info;
};

// Pose Tree ▸ Build Spatial Keyframes (Spatial keyframes with mocap, §III):
// key poses chosen by simplify, features or cluster at a ratio of the
// frames, laid on a plane along a spiral (the default), by a projection
// (force, MDS, LAMP, PCA) or on a time line.
class SpatialKeyframesDialog : public TreeBuildDialog {
    Q_OBJECT

public:
    SpatialKeyframesDialog(Application& application, QWidget* parent);
    QJsonObject operation() const override;

protected:
    QString progressLabel() const override;
    void clipChanged() override;

private:
    void updateKeyCount();

    QComboBox* m_keys;
    QDoubleSpinBox* m_ratio;
    QLabel* m_keyCount;
    QComboBox* m_layout;
    QComboBox* m_projection;
};

}  // namespace kinema
