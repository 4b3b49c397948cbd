#pragma once

#include "formaterror.h"

#include <formats/formatsexport.h>
#include <motion/motion.h>

#include <cstddef>
#include <string>

struct aiScene;

namespace kinema {

// Reads the skeleton and the first animation of an FBX, glTF 2 (.gltf/.glb) or
// Collada (.dae) file through Assimp. Throws FormatError: Kind::Io when the file
// cannot be opened, Kind::BadInput for anything Assimp refuses or that holds no
// usable skeleton animation (no animation, no keys, non-finite values, a key
// span that would need an absurd number of frames).
//
// The skeleton: the nodes the animation's channels and the meshes' bones name,
// plus their ancestors up to their common ancestor, in depth-first node order
// (parent-first, as a BVH lists them).
// FBX pivot helpers ("Name_$AssimpFbx$_Rotation", ...) fold into their joint;
// an FBX Null above a single root joint (Blender's armature object, which
// carries the axis and unit conversion) folds into the root. Leaf nodes under
// joints that no channel animates (Blender's "_end" leaf bones) become end
// sites; mesh, camera and light nodes are skipped.
//
// The motion reproduces the file's world joint positions: each joint's local
// rotation is its world rotation relative to its parent joint, so the nodes'
// rest rotations (glTF/FBX bones have them, BVH offsets do not) are baked in;
// offsets are rest local translations in world units (scales folded in).
// The root and every joint whose local translation varies get position
// channels; every joint gets ZYX rotation channels, so the result can be
// written as BVH. Frames are sampled uniformly at the key spacing (slerp and
// lerp between keys), 30 fps when the keys give no spacing.
class KINEMA_FORMATS_EXPORT AssimpImporter {
public:
    struct Options {
        // Frame rate when the animation's keys do not give one.
        double defaultFrameRate = 30.0;
        // Refuse more than this many frames x points (memory guard).
        long long maxSamples = 1LL << 25;
    };

    static Motion readFile(const std::string& path, const Options& options);
    static Motion readFile(const std::string& path) { return readFile(path, Options{}); }
    // A file image in memory; `formatHint` is the extension ("glb", "fbx", ...)
    // and `name` is used in error messages in place of a path.
    static Motion readData(const void* data, std::size_t size, const std::string& formatHint, const std::string& name,
                           const Options& options);
    static Motion readData(const void* data, std::size_t size, const std::string& formatHint, const std::string& name)
    {
        return readData(data, size, formatHint, name, Options{});
    }
    // A scene already imported by Assimp.
    static Motion fromScene(const aiScene& scene, const std::string& name, const Options& options);
};

} // namespace kinema
