// kinema-timeline-bench: the 3D timeline's paint and frame cycle with many
// key pose figures (the performance target: 500 figures x 31 joints
// with frame labels at 1280 x 800 under Xvfb / llvmpipe, paint <= 12 ms,
// frameSwapped-to-frameSwapped cycle <= 25 ms).
//
// The real TimelineView on the long CMU clip with 500 evenly spaced key
// poses. Frames are forced back to back by orbiting the camera (a right-drag
// step per frame, sent as soon as the previous frame was swapped), so every
// frame is a real camera change. Paint = viewer->frame() + glFinish (the
// viewport's measurement); cycle = the time between consecutive frameSwapped
// signals, i.e. paint plus Qt's composition and the X11 swap.
//
//   xvfb-run -a -s '-screen 0 1280x800x24' kinema-timeline-bench [--frames N]
//       [--keys K] [--clip FILE.bvh] [--width W] [--height H]

#include <benchrow.h>
#include <testpaths.h>

#include <views/curveeditorview.h>
#include <views/osgviewport.h>
#include <views/poseeditorview.h>
#include <views/timelineview.h>
#include <views/workbench.h>

#include <analysis/keyposeextractor.h>
#include <document/documentcommand.h>
#include <formats/bvhreader.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace kinema;

namespace {

struct Stats {
    double median = 0.0, p95 = 0.0;
};

Stats stats(std::vector<double> v)
{
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p95 = v[std::min(v.size() - 1, size_t(0.95 * double(v.size())))];
    return s;
}

struct Run {
    Stats paint, cycle, cpu;
    int frames = 0;
};

// `frames` frames back to back, each after one orbit step.
Run measure(TimelineView& view, int frames)
{
    OsgViewport* viewport = view.viewport();
    viewport->setMeasurePaint(true);
    const QPointF start(viewport->width() * 0.5, viewport->height() * 0.9);
    QPointF at = start;
    auto send = [&](QEvent::Type type, Qt::MouseButtons buttons) {
        QMouseEvent event(type, at, viewport->mapToGlobal(at), Qt::RightButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(viewport, &event);
    };
    send(QEvent::MouseButtonPress, Qt::RightButton);

    std::vector<double> paints, cycles, cpus;
    struct timespec cpu0;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
    QElapsedTimer clock;
    QEventLoop loop;
    const int warmup = 5;
    int swapped = 0;
    double step = 2.0;
    auto next = [&] {
        // Orbit back and forth so the whole run stays near the framed view.
        if (at.x() > start.x() + 60 || at.x() < start.x() - 60)
            step = -step;
        at += QPointF(step, 0);
        send(QEvent::MouseMove, Qt::RightButton);
    };
    std::vector<double> waits, composes;
    double renderedAt = 0.0, composeAt = 0.0;
    const QMetaObject::Connection c1 =
        QObject::connect(viewport, &OsgViewport::frameRendered, [&] { renderedAt = clock.nsecsElapsed() / 1e6; });
    const QMetaObject::Connection c2 =
        QObject::connect(viewport, &QOpenGLWidget::aboutToCompose, [&] { composeAt = clock.nsecsElapsed() / 1e6; });
    const QMetaObject::Connection connection = QObject::connect(viewport, &QOpenGLWidget::frameSwapped, [&] {
        const double elapsed = clock.nsecsElapsed() / 1e6;
        if (swapped > warmup) {
            waits.push_back(renderedAt - viewport->lastPaintMilliseconds());
            composes.push_back(elapsed - composeAt);
        }
        clock.restart();
        ++swapped;
        if (swapped > warmup) {
            cycles.push_back(elapsed);
            paints.push_back(viewport->lastPaintMilliseconds());
            struct timespec cpu1;
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
            cpus.push_back((cpu1.tv_sec - cpu0.tv_sec) * 1e3 + (cpu1.tv_nsec - cpu0.tv_nsec) / 1e6);
        }
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
        if (int(cycles.size()) >= frames)
            loop.quit();
        else
            next();
    });
    QTimer::singleShot(0, [&] {
        clock.start();
        next();
    });
    QTimer::singleShot(120000, &loop, &QEventLoop::quit);  // never hang a bench run
    loop.exec();
    QObject::disconnect(connection);
    QObject::disconnect(c1);
    QObject::disconnect(c2);
    std::printf("  (request to paint %.2f ms, composition and swap %.2f ms, medians)\n", stats(waits).median,
                stats(composes).median);
    send(QEvent::MouseButtonRelease, Qt::NoButton);
    viewport->setMeasurePaint(false);
    Run run;
    run.paint = stats(paints);
    run.cycle = stats(cycles);
    run.frames = int(cycles.size());
    run.cpu = stats(cpus);
    return run;
}

void report(const char* name, const Run& run)
{
    std::printf("  %-26s paint median %6.2f ms  p95 %6.2f ms | cycle median %6.2f ms  p95 %6.2f ms  (%d frames)\n",
                name, run.paint.median, run.paint.p95, run.cycle.median, run.cycle.p95, run.frames);
    std::printf("  %-26s process CPU per cycle median %6.2f ms (all threads; independent of other load)\n", "",
                run.cpu.median);
}

void settle(int ms)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

}  // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    int frames = 100, keys = 500, width = 1280, height = 800;
    std::string clipPath = kinema::test::dataDir() + "/mocap/long_basketball_cmu_06_13.bvh";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--frames")
            frames = std::max(10, std::atoi(argv[i + 1]));
        else if (flag == "--keys")
            keys = std::max(2, std::atoi(argv[i + 1]));
        else if (flag == "--clip")
            clipPath = argv[i + 1];
        else if (flag == "--width")
            width = std::max(200, std::atoi(argv[i + 1]));
        else if (flag == "--height")
            height = std::max(200, std::atoi(argv[i + 1]));
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }

    Motion motion;
    try {
        motion = BvhReader::readFile(clipPath);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "kinema-timeline-bench: %s\n", error.what());
        return 1;
    }
    // Not prepareClip: extracting key poses would time the analysis; the bench
    // wants exactly `keys` figures, evenly spaced.
    Clip clip;
    clip.name = QStringLiteral("long");
    clip.ground = estimateGround(motion);
    clip.keyPoses.frames = KeyPoseExtractor::evenlySpaced(motion.frameCount(), keys);
    clip.motion = std::move(motion);
    const int joints = clip.motion.jointCount();
    const int figures = int(clip.keyPoses.frames.size());

    Document document;
    TechniqueRegistry registry;
    Workbench workbench(document, registry);
    document.undoStack().push(new AddClipCommand(document, std::move(clip)));
    document.selection().setClip(document.firstClip());
    // A chosen pose and its similar ones: the highlight colours are part of
    // what a user looks at.
    document.selection().chooseKeyPose(document.clip(document.firstClip())->keyPoses.frames[figures / 2]);

    TimelineView view(workbench);
    view.resize(width, height);
    view.show();
    settle(500);
    OsgViewport* viewport = view.viewport();
    if (viewport->framesRendered() == 0) {
        std::fprintf(stderr, "kinema-timeline-bench: nothing rendered (no X display? run under xvfb-run)\n");
        return 1;
    }
    viewport->makeCurrent();
    const char* renderer =
        reinterpret_cast<const char*>(QOpenGLContext::currentContext()->functions()->glGetString(GL_RENDERER));
    const std::string rendererName = renderer ? renderer : "?";
    viewport->doneCurrent();

    std::printf("kinema-timeline-bench: %d key pose figures x %d joints with frame labels\n", figures, joints);
    std::printf("  window %dx%d, 3D viewport %dx%d device px, %s\n", view.width(), view.height(),
                viewport->deviceSize().width(), viewport->deviceSize().height(), rendererName.c_str());
    const Run all = measure(view, frames);
    report("whole timeline (frame all)", all);

    // Zoomed in on a stretch: culling keeps chunks off screen out of the draw.
    const QPointF centre(viewport->width() * 0.5, viewport->height() * 0.5);
    for (int i = 0; i < 12; ++i) {
        QWheelEvent wheel(centre, viewport->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(viewport, &wheel);
    }
    settle(200);
    const Run zoomed = measure(view, frames);
    report("zoomed in", zoomed);

    // Idle: no frame renders without a reason.
    settle(200);
    const quint64 before = viewport->framesRendered();
    settle(1000);
    const quint64 idle = viewport->framesRendered() - before;

    // What a redraw after an edit touches: an edit of one joint over 40
    // frames around a key pose, seen by the timeline, a curve editor on that
    // joint and a pose editor showing another frame. Each view subscribes to
    // the document's one change notification and redraws only what it names.
    const int editedJoint = std::min(joints - 1, 3);
    document.selection().setJoint(editedJoint);
    CurveEditorView curves(workbench);
    curves.resize(600, 300);
    curves.show();
    PoseEditorView poses(workbench);
    poses.resize(600, 400);
    poses.show();
    settle(300);
    const int keyAt = document.clip(document.firstClip())->keyPoses.frames[figures / 2];
    JointMask mask(joints);
    mask.set(editedJoint);
    const ClipId id = document.firstClip();
    const int editFirst = std::max(0, keyAt - 20);
    MotionDelta delta = MotionDelta::capture(document.clip(id)->motion, {{editFirst, 40}}, mask);
    const quint64 poseRedrawsBefore = poses.redrawnFrames();
    for (int f = 0; f < delta.coveredFrames(); ++f)
        delta.after(f, 0) = delta.before(f, 0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
    document.undoStack().push(new MotionEditCommand(document, id, std::move(delta), QStringLiteral("bench edit")));
    settle(100);
    const int keysInEdit =
        int(std::count_if(document.clip(id)->keyPoses.frames.begin(), document.clip(id)->keyPoses.frames.end(),
                          [&](int f) { return f >= editFirst && f < editFirst + 40; }));

    using bench::BenchRow;
    using bench::Unit;
    bench::printHeading("Redraw after an edit of 1 joint x 40 frames (of " +
                        std::to_string(document.clip(id)->motion.frameCount()) + ")");
    bench::printRow(BenchRow::atMost("timeline: key pose figures rewritten",
                                     {double(view.lastRewrittenFigures().size()), Unit::Count}, double(keysInEdit),
                                     std::to_string(keysInEdit) + " key poses lie in the edit, " +
                                         std::to_string(figures) + " shown"));
    // The frame after an edited span is solved again too: its Euler angles
    // were unwrapped near the old values of the one before it.
    bench::printRow(BenchRow::atMost("curve editor: frames resampled",
                                     {double(curves.lastRecomputedFrames()), Unit::Count}, 41.0,
                                     "the 40 edited frames and the one after them"));
    bench::printRow(BenchRow::atMost("pose editor: frames redrawn",
                                     {double(poses.redrawnFrames() - poseRedrawsBefore), Unit::Count},
                                     poses.shownFrame() >= editFirst && poses.shownFrame() < editFirst + 40 ? 1.0 : 0.0,
                                     "its one shown frame, when the edit reaches it"));

    bench::printHeading("3D timeline targets (whole timeline, medians)");
    bench::printRow(
        BenchRow::atMost("paint", {all.paint.median / 1000.0, Unit::Seconds}, 0.012, "viewer frame + glFinish"));
    bench::printRow(BenchRow::atMost("frame cycle", {all.cycle.median / 1000.0, Unit::Seconds}, 0.025,
                                     "frameSwapped to frameSwapped"));
    bench::printRow(
        BenchRow::atMost("frames rendered in 1 s idle", {double(idle), Unit::Count}, 0.0, "no frame without a reason"));
    return 0;
}
