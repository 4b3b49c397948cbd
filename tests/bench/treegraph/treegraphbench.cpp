// kinema-treegraph-bench: the node-graph editor of the Pose Tree dock with a
// large tree (the targets: 1,000 nodes, pan and zoom paint <= 16 ms,
// automatic layout of 1,000 nodes <= 200 ms).
//
// The real PoseTreeGraphView in a 1280 x 800 window on a tree of `--nodes`
// nodes of the CMU walk's skeleton, random fan-out of 1 to 8 (fixed seed),
// each node with a target so its box draws a figure. Paint is one
// synchronous repaint of the viewport (QWidget::repaint) after a pan or zoom
// step, the whole frame as Qt draws it; the peer column shows the same
// repaint with every box drawn in full detail, the view zoomed to 1:1.
//
// Then the Control Space dock (the target: a cursor drag in a
// 200-target node of a 31-joint skeleton evaluated and redrawn <= 16 ms per
// move, and a 5,000-target embedded node painted <= 16 ms): the real
// ControlSpaceView on embedded nodes of the walk and of the long clip.
//
//   xvfb-run -a -s '-screen 0 1280x800x24' kinema-treegraph-bench [--nodes N] [--steps S]

#include <benchrow.h>

#include <views/controlspaceview.h>
#include <views/posetreegraphview.h>
#include <views/workbench.h>

#include <document/treecommands.h>
#include <formats/bvhreader.h>
#include <posetree/motionembedding.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QGraphicsScene>
#include <QScrollBar>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace kinema;

namespace {

void settle(int ms)
{
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Milliseconds of `repaints` synchronous repaints, each after `step`.
template <typename Step> std::vector<double> timeRepaints(PoseTreeGraphView& view, int repaints, Step step)
{
    std::vector<double> ms;
    for (int i = 0; i < repaints; ++i) {
        step(i);
        QElapsedTimer timer;
        timer.start();
        view.viewport()->repaint();
        ms.push_back(timer.nsecsElapsed() / 1e6);
    }
    return ms;
}

// Milliseconds per cursor move in the Control Space view of an embedded
// node of `frames` frames of `motion`: the move (pose evaluated, scene
// updated) and the synchronous frame it causes (paint = viewer frame +
// glFinish, the viewport's measurement).
struct CursorRun {
    double move = 0.0, paint = 0.0, cycle = 0.0;
    int targets = 0;
};

CursorRun cursorDrag(const Motion& motion, int frames, int steps)
{
    DocumentTree entry;
    entry.name = QStringLiteral("embedded");
    entry.tree = SpatialPoseTree(motion.skeleton());
    entry.tree.setFrameTime(motion.frameTime());
    entry.tree.addClip(PoseTreeClip{"bench.bvh", std::make_shared<const Motion>(motion)});
    EmbeddingOptions options;
    options.last = std::min(frames, motion.frameCount()) - 1;
    PoseTreeNodeId node = kNoPoseTreeNode;
    embedMotion(entry.tree, 0, options, kNoPoseTreeNode, &node);
    entry.tree.solveAll();
    Document document;
    TechniqueRegistry registry;
    Workbench workbench(document, registry);
    ControlSpaceView view(workbench);
    view.resize(960, 640);
    view.show();
    document.undoStack().push(new AddTreeCommand(document, std::move(entry)));
    document.selection().setNode(node);
    settle(300);
    view.setMeasurePaint(true);
    const PoseTreeNode* n = document.tree(document.treeIds().front())->tree.node(node);
    // The cursor swept between two targets' places, as a drag does.
    const Eigen::Vector3d a = n->targets.front().at, b = n->targets[n->targets.size() / 2].at;
    std::vector<double> moves, paints, cycles;
    for (int i = 0; i < steps; ++i) {
        const double t = (i % 20) / 19.0;
        QElapsedTimer timer;
        timer.start();
        view.setCursorPosition(a + (b - a) * t + Eigen::Vector3d(1e-3, 1e-3, 0) * (i % 2));
        moves.push_back(timer.nsecsElapsed() / 1e6);
        // The frame the move asked for, drawn now (paintGL runs on repaint
        // of a QOpenGLWidget only via its paint event: let it come).
        const quint64 frames = view.framesRendered();
        while (view.framesRendered() == frames && timer.elapsed() < 1000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        cycles.push_back(timer.nsecsElapsed() / 1e6);
        paints.push_back(view.lastPaintMilliseconds());
    }
    return {median(moves), median(paints), median(cycles), static_cast<int>(n->targets.size())};
}

}  // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    int nodes = 1000, steps = 40;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--nodes")
            nodes = std::max(2, std::atoi(argv[i + 1]));
        else if (flag == "--steps")
            steps = std::max(4, std::atoi(argv[i + 1]));
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    Motion walk;
    try {
        walk = BvhReader::readFile(std::string(KINEMA_TEST_DATA) + "/mocap/walk_cmu_05_01.bvh");
    } catch (const std::exception& error) {
        std::fprintf(stderr, "kinema-treegraph-bench: %s\n", error.what());
        return 1;
    }

    // A bushy tree: each new node under a random earlier one with room left.
    DocumentTree entry;
    entry.name = QStringLiteral("bench");
    entry.tree = SpatialPoseTree(walk.skeleton());
    entry.tree.setFrameTime(walk.frameTime());
    std::mt19937 random(7);
    std::vector<PoseTreeNodeId> ids;
    std::vector<int> room;
    for (int i = 0; i < nodes; ++i) {
        PoseTreeNodeId parent = kNoPoseTreeNode;
        if (!ids.empty()) {
            int pick = 0;
            do
                pick = std::uniform_int_distribution<int>(0, static_cast<int>(ids.size()) - 1)(random);
            while (room[static_cast<size_t>(pick)] == 0);
            --room[static_cast<size_t>(pick)];
            parent = ids[static_cast<size_t>(pick)];
        }
        PoseTreeNodeId id = kNoPoseTreeNode;
        entry.tree.addNode("node " + std::to_string(i) + std::string(static_cast<size_t>(i % 13), 'x'), 2, parent, &id);
        PoseTarget target;
        target.pose = walk.pose((i * 37) % walk.frameCount());
        entry.tree.addTarget(id, target);
        ids.push_back(id);
        room.push_back(std::uniform_int_distribution<int>(1, 8)(random));
    }

    Document document;
    TechniqueRegistry registry;
    Workbench workbench(document, registry);
    PoseTreeGraphView view(workbench);
    view.resize(1280, 800);
    view.show();
    settle(300);
    QElapsedTimer timer;
    timer.start();
    document.undoStack().push(new AddTreeCommand(document, std::move(entry)));
    const double showMs = timer.nsecsElapsed() / 1e6;
    settle(300);

    std::vector<double> layoutMs;
    for (int i = 0; i < 9; ++i) {
        timer.restart();
        view.autoLayout();
        layoutMs.push_back(timer.nsecsElapsed() / 1e6);
    }
    view.frameAll();
    settle(100);
    const std::vector<double> pan = timeRepaints(view, steps, [&](int i) {
        QScrollBar* bar = view.horizontalScrollBar();
        bar->setValue(bar->value() + (i % 2 ? -40 : 40));
    });
    const std::vector<double> zoom = timeRepaints(view, steps, [&](int i) {
        const double f = i % 2 ? 1.0 / 1.1 : 1.1;
        view.scale(f, f);
    });
    // The peer: full detail (names, figures) at 1:1 over the same tree.
    view.setTransform(QTransform());
    // Over the root, at the top of the drawing.
    view.centerOn(view.scene()->itemsBoundingRect().center().x(), view.scene()->itemsBoundingRect().top() + 200);
    settle(50);
    const std::vector<double> detail = timeRepaints(view, steps, [&](int i) {
        QScrollBar* bar = view.horizontalScrollBar();
        bar->setValue(bar->value() + (i % 2 ? -40 : 40));
    });

    using bench::BenchRow;
    using bench::Unit;
    std::printf("kinema-treegraph-bench: %d nodes (%d items), window %dx%d\n", nodes,
                static_cast<int>(view.scene()->items().size()), view.width(), view.height());
    bench::printHeading("Pose Tree graph, " + std::to_string(nodes) + " nodes (medians)");
    bench::printRow(BenchRow::shown("tree shown (boxes, figures, layout)", bench::seconds(showMs / 1000.0)));
    bench::printRow(BenchRow::atMost("automatic layout", {median(layoutMs) / 1000.0, Unit::Seconds}, 0.2,
                                     "layoutTree and placing the boxes"));
    const std::string peer = "1:1, full detail: " + bench::seconds(median(detail) / 1000.0);
    bench::printRow(BenchRow::atMost("pan paint, all in view", {median(pan) / 1000.0, Unit::Seconds}, 0.016, peer));
    bench::printRow(BenchRow::atMost("zoom paint, all in view", {median(zoom) / 1000.0, Unit::Seconds}, 0.016, peer));

    // The Control Space dock: a cursor drag in an embedded node of the walk
    // (31 joints), 200 targets and as many as the long clip gives up to 5,000.
    Motion longClip;
    try {
        longClip = BvhReader::readFile(std::string(KINEMA_TEST_DATA) + "/mocap/long_basketball_cmu_06_13.bvh");
    } catch (const std::exception& error) {
        std::fprintf(stderr, "kinema-treegraph-bench: %s\n", error.what());
        return 1;
    }
    const CursorRun small = cursorDrag(walk, 200, steps * 2);
    const CursorRun large = cursorDrag(longClip, 5000, steps * 2);
    bench::printHeading("Control Space, cursor drag per mouse move (medians, 960x640)");
    for (const CursorRun* run : {&small, &large}) {
        const std::string name = std::to_string(run->targets) + " targets";
        bench::printRow(BenchRow::atMost(name + ": move until its frame is drawn", {run->cycle / 1000.0, Unit::Seconds},
                                         0.016,
                                         "pose evaluated and scene updated " + bench::seconds(run->move / 1000.0)));
        bench::printRow(
            BenchRow::atMost(name + ": paint", {run->paint / 1000.0, Unit::Seconds}, 0.016, "viewer frame + glFinish"));
    }
    return 0;
}
