#pragma once

#include "formaterror.h"

#include <formats/formatsexport.h>
#include <motion/motion.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kinema {

// Writes a Motion as glTF 2 (through tinygltf) that animation tools read as a
// skeleton: one node per joint (translation = offset) under an "Armature"
// node, one leaf node per end site ("<joint>_end"), a skin binding the joints
// (inverse bind matrices of the rest pose) to a small proxy mesh of one
// octahedron per bone, and one animation as long as the clip with a rotation
// key per frame for every joint and a translation key per frame for every
// joint with position channels. Units and axes are the motion's own.
// AssimpImporter reads the file back to the same world joint positions (float
// precision). Joint names are kept; empty or repeated names are made unique
// because Assimp (so Kinema's own import) finds a channel's node by name. Channel
// layouts and rotation orders are not stored: a re-import has ZYX channels
// and the joints in depth-first order (a BVH-read skeleton already is).
// Throws FormatError (Kind::Io when the file cannot be written, BadInput for a
// motion without frames or with non-finite values).
class KINEMA_FORMATS_EXPORT GltfExporter {
public:
    enum class Format { Glb, Gltf };

    // .gltf also writes the buffer beside it: x.gltf (or x.GLTF) gets x.bin.
    static void writeFile(const Motion& motion, const std::string& path, Format format);
    // The format from the extension: .glb or .gltf (any case).
    static void writeFile(const Motion& motion, const std::string& path);
    // A whole .glb file image.
    static std::vector<std::uint8_t> toGlb(const Motion& motion);
};

} // namespace kinema
