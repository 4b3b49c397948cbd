#pragma once

// What tests of the Control Space share, in the views' own tests and in the
// shell's sessions that drive it in a window.

#include <posetree/spatialposetree.h>
#include <views/controlspaceview.h>

#include <QPoint>
#include <QPointF>
#include <QToolBar>

#include <algorithm>
#include <cmath>

namespace kinema::test {

// A widget point of `view` at least `clearance` px from every marker of
// `node` (the node it shows), nearest the middle among such points, and off
// the tool bar and the figure inset: where a press grabs the cursor rather
// than a marker. The most clear point when none is clear enough.
inline QPoint freePoint(const ControlSpaceView& view, const PoseTreeNode& node, double clearance = 30.0)
{
    const int top = view.toolBar()->height() + 20;
    const int insetLeft = view.width() - int(0.34 * std::min(view.width(), view.height())) - 30;
    QPoint best;
    double bestScore = -1.0;
    for (int y = top; y < view.height() - 40; y += 10)
        for (int x = 40; x < insetLeft; x += 10) {
            double nearest = 1e9;
            for (int i = 0; i < int(node.targets.size()); ++i) {
                const QPointF p = view.projectedTarget(i);
                nearest = std::min(nearest, std::hypot(p.x() - x, p.y() - y));
            }
            const double centre = std::hypot(x - view.width() / 2.0, y - view.height() / 2.0);
            const double score = nearest >= clearance ? 1e6 - centre : nearest;
            if (score > bestScore) {
                bestScore = score;
                best = QPoint(x, y);
            }
        }
    return best;
}

}  // namespace kinema::test
