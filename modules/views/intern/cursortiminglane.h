#pragma once

#include <document/documenttree.h>
#include <posetree/cursortrack.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <utility>
#include <vector>

namespace kinema {

class Document;

// One drag of a cursor key's handle along play time: the timing it started
// from, keyed at the cursor keys, so every step sends the whole timing with
// only the dragged key's play time changed.
struct CursorTimingDrag {
    int key = 0;
    std::vector<double> play, path;   // seconds, one pair per cursor key
    double lower = 0.0, upper = 0.0;  // where the dragged key's play time may go
    double grabFrames = 0.0;          // handle minus press, in frames, so the handle does not jump
    double lastSent = 0.0;
    bool sent = false;
    quint64 dragId = 0;
};

// What the curve editor's "Cursor timing" channel shows of one pose-tree
// node: its cursor's timing, path time over play time, and where each cursor
// key's path time is reached (Spatial keyframes with mocap, §III.C:
// re-timing a motion moves keys along the time axis and leaves the path
// where it is).
//
// Both axes are in the tree's frames (seconds / frameTime()), the frames of
// the playhead the control space plays at, so the ruler and the playhead
// read the same there as for a clip.
//
// Held between paints as a copy of the node's cursor, loaded again only when
// the document says that node's cursor changed.
class CursorTimingLane {
public:
    // Whether node `node` of tree `tree` exists and its cursor has keys.
    static bool hasKeys(const Document& document, PoseTreeId tree, PoseTreeNodeId node);
    // Reads the node's cursor and name; false (and nothing shown) when the
    // node is gone.
    bool load(const Document& document, PoseTreeId tree, PoseTreeNodeId node);

    PoseTreeId tree() const { return m_tree; }
    PoseTreeNodeId node() const { return m_node; }
    const QString& nodeName() const { return m_name; }
    double frameTime() const { return m_frameTime; }
    int keyCount() const { return m_track.keyCount(); }

    // A cursor key's handle: the play frame at which its path time is
    // reached, and that path time, in frames.
    double keyPlayFrame(int key) const { return m_keyPlay[size_t(key)] / m_frameTime; }
    double keyPathFrame(int key) const { return m_track.times()[size_t(key)] / m_frameTime; }
    double pathFrameAt(double playFrame) const { return m_track.pathTime(playFrame * m_frameTime) / m_frameTime; }
    // Where the channel's content ends: past the last key by a margin, so
    // the last key can be dragged later with the view framed.
    double lastPlayFrame() const;
    // Path frames over play frames [first, last] (the timing is monotone:
    // its ends).
    std::pair<double, double> pathExtent(double firstPlayFrame, double lastPlayFrame) const;

    // A drag of key `key`: the timing keyed at every cursor key (as it
    // reaches them now) and the play times the key may take, strictly
    // between its neighbours' (the first key not before play time 0).
    CursorTimingDrag beginDrag(int key, quint64 dragId) const;
    // The dragged key's new play time, in seconds, for the mouse at
    // `playFrame`: on the frame grid unless `free`, then clamped.
    double dragPlayTime(const CursorTimingDrag& drag, double playFrame, bool free) const;
    // The "cursor-timing" operation putting the dragged key at `playTime`.
    QJsonObject timingOperation(const CursorTimingDrag& drag, double playTime) const;

private:
    PoseTreeId m_tree = kNoPoseTree;
    PoseTreeNodeId m_node = kNoPoseTreeNode;
    QString m_name;
    double m_frameTime = 1.0 / 30.0;
    CursorTrack m_track;
    std::vector<double> m_keyPlay;  // seconds, per cursor key
};

}  // namespace kinema
