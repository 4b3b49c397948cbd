#include "cursortiminglane.h"

#include <document/document.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema {

namespace {

const PoseTreeNode* findNode(const Document& document, PoseTreeId tree, PoseTreeNodeId node)
{
    const DocumentTree* entry = document.tree(tree);
    return entry ? entry->tree.node(node) : nullptr;
}

}  // namespace

bool CursorTimingLane::hasKeys(const Document& document, PoseTreeId tree, PoseTreeNodeId node)
{
    const PoseTreeNode* n = findNode(document, tree, node);
    return n && !n->cursor.empty();
}

bool CursorTimingLane::load(const Document& document, PoseTreeId tree, PoseTreeNodeId node)
{
    m_tree = tree;
    m_node = node;
    const PoseTreeNode* n = findNode(document, tree, node);
    m_track = n ? n->cursor : CursorTrack();
    m_name = n ? QString::fromStdString(n->name) : QString();
    const double frameTime = document.tree(tree) ? document.tree(tree)->tree.frameTime() : 0.0;
    m_frameTime = frameTime > 0.0 && std::isfinite(frameTime) ? frameTime : 1.0 / 30.0;
    m_keyPlay.resize(m_track.times().size());
    for (size_t k = 0; k < m_keyPlay.size(); ++k)
        m_keyPlay[k] = m_track.playTime(m_track.times()[k]);
    return n != nullptr;
}

double CursorTimingLane::lastPlayFrame() const
{
    if (m_keyPlay.empty())
        return 1.0;
    const double first = std::min(0.0, m_keyPlay.front());
    const double last = m_keyPlay.back();
    return std::max(1.0, (last + 0.05 * (last - first)) / m_frameTime + 1.0);
}

std::pair<double, double> CursorTimingLane::pathExtent(double firstPlayFrame, double lastPlayFrame) const
{
    if (m_track.empty())
        return {0.0, 0.0};
    const double a = pathFrameAt(firstPlayFrame), b = pathFrameAt(lastPlayFrame);
    return {std::min(a, b), std::max(a, b)};
}

CursorTimingDrag CursorTimingLane::beginDrag(int key, quint64 dragId) const
{
    CursorTimingDrag drag;
    drag.key = key;
    drag.dragId = dragId;
    // Keyed at the cursor keys as they are reached now: a timing keyed
    // elsewhere (or none) becomes the monotone cubic through these, which
    // leaves every key where it is, and moving one key's pair moves only it.
    drag.play = m_keyPlay;
    drag.path = m_track.times();
    const size_t n = drag.play.size(), k = size_t(key);
    const double at = drag.play[k];
    const double before = k > 0 ? drag.play[k - 1] : std::min(0.0, at);
    const double after = k + 1 < n ? drag.play[k + 1] : std::max(at, SpatialPoseTree::kMaxPlayFrames * m_frameTime);
    // Strictly between the neighbours, by a hundredth of a frame where there
    // is room, so the timing stays invertible with a sane slope.
    const double gap = std::min(0.01 * m_frameTime, 0.25 * (after - before));
    const double inf = std::numeric_limits<double>::infinity();
    drag.lower = k > 0 ? std::max(std::nextafter(before, inf), before + gap) : before;
    drag.upper = k + 1 < n ? std::min(std::nextafter(after, -inf), after - gap) : after;
    drag.lower = std::min(drag.lower, at);
    drag.upper = std::max(drag.upper, at);
    drag.lastSent = at;
    return drag;
}

double CursorTimingLane::dragPlayTime(const CursorTimingDrag& drag, double playFrame, bool free) const
{
    if (!std::isfinite(playFrame))
        return drag.play[size_t(drag.key)];
    playFrame = std::clamp(playFrame, -1e9, 1e9);
    const double time =
        free ? playFrame * m_frameTime : CursorTrack::frameTime(int(std::llround(playFrame)), m_frameTime);
    return std::clamp(time, drag.lower, drag.upper);
}

QJsonObject CursorTimingLane::timingOperation(const CursorTimingDrag& drag, double playTime) const
{
    QJsonArray rows;
    for (size_t k = 0; k < drag.play.size(); ++k)
        rows.append(QJsonArray{int(k) == drag.key ? playTime : drag.play[k], drag.path[k]});
    return QJsonObject{{QStringLiteral("technique"), QStringLiteral("posetree")},
                       {QStringLiteral("action"), QStringLiteral("cursor-timing")},
                       {QStringLiteral("tree"), m_tree},
                       {QStringLiteral("node"), m_node},
                       {QStringLiteral("timing"), rows},
                       {QStringLiteral("dragId"), double(drag.dragId)}};
}

}  // namespace kinema
