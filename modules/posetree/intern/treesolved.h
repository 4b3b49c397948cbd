#pragma once

#include "../spatialposetree.h"
#include "treechecks.h"

#include <motion/forwardkinematics.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <optional>
#include <unordered_map>

namespace kinema {

// A node's interpolator and what evaluation needs beside it. Child-fed
// targets are solved once with a placeholder value (the reference's
// encoding); each evaluation re-blends them through their cardinal
// functions beta_k(c), so a child moving over time costs O(n k) per frame,
// not a solve.
//
// The cardinal functions come from the same solve: the interpolated values
// carry k extra columns, the indicator of child target k (1 there, 0 at every
// other target), and the interpolant of an indicator is exactly beta_k (the
// solution is linear in the values). That is what RbfInterpolator::
// cardinalWeights gives too, but this way no Eigen object allocated inside
// libkinema_synthesis (built for another instruction set, with its own heap
// alignment) is ever freed here, and one evaluate() call gives both parts.
struct SpatialPoseTree::Solved {
    std::string error;  // non-empty: the node could not be solved
    Pose reference;
    PoseEncoding encoding;
    RbfInterpolator rbf;
    Eigen::VectorXd placeholder;
    std::vector<int> childTargets;  // target indices fed by children
    std::vector<PoseTreeNodeId> childIds;
    std::unordered_map<intern::PositionKey, int, intern::PositionKeyHash> exact;
    std::optional<Ground> ground;  // of the embedded clip, for rootPathFromClip

    std::unique_ptr<Solved> clone() const
    {
        auto copy = std::make_unique<Solved>();
        copy->error = error;
        copy->reference = reference;
        copy->encoding = encoding;
        copy->rbf = rbf;
        copy->placeholder = placeholder;
        copy->childTargets = childTargets;
        copy->childIds = childIds;
        copy->exact = exact;
        copy->ground = ground;
        return copy;
    }
};

}  // namespace kinema
