#pragma once

#include <motion/skeleton.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace kinema::intern {

// A thin octahedron along every bone of the rest pose, each vertex bound to
// the bone's joint alone. Importers that build an armature only from a
// skinned mesh (Blender, three.js's SkinnedMesh) need one; it also shows the
// figure in a viewer. Vertices are in the rest pose's world space, where the
// skin's bind matrices put them.
struct BoneProxy {
    std::vector<Eigen::Vector3f> positions;
    std::vector<std::uint16_t> joints; // one per vertex
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise seen from outside
};

// Skeletons of more than 65,536 joints cannot be bound through 16-bit joint
// indices; the caller refuses them before this is reached.
BoneProxy makeBoneProxy(const Skeleton& skeleton);

} // namespace kinema::intern
