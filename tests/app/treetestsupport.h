#pragma once

// What the shell's pose tree tests share: a three-level tree whose middle
// level lives in a file of its own, over a shipped walk, and a mouse drag
// through the docks that show it.

#include <formats/motionio.h>
#include <mainwindow.h>
#include <posetree/posetreefile.h>
#include <views/posetreegraphview.h>

#include <testpaths.h>

#include <QDir>
#include <QFile>
#include <QPoint>
#include <QPointF>
#include <QTest>
#include <QWidget>

namespace kinema::test {

// root "walk" (2 targets) -> "arms" in arms.kptree.json (2 targets) -> "left" (1 target)
inline void writeThreeLevelTree(const QString& folder)
{
    const QString clip = QDir(folder).filePath(QStringLiteral("walk.bvh"));
    QFile::copy(dataFile("mocap/walk_cmu_05_01.bvh"), clip);
    const auto motion = std::make_shared<const Motion>(readMotion(clip.toStdString()));
    SpatialPoseTree tree(motion->skeleton());
    tree.setFrameTime(motion->frameTime());
    tree.addClip(PoseTreeClip{clip.toStdString(), motion});
    auto target = [&](int frame, double x, double y) {
        PoseTarget t;
        t.at = Eigen::Vector3d(x, y, 0);
        t.pose = motion->pose(frame);
        t.sourceClip = 0;
        t.sourceFrame = frame;
        return t;
    };
    PoseTreeNodeId root = kNoPoseTreeNode, arms = kNoPoseTreeNode, left = kNoPoseTreeNode;
    tree.addNode("walk", 2, kNoPoseTreeNode, &root);
    tree.addNode("arms", 2, root, &arms);
    tree.addNode("left", 2, arms, &left);
    tree.addTargets(root, {target(0, 0, 0), target(100, 1, 0)});
    tree.addTargets(arms, {target(20, 0, 0), target(80, 0, 1)});
    tree.addTarget(left, target(40, 0, 0));
    tree.setSubtreeFile(arms, "arms.kptree.json");
    PoseTreeFile::write(tree, QDir(folder).filePath(QStringLiteral("walk.kptree.json")).toStdString());
}

inline PoseTreeGraphView* graphOf(MainWindow* window)
{
    return window->findChild<PoseTreeGraphView*>(QStringLiteral("poseTreeView"));
}

// A left drag point by point with a pause after each move, as a user makes
// it: the views see every intermediate move and the frames between them, so
// what a drag does in steps (one undo step, a marker under the mouse) is
// what is tested.
inline void dragWithMouse(QWidget* widget, const QPoint& from, const QPoint& to, int steps)
{
    QTest::mousePress(widget, Qt::LeftButton, {}, from);
    for (int s = 1; s <= steps; ++s) {
        const QPointF p = QPointF(from) + (QPointF(to) - QPointF(from)) * (double(s) / steps);
        QTest::mouseMove(widget, p.toPoint());
        QTest::qWait(10);
    }
    QTest::mouseRelease(widget, Qt::LeftButton, {}, to);
}

}  // namespace kinema::test
