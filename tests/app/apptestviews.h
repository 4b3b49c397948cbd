#pragma once

// What the shell's tests do in the views as a user would: wait for a 3D view
// to draw, click a key pose on the timeline, pick a joint in the pose editor.

#include <document/clip.h>
#include <motion/forwardkinematics.h>
#include <views/figuregeometry.h>
#include <views/orbitcamera.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/timelineview.h>

#include <QCborMap>
#include <QCoreApplication>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace kinema::test {

// Waits until the 3D view has drawn what the last change asked for.
inline void settleViewport(OsgViewport* viewport)
{
    QCoreApplication::processEvents();
    QTest::qWait(30);
    const quint64 frames = viewport->framesRendered();
    viewport->requestRedraw();
    QTRY_VERIFY(viewport->framesRendered() > frames);
}

inline void clickKeyPose(TimelineView* timeline, int keyFrame, Qt::KeyboardModifiers modifiers = {})
{
    settleViewport(timeline->viewport());
    const QPointF at = timeline->iconPosition(keyFrame);
    QVERIFY2(timeline->viewport()->rect().contains(at.toPoint()), qPrintable(QString::number(keyFrame)));
    QCOMPARE(timeline->iconAt(at), keyFrame);
    QTest::mouseClick(timeline->viewport(), Qt::LeftButton, modifiers, at.toPoint());
}

// The key pose on screen in the timeline nearest the middle of the clip's
// key poses (a long clip or a narrow window shows only some of them).
inline int keyPoseOnScreen(TimelineView* timeline, const std::vector<int>& keys)
{
    settleViewport(timeline->viewport());
    int best = -1;
    for (size_t i = 0; i < keys.size(); ++i) {
        const QPointF at = timeline->iconPosition(keys[i]);
        if (!timeline->viewport()->rect().adjusted(20, 20, -20, -20).contains(at.toPoint()))
            continue;
        if (best < 0 || std::abs(int(i) - int(keys.size() / 2)) < std::abs(best - int(keys.size() / 2)))
            best = int(i);
    }
    return best < 0 ? -1 : keys[best];
}

// Turns the camera so the pose editor sees `joint` from the figure's right
// side (nothing in front of the right shoulder), then clicks it.
inline void pickJoint(PoseEditorView* editor, int joint)
{
    editor->resetView();
    editor->setCamera(editor->camera().azimuth * 180.0 / std::numbers::pi - 180.0, 5.0, editor->camera().distance);
    settleViewport(editor->viewport());
    const QPointF at = editor->projectedJoint(joint);
    QVERIFY(editor->viewport()->rect().contains(at.toPoint()));
    QCOMPARE(editor->jointAt(at), joint);
    QTest::mouseClick(editor->viewport(), Qt::LeftButton, {}, at.toPoint());
}

// Turns the pose editor to look along `axis` of `joint` as posed at
// `frame`, so that axis's rotation ring is seen face on (navigation, as a
// user turns the view to a ring).
inline void faceRing(PoseEditorView* editor, const Clip& clip, int frame, int joint, int axis)
{
    const Skeleton& skeleton = clip.motion.skeleton();
    std::vector<Eigen::Vector3d> points(skeleton.pointCount());
    std::vector<Eigen::Quaterniond> globals(skeleton.jointCount());
    forwardKinematics(skeleton, clip.motion.frameRotations(frame), clip.motion.frameTranslations(frame), points,
                      globals);
    const figure::SceneSpace space = figure::SceneSpace::forClip(skeleton, clip.ground);
    const Eigen::Vector3d w = (space.axes * globals[joint].toRotationMatrix().col(axis)).normalized();
    // From the framed distance: closer, perspective bends the ring into an
    // ellipse whose angles are not the ring's.
    editor->resetView();
    editor->setCamera(std::atan2(w.y(), w.x()) * 180.0 / std::numbers::pi,
                      std::asin(std::clamp(w.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi, editor->camera().distance);
    settleViewport(editor->viewport());
}

// Drags the ring of `axis` around by `degrees` in `steps` mouse moves: one
// drag, as a user makes it.
inline void dragRing(PoseEditorView* editor, int axis, double degrees, int steps)
{
    const double radians = degrees * std::numbers::pi / 180.0;
    const QPoint start = editor->projectedRingPoint(axis, 0.0).toPoint();
    QCOMPARE(editor->ringAt(start), axis);
    // The path is the screen arc as it is at the press: the ring turns with
    // the joint while dragged, and its points would run ahead of the mouse.
    const QPointF centre = editor->projectedRingCentre();
    std::vector<QPoint> path;
    for (int s = 1; s <= steps; ++s)
        path.push_back((centre + 1.4 * (editor->projectedRingPoint(axis, radians * s / steps) - centre)).toPoint());
    QTest::mousePress(editor->viewport(), Qt::LeftButton, {}, start);
    for (const QPoint& p : path)
        QTest::mouseMove(editor->viewport(), p);
    QTest::mouseRelease(editor->viewport(), Qt::LeftButton, {}, path.back());
}

}  // namespace kinema::test
