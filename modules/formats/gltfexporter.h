#pragma once

#include "formaterror.h"

#include <motion/motion.h>

#include <cstdint>
#include <string>
#include <vector>

namespace kinema {

// Writes a Motion as glTF 2 through Assimp: one node per joint (translation =
// offset) under a static scene node, one leaf node per end site ("<joint>_end"),
// and one animation with a rotation key per frame for every joint and a
// translation key per frame for every translated joint (one constant key for
// the others). No mesh: Assimp's glTF 2 exporter writes node animations
// without one, and AssimpImporter reads the file back to the same world joint
// positions (float precision). Joint names are kept; empty or repeated names
// are made unique because glTF channels find their node by name. Channel
// layouts and rotation orders are not stored: a re-import has ZYX channels
// and the joints in depth-first order (a BVH-read skeleton already is).
// Throws FormatError (Kind::Io when the file cannot be written, BadInput for a
// motion without frames or with non-finite values).
class GltfExporter {
public:
    enum class Format { Glb, Gltf };

    // .gltf also writes the buffer beside it: x.gltf gets x.bin (Assimp strips
    // only a lower-case ".gltf"; x.GLTF gets x.GLTF.bin).
    static void writeFile(const Motion& motion, const std::string& path, Format format);
    // The format from the extension: .glb or .gltf (any case).
    static void writeFile(const Motion& motion, const std::string& path);
    // A whole .glb file image.
    static std::vector<std::uint8_t> toGlb(const Motion& motion);
};

} // namespace kinema
