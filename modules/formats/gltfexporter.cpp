#include "gltfexporter.h"

#include "intern/boneproxy.h"
#include "intern/fileextension.h"
#include "intern/wholefile.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>

namespace kinema {

namespace {

using intern::lowerExtension;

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

void checkMotion(const Motion& motion, const std::string& path)
{
    const Skeleton& skeleton = motion.skeleton();
    if (skeleton.jointCount() == 0)
        badInput(path, "the motion has no joints");
    if (skeleton.jointCount() > std::numeric_limits<std::uint16_t>::max())
        badInput(path, "the skeleton has " + std::to_string(skeleton.jointCount()) +
                           " joints; a glTF skin binds at most 65,535 through 16-bit joint indices");
    if (motion.frameCount() == 0)
        badInput(path, "a motion without frames cannot be written as glTF (an animation needs keys)");
    if (!(motion.frameTime() > 0) || !std::isfinite(motion.frameTime()))
        badInput(path, "the frame time must be a positive number");
    for (const Joint& joint : skeleton.joints())
        if (!joint.offset.allFinite())
            badInput(path, "joint \"" + joint.name + "\" has a non-finite offset");
    for (const EndSite& site : skeleton.endSites())
        if (!site.offset.allFinite())
            badInput(path, "an end site has a non-finite offset");
    for (const Eigen::Quaterniond& q : motion.rotations())
        if (!q.coeffs().allFinite() || q.norm() < 1e-9)
            badInput(path, "the motion has a non-finite or zero rotation");
    for (const Eigen::Vector3d& t : motion.translations())
        if (!t.allFinite())
            badInput(path, "the motion has a non-finite translation");
}

// A scene to write: the model holds everything but buffer 0, its one buffer,
// which the model's buffer views refer to and which stays out of tinygltf so
// that its 25 MB (the long clip) are never copied: tinygltf's GLB writer
// copies a buffer twice and grows a stream around it, 0.4 s of the long
// clip's export.
struct GltfScene {
    tinygltf::Model model;
    std::vector<unsigned char> binary;
};

// Buffer 0, accessor by accessor: each gets a buffer view of its own starting
// on a 4-byte boundary, the alignment glTF asks of every component type used
// here.
class BufferBuilder {
public:
    BufferBuilder(GltfScene& scene, std::size_t expectedBytes) : m_model(scene.model), m_data(scene.binary)
    {
        m_data.reserve(expectedBytes);
    }

    // An accessor of `count` elements of `components` values of T, zero until
    // written through at(); returns its index.
    template <typename T> int reserve(std::size_t count, int components, int componentType, int type, int target)
    {
        const std::size_t offset = (m_data.size() + 3) & ~std::size_t(3);
        const std::size_t bytes = count * components * sizeof(T);
        m_data.resize(offset + bytes);

        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = offset;
        view.byteLength = bytes;
        view.target = target;
        m_model.bufferViews.push_back(std::move(view));

        tinygltf::Accessor accessor;
        accessor.bufferView = static_cast<int>(m_model.bufferViews.size()) - 1;
        accessor.componentType = componentType;
        accessor.count = count;
        accessor.type = type;
        m_model.accessors.push_back(std::move(accessor));
        m_offsets.push_back(offset);
        m_elementBytes.push_back(components * sizeof(T));
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

    // Where element `element` of an accessor goes (valid until the next reserve).
    unsigned char* at(int accessor, std::size_t element)
    {
        return m_data.data() + m_offsets[accessor] + element * m_elementBytes[accessor];
    }

    // An accessor written at once: fill(T* out) writes count * components values.
    template <typename T, typename Fill>
    int add(std::size_t count, int components, int componentType, int type, int target, Fill&& fill)
    {
        const int index = reserve<T>(count, components, componentType, type, target);
        // One scratch block for every accessor: fresh pages cost a fault each.
        m_scratch.resize((count * components * sizeof(T) + sizeof(double) - 1) / sizeof(double));
        T* values = reinterpret_cast<T*>(m_scratch.data());
        fill(values);
        std::memcpy(at(index, 0), values, count * components * sizeof(T));
        if constexpr (std::is_same_v<T, float>)
            if (m_bounded) {
                // The validator compares the bounds with the stored floats exactly.
                tinygltf::Accessor& accessor = m_model.accessors[index];
                accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
                accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
                for (std::size_t i = 0; i < count * components; ++i) {
                    double& lo = accessor.minValues[i % components];
                    double& hi = accessor.maxValues[i % components];
                    lo = std::min(lo, double(values[i]));
                    hi = std::max(hi, double(values[i]));
                }
            }
        m_bounded = false;
        return index;
    }

    // The next accessor carries min and max (glTF requires them on positions
    // and animation inputs).
    BufferBuilder& bounded()
    {
        m_bounded = true;
        return *this;
    }

private:
    tinygltf::Model& m_model;
    std::vector<unsigned char>& m_data;
    std::vector<std::size_t> m_offsets, m_elementBytes; // per accessor
    std::vector<double> m_scratch; // aligned for every component type
    bool m_bounded = false;
};

void setTranslation(tinygltf::Node& node, const Eigen::Vector3d& t)
{
    if (!t.isZero(0.0))
        node.translation = {t.x(), t.y(), t.z()};
}

// Every joint is a node (its rest pose: the offset, no rotation) under an
// "Armature" node that stands for the skeleton as a whole; end sites are leaf
// nodes "<joint>_end". A skin binds the joints with the rest pose's inverse
// bind matrices to a proxy mesh, and one animation keys every frame: rotations
// of all joints, translations of the joints with position channels.
GltfScene buildScene(const Motion& motion, const std::string& path)
{
    checkMotion(motion, path);
    const Skeleton& skeleton = motion.skeleton();
    const int joints = skeleton.jointCount();
    const int frames = motion.frameCount();
    const int translated = skeleton.translatedJointCount();

    const std::size_t animationBytes = std::size_t(frames) * (4 + 16 * std::size_t(joints) + 12 * std::size_t(translated));
    // A GLB's lengths are 32-bit; the binary chunk must fit beside the JSON.
    if (animationBytes > (std::size_t(1) << 32) - (std::size_t(64) << 20))
        badInput(path, "the motion's " + std::to_string(frames) + " frames of " + std::to_string(joints) +
                           " joints exceed the 4 GiB a glTF binary can hold");

    GltfScene out;
    tinygltf::Model& model = out.model;
    model.asset.version = "2.0";
    model.asset.generator = "Kinema";

    std::set<std::string> used;
    std::vector<std::string> names(joints);
    for (int j = 0; j < joints; ++j)
        names[j] = uniqueName(skeleton.joint(j).name, "joint" + std::to_string(j), used);

    // Node indices: 0 the armature, 1 + j the joints, then end sites, then the mesh.
    const auto jointNode = [](int j) { return 1 + j; };
    model.nodes.resize(1 + joints);
    model.nodes[0].name = uniqueName("Armature", "Armature", used);
    std::vector<int> roots;
    for (int j = 0; j < joints; ++j) {
        tinygltf::Node& node = model.nodes[jointNode(j)];
        node.name = names[j];
        setTranslation(node, skeleton.joint(j).offset);
        const int parent = skeleton.joint(j).parent;
        (parent < 0 ? model.nodes[0] : model.nodes[jointNode(parent)]).children.push_back(jointNode(j));
        if (parent < 0)
            roots.push_back(jointNode(j));
    }
    // After the joints, as the importer expects them: a joint's child joints
    // first, its end sites last.
    for (const EndSite& site : skeleton.endSites()) {
        if (site.parent < 0 || site.parent >= joints)
            continue;
        tinygltf::Node end;
        end.name = uniqueName(names[site.parent] + "_end", "end", used);
        setTranslation(end, site.offset);
        model.nodes[jointNode(site.parent)].children.push_back(static_cast<int>(model.nodes.size()));
        model.nodes.push_back(std::move(end));
    }

    const intern::BoneProxy proxy = intern::makeBoneProxy(skeleton);
    BufferBuilder buffer(out, animationBytes + proxy.positions.size() * 36 + proxy.indices.size() * 4 +
                                    std::size_t(joints) * 64 + 64);

    // The skin. The rest pose has no rotations, so a joint's bind matrix is a
    // translation by its rest position and the inverse is the opposite one.
    const std::vector<Eigen::Vector3d> rest = skeleton.restPositions();
    tinygltf::Skin skin;
    skin.name = model.nodes[0].name;
    skin.skeleton = roots.size() == 1 ? roots.front() : 0;
    for (int j = 0; j < joints; ++j)
        skin.joints.push_back(jointNode(j));
    skin.inverseBindMatrices =
        buffer.add<float>(joints, 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0, [&](float* out) {
            for (int j = 0; j < joints; ++j, out += 16) {
                Eigen::Map<Eigen::Matrix4f> m(out); // column-major, as glTF stores matrices
                m.setIdentity();
                m.block<3, 1>(0, 3) = (-rest[j]).cast<float>();
            }
        });
    model.skins.push_back(std::move(skin));

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t vertices = proxy.positions.size();
    primitive.attributes["POSITION"] =
        buffer.bounded().add<float>(vertices, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                    TINYGLTF_TARGET_ARRAY_BUFFER, [&](float* out) {
                                        for (const Eigen::Vector3f& p : proxy.positions)
                                            out = std::copy(p.data(), p.data() + 3, out);
                                    });
    primitive.attributes["JOINTS_0"] =
        buffer.add<std::uint16_t>(vertices, 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                                  TINYGLTF_TARGET_ARRAY_BUFFER, [&](std::uint16_t* out) {
                                      for (std::uint16_t j : proxy.joints) {
                                          *out++ = j;
                                          out = std::fill_n(out, 3, std::uint16_t(0));
                                      }
                                  });
    primitive.attributes["WEIGHTS_0"] = buffer.add<float>(
        vertices, 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, [&](float* out) {
            for (std::size_t v = 0; v < vertices; ++v, out += 4)
                out[0] = 1.0f, out[1] = out[2] = out[3] = 0.0f;
        });
    primitive.indices = buffer.add<std::uint32_t>(
        proxy.indices.size(), 1, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
        [&](std::uint32_t* out) { std::copy(proxy.indices.begin(), proxy.indices.end(), out); });
    tinygltf::Mesh mesh;
    mesh.name = "Bones";
    mesh.primitives.push_back(std::move(primitive));
    model.meshes.push_back(std::move(mesh));
    // Skinned meshes sit at the root without a transform of their own: glTF
    // ignores it, and the validator warns of both.
    tinygltf::Node meshNode;
    meshNode.name = uniqueName("Bones", "Bones", used);
    meshNode.mesh = 0;
    meshNode.skin = 0;
    const int meshNodeIndex = static_cast<int>(model.nodes.size());
    model.nodes.push_back(std::move(meshNode));

    tinygltf::Scene root;
    root.nodes = {0, meshNodeIndex};
    model.scenes.push_back(std::move(root));
    model.defaultScene = 0;

    // The animation: one shared input of frame times, sampled linearly.
    tinygltf::Animation animation;
    animation.name = "motion";
    const double dt = motion.frameTime();
    const int times = buffer.bounded().add<float>(frames, 1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0,
                                                  [&](float* out) {
                                                      for (int f = 0; f < frames; ++f)
                                                          out[f] = static_cast<float>(f * dt);
                                                  });
    auto channel = [&](int j, const char* property, int output) {
        tinygltf::AnimationSampler sampler;
        sampler.input = times;
        sampler.output = output;
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(std::move(sampler));
        tinygltf::AnimationChannel target;
        target.sampler = static_cast<int>(animation.samplers.size()) - 1;
        target.target_node = jointNode(j);
        target.target_path = property;
        animation.channels.push_back(std::move(target));
    };
    std::vector<int> rotations(joints), translations(joints, -1);
    for (int j = 0; j < joints; ++j) {
        rotations[j] = buffer.reserve<float>(frames, 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 0);
        channel(j, "rotation", rotations[j]);
        if (skeleton.joint(j).translationSlot < 0)
            continue;
        translations[j] = buffer.reserve<float>(frames, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 0);
        channel(j, "translation", translations[j]);
    }
    // In the motion's order, frame after frame: joint after joint would read
    // its tens of megabytes once per joint, a cache miss a key.
    std::vector<Eigen::Quaterniond> previous(joints, Eigen::Quaterniond::Identity());
    for (int f = 0; f < frames; ++f)
        for (int j = 0; j < joints; ++j) {
            Eigen::Quaterniond q = motion.rotation(f, j).normalized();
            // Keys on one hemisphere: a player that slerps between keys
            // without taking the short way round still does.
            if (q.dot(previous[j]) < 0)
                q.coeffs() = -q.coeffs();
            previous[j] = q;
            const Eigen::Vector4f xyzw = q.coeffs().cast<float>(); // glTF's order too
            std::memcpy(buffer.at(rotations[j], f), xyzw.data(), sizeof(float) * 4);
            if (translations[j] >= 0) {
                const Eigen::Vector3f t = motion.localTranslation(f, j).cast<float>();
                std::memcpy(buffer.at(translations[j], f), t.data(), sizeof(float) * 3);
            }
        }
    model.animations.push_back(std::move(animation));
    return out;
}

// The scene's JSON: tinygltf's, with buffer 0 added (a uri for .gltf, none
// for the GLB's binary chunk).
std::string sceneJson(const GltfScene& scene, const std::string& path, const std::string& bufferUri)
{
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&scene.model, out, false, false))
        throw FormatError(FormatError::Kind::Io, path, 0, "tinygltf could not serialise the scene");
    nlohmann::json json = nlohmann::json::parse(out.str());
    nlohmann::json buffer = {{"byteLength", scene.binary.size()}};
    if (!bufferUri.empty())
        buffer["uri"] = bufferUri;
    json["buffers"] = nlohmann::json::array({std::move(buffer)});
    return bufferUri.empty() ? json.dump() : json.dump(2) + "\n";
}

// A GLB's 12-byte header and the chunk headers, little-endian as the format
// and every target of this build are; each chunk is padded to 4 bytes (JSON
// with spaces, binary with zeros).
struct GlbLayout {
    std::uint32_t header[5];
    std::uint32_t binaryHeader[2];
    std::size_t jsonPadding, binaryPadding;
};

GlbLayout glbLayout(const std::string& json, std::size_t binary)
{
    GlbLayout layout{};
    layout.jsonPadding = (4 - json.size() % 4) % 4;
    layout.binaryPadding = (4 - binary % 4) % 4;
    const std::size_t jsonChunk = json.size() + layout.jsonPadding, binaryChunk = binary + layout.binaryPadding;
    const std::size_t total = 12 + 8 + jsonChunk + 8 + binaryChunk;
    layout.header[0] = 0x46546C67; // "glTF"
    layout.header[1] = 2;
    layout.header[2] = static_cast<std::uint32_t>(total);
    layout.header[3] = static_cast<std::uint32_t>(jsonChunk);
    layout.header[4] = 0x4E4F534A; // "JSON"
    layout.binaryHeader[0] = static_cast<std::uint32_t>(binaryChunk);
    layout.binaryHeader[1] = 0x004E4942; // "BIN"
    return layout;
}

constexpr char kSpaces[4] = {' ', ' ', ' ', ' '};
constexpr char kZeros[4] = {0, 0, 0, 0};

// The GLB in file order.
std::vector<intern::FilePiece> glbPieces(const GlbLayout& glb, const std::string& json,
                                         const std::vector<unsigned char>& binary)
{
    return {{glb.header, sizeof glb.header},      {json.data(), json.size()},     {kSpaces, glb.jsonPadding},
            {glb.binaryHeader, sizeof glb.binaryHeader}, {binary.data(), binary.size()}, {kZeros, glb.binaryPadding}};
}

// The buffer file of x.gltf: x.bin when x is made of the characters a URI
// holds as they are (RFC 3986's unreserved set), as Assimp, which decodes no
// %-escapes, needs; otherwise those characters become "_" and a hash of the
// name keeps two such names apart.
std::string bufferFileName(const std::string& stem)
{
    std::string name;
    std::uint32_t hash = 2166136261u; // FNV-1a
    for (unsigned char c : stem) {
        hash = (hash ^ c) * 16777619u;
        const bool plain = std::isalnum(c) && c < 0x80;
        name += plain || c == '-' || c == '.' || c == '_' || c == '~' ? static_cast<char>(c) : '_';
    }
    if (name != stem || name.empty()) {
        static const char hex[] = "0123456789abcdef";
        name += '-';
        for (int shift = 28; shift >= 0; shift -= 4)
            name += hex[(hash >> shift) & 15];
    }
    return name + ".bin";
}

// x.gltf with its buffer beside it. tinygltf's own file writer is not used:
// it ignores failed writes.
void writeGltf(const GltfScene& scene, const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    const std::string directory = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    const std::string file = path.substr(directory.size());
    const std::string binName = bufferFileName(file.substr(0, file.find_last_of('.')));
    intern::writeWholeFile(directory + binName, {{scene.binary.data(), scene.binary.size()}});
    const std::string json = sceneJson(scene, path, binName);
    intern::writeWholeFile(path, {{json.data(), json.size()}});
}

} // namespace

void GltfExporter::writeFile(const Motion& motion, const std::string& path, Format format)
{
    const GltfScene scene = buildScene(motion, path);
    if (format == Format::Gltf)
        return writeGltf(scene, path);
    const std::string json = sceneJson(scene, path, {});
    intern::writeWholeFile(path, glbPieces(glbLayout(json, scene.binary.size()), json, scene.binary));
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
    const GltfScene scene = buildScene(motion, "<memory>");
    const std::string json = sceneJson(scene, "<memory>", {});
    const GlbLayout glb = glbLayout(json, scene.binary.size());
    std::vector<std::uint8_t> bytes;
    bytes.reserve(glb.header[2]);
    for (const intern::FilePiece& piece : glbPieces(glb, json, scene.binary))
        bytes.insert(bytes.end(), static_cast<const std::uint8_t*>(piece.data),
                     static_cast<const std::uint8_t*>(piece.data) + piece.size);
    return bytes;
}

} // namespace kinema
