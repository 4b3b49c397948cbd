#pragma once

#include "formaterror.h"

#include <formats/formatsexport.h>
#include <motion/motion.h>

#include <string>
#include <vector>

namespace kinema {

// Reading and writing by file extension (any case). In: bvh (our reader), fbx,
// gltf, glb, dae (Assimp). Out: bvh (our writer), gltf, glb (Assimp); FBX and
// Collada are not written because Assimp's exports of them do not read back.
// Throws FormatError; an unsupported extension gets a message listing the
// supported ones. Only regular files are read (regularfile.h): a pipe, a
// device or a folder is refused before it is opened, and so is an empty file.
struct MotionReadOptions {
    // BVH: read the complete frames of a file that ends early (see BvhReader).
    bool allowTruncated = false;
    // Where the reader's warnings go when set.
    std::vector<FormatWarning>* warnings = nullptr;
};
KINEMA_FORMATS_EXPORT Motion readMotion(const std::string& path, const MotionReadOptions& options);
KINEMA_FORMATS_EXPORT Motion readMotion(const std::string& path);
KINEMA_FORMATS_EXPORT void writeMotion(const Motion& motion, const std::string& path);

// "bvh", "fbx", "gltf", "glb" or "dae" for a supported extension, else "".
KINEMA_FORMATS_EXPORT std::string formatName(const std::string& path);
KINEMA_FORMATS_EXPORT bool canReadMotion(const std::string& path);
KINEMA_FORMATS_EXPORT bool canWriteMotion(const std::string& path);
KINEMA_FORMATS_EXPORT const std::vector<std::string>& readableFormats();
KINEMA_FORMATS_EXPORT const std::vector<std::string>& writableFormats();

}  // namespace kinema
