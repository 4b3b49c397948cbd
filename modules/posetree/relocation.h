#pragma once

#include "spatialposetree.h"

#include <posetree/posetreeexport.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinema {

// Repositioning markers (Spatial keyframes with mocap, §III.B): a user drags
// one target of a node, and with LAMP the others follow as the projection
// says they should. LAMP maps a pose by the orthogonal affine map fitted to
// the control points nearest it in pose space; here every own explicit
// target but the one being placed is a control point, so each target i moves
// by how its LAMP image changes when the dragged target goes from where it
// was to `to`:
//
//   new_i = origin_i + lamp(x_i; controls with the target at `to`)
//                    - lamp(x_i; controls as they were)
//
// Poses like the dragged one follow it, poses unlike it barely move, and a
// drag that returns to its start puts every target back exactly. The dragged
// target lands on `to`. Targets fed by children and branch targets stay.
//
// `origin` holds every target's position as the drag began (all of the
// node's targets, in order): each step of a drag is computed from it, so the
// steps do not drift. Empty string on success, else why (nothing changed).
//
// The controller path follows the markers "without user intervention"
// (§IV): given `originPath`, the node's cursor path as the drag began, every
// path key that sat on an own target (bit for bit, as the keyframe builder
// and an embedding put them) lands on that target's new place, and the keys
// between two such keys move by the blend of their displacements at their
// fraction of the time between them (those before the first or after the
// last by that key's). So at a key pose's time the cursor is still on its
// marker, and playing gives the key pose back exactly. The timing is kept.
KINEMA_POSETREE_EXPORT std::string relocateWithLamp(SpatialPoseTree& tree, PoseTreeNodeId node, int target,
                                                    const Eigen::Vector3d& to,
                                                    const std::vector<Eigen::Vector3d>& origin,
                                                    const CursorTrack* originPath = nullptr);

// The path carried along with targets that moved from `origin` to `now`
// (every target of the node, in order), as relocateWithLamp describes;
// `path` itself when no key sits on a target.
KINEMA_POSETREE_EXPORT CursorTrack carriedPath(const CursorTrack& path, const std::vector<Eigen::Vector3d>& origin,
                                               const std::vector<Eigen::Vector3d>& now);

}  // namespace kinema
