#include "gltfexporter.h"

#include "intern/fileextension.h"

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <set>

namespace kinema {

namespace {

[[noreturn]] void badInput(const std::string& path, const std::string& why)
{
    throw FormatError(FormatError::Kind::BadInput, path, 0, why);
}

std::string uniqueName(std::string name, const std::string& fallback, std::set<std::string>& used)
{
    if (name.empty())
        name = fallback;
    std::string candidate = name;
    for (int k = 2; used.count(candidate); ++k)
        candidate = name + "_" + std::to_string(k);
    used.insert(candidate);
    return candidate;
}

aiVector3D toAi(const Eigen::Vector3d& v)
{
    return aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z()));
}

void setChildren(aiNode* parent, const std::vector<aiNode*>& children)
{
    if (children.empty())
        return;
    parent->mNumChildren = static_cast<unsigned>(children.size());
    parent->mChildren = new aiNode*[children.size()];
    for (size_t i = 0; i < children.size(); ++i) {
        parent->mChildren[i] = children[i];
        children[i]->mParent = parent;
    }
}

void checkFinite(const Motion& motion, const std::string& path)
{
    for (const Joint& joint : motion.skeleton().joints())
        if (!joint.offset.allFinite())
            badInput(path, "joint \"" + joint.name + "\" has a non-finite offset");
    for (const EndSite& site : motion.skeleton().endSites())
        if (!site.offset.allFinite())
            badInput(path, "an end site has a non-finite offset");
    for (const Eigen::Quaterniond& q : motion.rotations())
        if (!q.coeffs().allFinite() || q.norm() < 1e-9)
            badInput(path, "the motion has a non-finite or zero rotation");
    for (const Eigen::Vector3d& t : motion.translations())
        if (!t.allFinite())
            badInput(path, "the motion has a non-finite translation");
}

// The scene Assimp's glTF 2 exporter needs for a node animation: a node tree
// whose root is a static node (glTF forbids animating a node written as a
// matrix, which the exporter does for the root) and one aiAnimation.
std::unique_ptr<aiScene> buildScene(const Motion& motion, const std::string& path)
{
    const Skeleton& skeleton = motion.skeleton();
    if (skeleton.jointCount() == 0)
        badInput(path, "the motion has no joints");
    if (motion.frameCount() == 0)
        badInput(path, "a motion without frames cannot be written as glTF (an animation needs keys)");
    if (!(motion.frameTime() > 0) || !std::isfinite(motion.frameTime()))
        badInput(path, "the frame time must be a positive number");
    checkFinite(motion, path);

    std::set<std::string> used;
    std::vector<std::string> jointNames(skeleton.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j)
        jointNames[j] = uniqueName(skeleton.joint(j).name, "joint" + std::to_string(j), used);
    const std::string rootName = uniqueName("Scene", "Scene", used);

    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode(rootName);
    std::vector<aiNode*> nodes(skeleton.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        nodes[j] = new aiNode(jointNames[j]);
        aiMatrix4x4::Translation(toAi(skeleton.joint(j).offset), nodes[j]->mTransformation);
    }
    std::vector<std::vector<aiNode*>> children(skeleton.jointCount());
    std::vector<aiNode*> roots;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int parent = skeleton.joint(j).parent;
        (parent < 0 ? roots : children[parent]).push_back(nodes[j]);
    }
    for (const EndSite& site : skeleton.endSites()) {
        if (site.parent < 0 || site.parent >= skeleton.jointCount())
            continue;
        auto* end = new aiNode(uniqueName(jointNames[site.parent] + "_end", "end", used));
        aiMatrix4x4::Translation(toAi(site.offset), end->mTransformation);
        children[site.parent].push_back(end);
    }
    setChildren(scene->mRootNode, roots);
    for (int j = 0; j < skeleton.jointCount(); ++j)
        setChildren(nodes[j], children[j]);

    const int frames = motion.frameCount();
    auto* animation = new aiAnimation;
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { animation };
    animation->mName = aiString("motion");
    // Ticks are seconds: the exporter divides key times by this to get glTF's seconds.
    animation->mTicksPerSecond = 1.0;
    animation->mDuration = (frames - 1) * motion.frameTime();
    animation->mNumChannels = static_cast<unsigned>(skeleton.jointCount());
    animation->mChannels = new aiNodeAnim*[skeleton.jointCount()];
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        auto* channel = new aiNodeAnim;
        animation->mChannels[j] = channel;
        channel->mNodeName = aiString(jointNames[j]);
        channel->mNumRotationKeys = static_cast<unsigned>(frames);
        channel->mRotationKeys = new aiQuatKey[frames];
        for (int f = 0; f < frames; ++f) {
            const Eigen::Quaterniond q = motion.rotation(f, j).normalized();
            channel->mRotationKeys[f].mTime = f * motion.frameTime();
            channel->mRotationKeys[f].mValue = aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()),
                                                            static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z()));
        }
        // Untranslated joints still get one key: the exporter drops a node
        // translation it mistakes for a unit scale, a key is always written.
        const bool translated = skeleton.joint(j).translationSlot >= 0;
        const int positionKeys = translated ? frames : 1;
        channel->mNumPositionKeys = static_cast<unsigned>(positionKeys);
        channel->mPositionKeys = new aiVectorKey[positionKeys];
        for (int f = 0; f < positionKeys; ++f) {
            channel->mPositionKeys[f].mTime = f * motion.frameTime();
            channel->mPositionKeys[f].mValue = toAi(motion.localTranslation(f, j));
        }
    }
    return scene;
}

using kinema::intern::lowerExtension;

} // namespace

void GltfExporter::writeFile(const Motion& motion, const std::string& path, Format format)
{
    const std::unique_ptr<aiScene> scene = buildScene(motion, path);
    Assimp::Exporter exporter;
    if (exporter.Export(scene.get(), format == Format::Glb ? "glb2" : "gltf2", path) != aiReturn_SUCCESS)
        throw FormatError(FormatError::Kind::Io, path, 0,
                          std::string("cannot write the file: ") + exporter.GetErrorString());
}

void GltfExporter::writeFile(const Motion& motion, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (ext == "glb")
        writeFile(motion, path, Format::Glb);
    else if (ext == "gltf")
        writeFile(motion, path, Format::Gltf);
    else
        badInput(path, "the glTF exporter writes .glb or .gltf files, not \"" + ext + "\"");
}

std::vector<std::uint8_t> GltfExporter::toGlb(const Motion& motion)
{
    const std::unique_ptr<aiScene> scene = buildScene(motion, "<memory>");
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "glb2");
    if (!blob || !blob->data)
        throw FormatError(FormatError::Kind::Io, "<memory>", 0,
                          std::string("cannot export the motion: ") + exporter.GetErrorString());
    const auto* bytes = static_cast<const std::uint8_t*>(blob->data);
    return {bytes, bytes + blob->size};
}

} // namespace kinema
