#pragma once

#include "edittechnique.h"

#include <editing/editingexport.h>

#include <QCoreApplication>
#include <QStringList>

#include <functional>

namespace kinema {

// "posetree": every edit of a document's pose trees, as operations like the
// techniques' (Spatial pose trees, §3-§4; Spatial keyframes with mocap,
// §III), so the GUI's tree edits go on the one undo stack, edit scripts
// record them and `kinema-cli posetree apply` replays them headless.
//
//   {"technique": "posetree", "action": ACTION, "tree": T, ...}
//
// "tree" names a tree of the document by id or by name (absent: the
// document's only tree). A node ("node", "parent", "child") is named by its
// id or by its name; the recorded operation names it by id. Positions
// ("at", "to") have the node's 2 or 3 numbers. A pose ("pose") is
// {"clip": PATH, "frame": F}, a frame of a clip file (PATH relative to the
// tree file's folder; the tree takes the clip when it has not got it), or
// {"rotations": [[w,x,y,z], ...], "translations": [[x,y,z], ...]} in the
// tree's joint layout. The actions:
//   add-node {"name", "parent", "dims"}       parent absent: the root
//   remove-node {"node"}                     with its subtree
//   rename-node {"node", "name"}
//   reparent-node {"node", "parent"}
//   set-dims {"node", "dims"}
//   set-mask {"node", "joints": [NAME, ...]}  empty: every joint
//   add-target {"node", "at", "pose"} or {"node", "at", "child"}
//   move-target {"node", "target", "to", "dragId"}
//   set-target-pose {"node", "target", "pose"}
//   remove-target {"node", "target"}
//   relocate {"node", "target", "to", "others": "fixed"}
//   split {"node", "k", "seed"}              k-means, §3.2
//   cursor-key {"node", "time", "at", "dragId"}   sets (or adds) the key at `time`
//   remove-cursor-key {"node", "time"}
//   cursor-path {"node", "keys": [[t, x, y(, z)], ...]}  a recorded path
//   cursor-timing {"node", "timing": [[play, path], ...], "dragId"}  [] : identity
//   embed {"clip", "layout": "pca2"|"pca3"|"joint:NAME", "from", "to", "parent"}  §4.1
//   keyframe {"clip", "keys", "ratio", "layout": "spiral"|"projection"|"line",
//             "projection", "metric", "inBetween", "parent"}   Spatial keyframes with mocap
//   edit-branch {"node", "branch", "mode": "interpolate"|"displace", "from", "to",
//                "frame", "pose", "at"}       §4.2; a new branch starts from the
//                main path, a branch the node has is edited further from what it plays
//   blend-branches {"node", "a", "b", "weight", "name"}
//   remove-branch {"node", "branch"}
//   bake {"node", "branch", "name"}           the path (or a branch) played into a new clip
// Times are seconds, frames 0-based. Bad parameters are refused with a
// message and change nothing.
class KINEMA_EDITING_EXPORT PoseTreeTechnique : public EditTechnique {
    Q_DECLARE_TR_FUNCTIONS(kinema::PoseTreeTechnique)
public:
    static constexpr const char* kId = "posetree";
    QString techniqueId() const override { return QString::fromLatin1(kId); }
    // `clip` is not used: the operation names its tree.
    RunResult run(Document& document, ClipId clip, const QJsonObject& parameters) override;
    static QStringList actions();

    // Where the actions that build a node from a clip (embed, keyframe)
    // report how far their engine step got (key selection, layout, the
    // solve), as fractions in [0, 1]; returning false cancels it, and the
    // operation is then refused ("cancelled") with nothing changed. Called
    // on the thread that runs the operation. State of this object, not of
    // the operation: set it on an instance of one's own (a build behind a
    // progress dialog), not on the registry's, which every view shares.
    void setProgress(std::function<bool(double)> progress) { m_progress = std::move(progress); }

private:
    std::function<bool(double)> m_progress;
};

}  // namespace kinema
