#include "motionio.h"

#include "intern/fileextension.h"

#include "assimpimporter.h"
#include "bvhreader.h"
#include "bvhwriter.h"
#include "gltfexporter.h"
#include "regularfile.h"

#include <algorithm>
#include <cctype>

namespace kinema {

namespace {

using intern::lowerExtension;

bool contains(const std::vector<std::string>& list, const std::string& value)
{
    return std::find(list.begin(), list.end(), value) != list.end();
}

std::string joined(const std::vector<std::string>& list)
{
    std::string out;
    for (const std::string& ext : list)
        out += (out.empty() ? "." : ", .") + ext;
    return out;
}

std::string describe(const std::string& ext)
{
    return ext.empty() ? std::string("a file without an extension") : "the extension \"." + ext + "\"";
}

}  // namespace

const std::vector<std::string>& readableFormats()
{
    static const std::vector<std::string> formats = {"bvh", "fbx", "gltf", "glb", "dae"};
    return formats;
}

const std::vector<std::string>& writableFormats()
{
    static const std::vector<std::string> formats = {"bvh", "gltf", "glb"};
    return formats;
}

std::string formatName(const std::string& path)
{
    const std::string ext = lowerExtension(path);
    return contains(readableFormats(), ext) ? ext : std::string();
}

bool canReadMotion(const std::string& path)
{
    return contains(readableFormats(), lowerExtension(path));
}

bool canWriteMotion(const std::string& path)
{
    return contains(writableFormats(), lowerExtension(path));
}

Motion readMotion(const std::string& path)
{
    return readMotion(path, MotionReadOptions{});
}

Motion readMotion(const std::string& path, const MotionReadOptions& options)
{
    // The BVH reader would wait on a pipe for a writer and read a device to
    // its end, which /dev/zero never reaches; Assimp opens what it is given.
    // An empty regular file is refused before it is opened: the kernel's
    // files under /proc claim a size of 0 and may never end. A missing file
    // is left to the reader's own message.
    const FileStatus status = fileStatus(path);
    if (status.kind == FileKind::Other)
        throw FormatError(FormatError::Kind::Io, path, 0,
                          std::string(kNotRegularFile) + ", which is never read as a clip");
    if (status.kind == FileKind::Regular && status.size == 0)
        throw FormatError(FormatError::Kind::BadInput, path, 0, "the file is empty");
    const std::string ext = lowerExtension(path);
    if (ext == "bvh") {
        BvhReader::Options bvh;
        bvh.allowTruncated = options.allowTruncated;
        bvh.warnings = options.warnings;
        return BvhReader::readFile(path, bvh);
    }
    if (contains(readableFormats(), ext))
        return AssimpImporter::readFile(path);
    throw FormatError(FormatError::Kind::BadInput, path, 0,
                      "cannot read " + describe(ext) + "; motion files are read from " + joined(readableFormats()));
}

void writeMotion(const Motion& motion, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (ext == "bvh")
        return BvhWriter::writeFile(motion, path);
    if (ext == "glb")
        return GltfExporter::writeFile(motion, path, GltfExporter::Format::Glb);
    if (ext == "gltf")
        return GltfExporter::writeFile(motion, path, GltfExporter::Format::Gltf);
    const std::string why = ext == "fbx" || ext == "dae"
                                ? " (Assimp's " + std::string(ext == "fbx" ? "FBX" : "Collada") +
                                      " export does not read back, so it is not offered)"
                                : std::string();
    throw FormatError(FormatError::Kind::BadInput, path, 0,
                      "cannot write " + describe(ext) + why + "; motion files are written as " +
                          joined(writableFormats()));
}

}  // namespace kinema
