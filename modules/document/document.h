#pragma once

#include "clip.h"
#include "documentchange.h"
#include "documenttree.h"
#include "motiondelta.h"
#include "selectionmodel.h"

#include <analysis/posefeatures.h>
#include <analysis/posesimilarity.h>
#include <document/documentexport.h>

#include <QCborMap>
#include <QObject>
#include <QUndoStack>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kinema {

class DocumentCommand;

// Passkey for the document's edit API: only commands (DocumentCommand and
// what derives from it) can make one, so every change to a document's content
// goes through the undo stack.
class EditKey {
    friend class DocumentCommand;
    EditKey() = default;
};

// The model every window and view of a session shares: clips, their key pose
// sets and joint limits, the selection (not on the undo stack) and one undo
// stack. Views read it and listen to its change signals; they never write to
// it except through commands (content) or selection() (selection). Every
// content change is announced once, by changed(), with what it touched.
class KINEMA_DOCUMENT_EXPORT Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    QUndoStack& undoStack() { return m_undoStack; }
    const QUndoStack& undoStack() const { return m_undoStack; }
    SelectionModel& selection() { return *m_selection; }
    const SelectionModel& selection() const { return *m_selection; }

    // --- reading ---
    std::vector<ClipId> clipIds() const;  // in the order clips were added
    const Clip* clip(ClipId id) const;    // nullptr for an unknown id
    ClipId firstClip() const;             // kNoClip when empty
    bool isEmpty() const { return m_clips.empty() && m_trees.empty(); }

    // Pose trees, beside the clips.
    std::vector<PoseTreeId> treeIds() const;        // in the order trees were added
    const DocumentTree* tree(PoseTreeId id) const;  // nullptr for an unknown id
    // Where the tree's file is; set when the tree is saved (not an edit).
    void setTreeFilePath(PoseTreeId id, const QString& path);

    // Raw pose features of every frame of a clip, kept up to date as frames
    // change (only the changed frames are recomputed, on the next call).
    const std::vector<PoseFeatureVector>& frameFeatures(ClipId id) const;
    // Eq. 1 similarity over the clip's current features (standardised).
    // Cached until the clip's frames change; a reference, as a copy is every
    // frame's standardised features (7 MB on a 49,000-frame clip).
    const PoseSimilarity& similarity(ClipId id) const;
    // Frames whose features this document computed so far, all clips: what
    // tests and benches read to see that an edit recomputes only its frames.
    quint64 computedFeatureFrames() const { return m_computedFeatureFrames; }

    // Opaque state the views saved with the project (window layouts, cameras);
    // the document only stores it.
    const QCborMap& viewState() const { return m_viewState; }
    void setViewState(const QCborMap& state) { m_viewState = state; }

    QString fileName() const { return m_fileName; }
    void setFileName(const QString& fileName);
    bool isModified() const { return !m_undoStack.isClean(); }

    // Drops every clip, the selection and the undo history (File ▸ New, Open).
    void clear();
    // Replaces the content with loaded clips (File ▸ Open, recovery): not
    // undoable; clears the undo history and marks the document clean. The
    // clips get fresh ids in the given order; the first one is selected.
    void reset(std::vector<Clip> clips, const QCborMap& viewState, const QString& fileName);
    // The same with trees (their ids fresh, in the given order).
    void reset(std::vector<Clip> clips, std::vector<DocumentTree> trees, const QCborMap& viewState,
               const QString& fileName);

    // --- the edit API, for commands only ---
    ClipId reserveClipId(const EditKey&) { return m_nextClipId++; }
    void insertClip(const EditKey&, ClipId id, std::unique_ptr<Clip> clip);
    std::unique_ptr<Clip> takeClip(const EditKey&, ClipId id);
    void applyDelta(const EditKey&, ClipId id, const MotionDelta& delta, bool redo);
    void setKeyPoses(const EditKey&, ClipId id, KeyPoseSet keyPoses);
    void setJointLimits(const EditKey&, ClipId id, JointLimits limits);
    PoseTreeId reserveTreeId(const EditKey&) { return m_nextTreeId++; }
    void insertTree(const EditKey&, PoseTreeId id, std::unique_ptr<DocumentTree> tree);
    std::unique_ptr<DocumentTree> takeTree(const EditKey&, PoseTreeId id);
    // Runs `edit` on the tree and announces every node change the tree
    // reported, as one Tree change (none when it reported none). Returns
    // what `edit` returns: empty, or why the tree refused (nothing changed).
    // `reported`, when given, receives those changes too.
    std::string editTree(const EditKey&, PoseTreeId id, const std::function<std::string(SpatialPoseTree&)>& edit,
                         std::vector<PoseTreeChange>* reported = nullptr);

signals:
    // The one content notification: a clip's frames, key poses or limits,
    // a clip added or removed, a tree's nodes, a tree added or removed, or
    // a reset (DocumentChange says which).
    void changed(const kinema::DocumentChange& change);
    void fileNameChanged(const QString& fileName);
    void modifiedChanged(bool modified);

private:
    struct FeatureCache;
    std::map<ClipId, std::unique_ptr<Clip>> m_clips;
    std::vector<ClipId> m_order;
    std::map<PoseTreeId, std::unique_ptr<DocumentTree>> m_trees;
    std::vector<PoseTreeId> m_treeOrder;
    PoseTreeId m_nextTreeId = 1;
    mutable std::map<ClipId, std::unique_ptr<FeatureCache>> m_features;
    mutable quint64 m_computedFeatureFrames = 0;
    ClipId m_nextClipId = 1;
    QUndoStack m_undoStack;
    std::unique_ptr<SelectionModel> m_selection;
    QCborMap m_viewState;
    QString m_fileName;
    int m_stackIndex = 0;  // the undo stack's index as last seen, to tell undo from redo
};

}  // namespace kinema
