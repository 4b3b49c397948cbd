// TimelineView's camera: framing, per-clip cameras and their saved state,
// following the playhead (kept apart from the view's input and drawing).
#include "../timelineview.h"

#include "timelinescene.h"
#include <views/orbitcamera.h>
#include <views/timelineoverview.h>

#include "../osgviewport.h"
#include "../workbench.h"

#include <QCborArray>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kDefaultAzimuth = -0.22;   // radians: a little from the clip's start
constexpr double kDefaultElevation = 0.24;  // radians: about 14° above the floor
// The whole clip is readable while each key pose gets this much of the
// view's width (figures stand about 1.5 times as tall as they are apart);
// beyond it the view shows a window of key poses this far apart, around the
// playhead: a 1,830-frame dance framed whole gave 92 figures 15 px tall.
constexpr double kFewestPixelsPerKey = 24.0;
constexpr double kWindowPixelsPerKey = 90.0;
constexpr double kFewestWindowKeys = 6.0;
// The playhead is kept this far inside the view's edges (fraction of it).
constexpr double kFollowMargin = 0.08;

// Which saved camera belongs to a clip: the same clip in another session or
// project has its file (or name) and its length, so a camera never lands on
// a different clip.
QString cameraKeyOf(const Clip& clip)
{
    const QString origin = clip.sourcePath.isEmpty() ? clip.name : clip.sourcePath;
    return QStringLiteral("%1#%2").arg(origin).arg(clip.motion.frameCount());
}

}  // namespace

void TimelineView::resetCameraAngle()
{
    m_camera->azimuth = kDefaultAzimuth;
    m_camera->elevation = kDefaultElevation;
}

void TimelineView::applyCamera()
{
    m_viewport->viewer()->getCamera()->setViewMatrix(m_camera->viewMatrix());
    if (m_clip != kNoClip)
        m_clipCameras[m_clip] = m_camera->save();
    const auto [first, last] = shownFrames();
    m_overview->setShownRange(first, last);
    m_viewport->requestRedraw();
}

void TimelineView::frameAll()
{
    resetCameraAngle();
    osg::BoundingBox box = m_scene->contentBound();
    if (!box.valid())
        box = osg::BoundingBox(-1, -1, 0, 1, 1, 2);
    const QSize size = m_viewport->deviceSize();
    m_camera->frame(box, double(size.width()) / std::max(1, size.height()));
    m_userMovedCamera = false;
    m_framedAll = true;
    applyCamera();
}

void TimelineView::resetView()
{
    const std::vector<int>& keys = m_scene->keyFrames();
    const osg::BoundingBox content = m_scene->contentBound();
    const double pixels = std::max(200, m_viewport->width());
    if (double(keys.size()) * kFewestPixelsPerKey <= pixels || keys.size() < 2 || !content.valid()) {
        frameAll();
        m_framedAll = false;  // still the clip's default framing, as the window would be
        return;
    }
    resetCameraAngle();
    // A window of mean key spacings around the playhead, with the whole
    // height of the figures and icons.
    const double meanGap = double(keys.back() - keys.front()) / double(keys.size() - 1);
    const double windowKeys = std::max(kFewestWindowKeys, pixels / kWindowPixelsPerKey);
    const double halfWidth = 0.5 * m_scene->xOf(windowKeys * meanGap);
    const double centre = m_scene->xOf(std::max(0, m_scene->playheadFrame()));
    const double lo = std::clamp(centre - halfWidth, double(content.xMin()), double(content.xMax()) - 2 * halfWidth);
    osg::BoundingBox box(float(lo), content.yMin(), content.zMin(), float(lo + 2 * halfWidth), content.yMax(),
                         content.zMax());
    const QSize size = m_viewport->deviceSize();
    m_camera->frame(box, double(size.width()) / std::max(1, size.height()));
    m_userMovedCamera = false;
    m_framedAll = false;
    applyCamera();
}

void TimelineView::reframe()
{
    if (m_framedAll)
        frameAll();
    else
        resetView();
}

QString TimelineView::cameraKey() const
{
    const Clip* c = clip();
    return c ? cameraKeyOf(*c) : QString();
}

void TimelineView::showClipCamera()
{
    if (m_clip == kNoClip)
        return;
    const auto own = m_clipCameras.find(m_clip);
    const auto saved = m_savedCameras.find(cameraKey());
    const QCborMap* state = own != m_clipCameras.end()      ? &own->second
                            : saved != m_savedCameras.end() ? &saved->second
                                                            : nullptr;
    if (state && m_camera->restore(*state)) {
        m_userMovedCamera = true;
        applyCamera();
        return;
    }
    resetView();
}

std::pair<double, double> TimelineView::shownFrames() const
{
    // Where the rays through the view's left and right edges (at mid height)
    // meet the figures' plane (y = 0).
    const double height = m_viewport->height();
    double along[2] = {0.0, 0.0};
    for (int side = 0; side < 2; ++side) {
        osg::Vec3d nearPoint, farPoint;
        const QPointF edge(side == 0 ? 0.0 : double(m_viewport->width()), 0.5 * height);
        if (!m_viewport->rayAt(edge, nearPoint, farPoint))
            return {0.0, 0.0};
        // From the eye, not the near point: right after the camera moved,
        // the projection's near plane (OSG fits it per frame) can lie past
        // the figures.
        const osg::Vec3d eye = m_camera->eye();
        const osg::Vec3d d = farPoint - nearPoint;
        const double t = std::abs(d.y()) > 1e-9 ? -eye.y() / d.y() : -1.0;
        along[side] = t > 0.0 ? m_scene->frameAt((eye + d * t).x()) : (side == 0 ? -1e9 : 1e9);
    }
    return {std::min(along[0], along[1]), std::max(along[0], along[1])};
}

void TimelineView::keepFrameInView(int frame)
{
    if (!clip() || m_scene->isEmpty())
        return;
    const auto [first, last] = shownFrames();
    const double span = last - first;
    if (!(span > 0.0) || span > 1e8)
        return;
    const double margin = kFollowMargin * span;
    double shift = 0.0;
    if (frame < first + margin)
        shift = frame - (first + margin);
    else if (frame > last - margin)
        shift = frame - (last - margin);
    if (shift == 0.0)
        return;
    // Along time only: the angle and distance stay the user's.
    m_camera->centre.x() += m_scene->xOf(shift);
    applyCamera();
}

QCborMap TimelineView::saveViewState() const
{
    std::map<QString, QCborMap> cameras = m_savedCameras;
    const Document& document = m_workbench.document();
    for (const auto& [id, camera] : m_clipCameras) {
        if (const Clip* c = document.clip(id))
            cameras[cameraKeyOf(*c)] = camera;
    }
    QCborArray list;
    for (const auto& [key, camera] : cameras)
        list.append(QCborMap{{QStringLiteral("clip"), key}, {QStringLiteral("camera"), camera}});
    QCborMap state;
    state.insert(QStringLiteral("cameras"), list);
    return state;
}

void TimelineView::restoreViewState(const QCborMap& state)
{
    // Older states hold one "camera" for whatever clip was open: it is not
    // applied, since it belongs to no clip in particular.
    const QCborArray list = state.value(QStringLiteral("cameras")).toArray();
    for (const QCborValue& entry : list) {
        const QCborMap map = entry.toMap();
        const QString key = map.value(QStringLiteral("clip")).toString();
        const QCborMap camera = map.value(QStringLiteral("camera")).toMap();
        if (!key.isEmpty() && !camera.isEmpty())
            m_savedCameras[key] = camera;
    }
    if (m_clip != kNoClip && m_savedCameras.count(cameraKey())) {
        m_clipCameras.erase(m_clip);
        showClipCamera();
    }
}

}  // namespace kinema
