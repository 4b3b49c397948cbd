#pragma once

#include "../spatialposetree.h"
#include "treechecks.h"

#include <motion/forwardkinematics.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <map>
#include <memory>
#include <optional>
#include <unordered_map>

namespace kinema {

namespace intern {

// One RBF solve over some of a node's targets. Child-fed targets are solved
// once with a placeholder value (the reference's encoding); each evaluation
// re-blends them through their cardinal functions beta_k(c), so a child
// moving over time costs O(n k) per frame, not a solve.
//
// The cardinal functions come from the same solve: the interpolated values
// carry k extra columns, the indicator of child target k (1 there, 0 at every
// other target), and the interpolant of an indicator is exactly beta_k (the
// solution is linear in the values). That is what RbfInterpolator::
// cardinalWeights gives too, but this way no Eigen object allocated inside
// libkinema_synthesis (built for another instruction set, with its own heap
// alignment) is ever freed here, and one evaluate() call gives both parts.
struct TargetSolve {
    std::string error;  // non-empty: these targets could not be solved
    RbfInterpolator rbf;
    std::vector<int> rows;                                        // the node's target index of each row
    std::vector<PoseTreeNodeId> childIds;                         // the child feeding indicator column k
    std::unordered_map<PositionKey, int, PositionKeyHash> exact;  // position -> the node's target index
    // rbf in single precision for batches of cursors, made on first use
    // (SpatialPoseTree::posesAtApproximately); any change to rbf drops it.
    mutable std::optional<RbfInterpolator::SinglePrecision> single;
};

// Solves the node's targets `rows` (ascending indices into node.targets)
// from scratch; no rows: an unsolved set (the node gives its reference).
TargetSolve solveTargets(const PoseTreeNode& node, const PoseEncoding& encoding, const Eigen::VectorXd& placeholder,
                         std::vector<int> rows, const std::function<bool(double)>& progress = {});
// Adds the node's explicit-pose targets `rows` to a solved set by the
// bordered update (RbfInterpolator::addTargets); empty or why it refused
// (the set is unchanged then).
std::string extendTargets(TargetSolve& set, const PoseTreeNode& node, const PoseEncoding& encoding,
                          const std::vector<int>& rows);
// Brings a solved set to the node's targets as they are now, the same rows
// in other places or with other poses: the rows that differ (those edited,
// and any whose alignment signs followed) by a low-rank update of the kept
// factorisation (RbfInterpolator::updateTargets), not a solve. Empty or why
// it could not (the set is unchanged then).
std::string refreshTargets(TargetSolve& set, const PoseTreeNode& node, const PoseEncoding& encoding,
                           const Eigen::VectorXd& placeholder);
// The node's targets `removed` (ascending) went, none of them in the set:
// the set's indices follow the ones that stay.
void renumberTargets(TargetSolve& set, const std::vector<int>& removed);

}  // namespace intern

// A node's solves and what evaluation needs beside them. Each path plays
// against the targets it was authored with: the main path against the
// node's own targets (`own`), a branch against those plus its edits'
// targets, a free cursor against all of them. The solves beyond `own` start
// as a copy of it and take the other targets by the bordered update, on
// first use; an edit of the node's own targets drops them.
struct SpatialPoseTree::Solved {
    Pose reference;
    PoseEncoding encoding;
    Eigen::VectorXd placeholder;
    intern::TargetSolve own;  // the targets of no branch
    // Keyed by the branch names (sorted) whose targets join the own ones;
    // null where those branches have no targets (`own` serves).
    std::map<std::vector<std::string>, std::unique_ptr<intern::TargetSolve>> withBranches;
    std::optional<Ground> ground;  // of the embedded clip, for rootPathFromClip

    std::unique_ptr<Solved> clone() const
    {
        auto copy = std::make_unique<Solved>();
        copy->reference = reference;
        copy->encoding = encoding;
        copy->placeholder = placeholder;
        copy->own = own;
        for (const auto& [names, set] : withBranches)
            copy->withBranches.emplace(names, set ? std::make_unique<intern::TargetSolve>(*set) : nullptr);
        copy->ground = ground;
        return copy;
    }
};

}  // namespace kinema
