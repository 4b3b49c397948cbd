#pragma once

#include "formaterror.h"

#include <motion/motion.h>

#include <string>
#include <vector>

namespace kinema {

// Reading and writing by file extension (any case). In: bvh (our reader), fbx,
// gltf, glb, dae (Assimp). Out: bvh (our writer), gltf, glb (Assimp); FBX and
// Collada are not written because Assimp's exports of them do not read back.
// Throws FormatError; an unsupported extension gets a message listing the
// supported ones.
struct MotionReadOptions {
    // BVH: read the complete frames of a file that ends early (see BvhReader).
    bool allowTruncated = false;
    // Where the reader's warnings go when set.
    std::vector<FormatWarning>* warnings = nullptr;
};
Motion readMotion(const std::string& path, const MotionReadOptions& options);
Motion readMotion(const std::string& path);
void writeMotion(const Motion& motion, const std::string& path);

// "bvh", "fbx", "gltf", "glb" or "dae" for a supported extension, else "".
std::string formatName(const std::string& path);
bool canReadMotion(const std::string& path);
bool canWriteMotion(const std::string& path);
const std::vector<std::string>& readableFormats();
const std::vector<std::string>& writableFormats();

} // namespace kinema
