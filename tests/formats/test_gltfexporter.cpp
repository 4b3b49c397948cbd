#include <formats/assimpimporter.h>
#include <formats/bvhreader.h>
#include <formats/bvhwriter.h>
#include <formats/gltfexporter.h>
#include <motion/forwardkinematics.h>
#include <motion/jointroles.h>

#include "testdata.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <map>

using namespace kinema;

namespace {

// Long clips are cut to keep the test fast under the sanitizers; the cut keeps
// thousands of frames of real motion.
constexpr int kMaxFrames = 1500;

Motion clip(const char* file)
{
    Motion motion = test::loadClip(file);
    return motion.frameCount() > kMaxFrames ? motion.slice(0, kMaxFrames) : motion;
}

// Largest world distance of any joint or end site over all frames, joints
// matched by index (the skeletons must have the same layout).
double maxWorldError(const Motion& a, const Motion& b)
{
    const auto pa = forwardKinematicsAll(a);
    const auto pb = forwardKinematicsAll(b);
    double worst = 0.0;
    for (size_t i = 0; i < pa.size() && i < pb.size(); ++i)
        worst = std::max(worst, (pa[i] - pb[i]).norm());
    return worst;
}

// The extent of the animated figure: the scale the tolerances refer to (the
// iClone rest pose is not upright, so its rest height is a poor yardstick).
double animatedExtent(const Motion& motion)
{
    const auto positions = forwardKinematicsRange(motion, 0, std::min(motion.frameCount(), 50));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    const int points = motion.skeleton().pointCount();
    for (int i = 0; i < points; ++i) {
        lo = lo.cwiseMin(positions[i]);
        hi = hi.cwiseMax(positions[i]);
    }
    return (hi - lo).maxCoeff();
}

void compareLayout(const Motion& original, const Motion& back)
{
    QCOMPARE(back.jointCount(), original.jointCount());
    QCOMPARE(back.skeleton().endSiteCount(), original.skeleton().endSiteCount());
    QCOMPARE(back.frameCount(), original.frameCount());
    QVERIFY2(std::abs(back.frameTime() - original.frameTime()) <= 1e-6 * original.frameTime(),
             qPrintable(QString("frame time %1 vs %2").arg(back.frameTime()).arg(original.frameTime())));
    for (int j = 0; j < original.jointCount(); ++j) {
        QCOMPARE(QString::fromStdString(back.skeleton().joint(j).name),
                 QString::fromStdString(original.skeleton().joint(j).name));
        QCOMPARE(back.skeleton().joint(j).parent, original.skeleton().joint(j).parent);
    }
    for (int e = 0; e < original.skeleton().endSiteCount(); ++e)
        QCOMPARE(back.skeleton().endSites()[e].parent, original.skeleton().endSites()[e].parent);
}

// The JSON chunk of a GLB image.
QJsonObject glbJson(const std::vector<std::uint8_t>& glb)
{
    std::uint32_t length = 0;
    if (glb.size() < 20)
        return {};
    std::memcpy(&length, glb.data() + 12, 4);
    if (20 + std::size_t(length) > glb.size())
        return {};
    return QJsonDocument::fromJson(QByteArray(reinterpret_cast<const char*>(glb.data()) + 20, int(length))).object();
}

int nodeNamed(const QJsonArray& nodes, const QString& name)
{
    for (int i = 0; i < nodes.size(); ++i)
        if (nodes[i].toObject()["name"].toString() == name)
            return i;
    return -1;
}

} // namespace

class TestGltfExporter : public QObject {
    Q_OBJECT

private slots:
    void roundTripGlb_data();
    void roundTripGlb();
    void roundTripGltfFile();
    void skinAndAnimation_data();
    void skinAndAnimation();
    void proxyMeshIsSkinned();
    void wholeLongClip();
    void gltfFileNameNeedsEncoding();
    void keepsHeightAndRoles();
    void uniqueNames();
    void translatedChildJoint();
    void refusesBadMotion_data();
    void refusesBadMotion();
    void reportsIoErrors();
};

void TestGltfExporter::roundTripGlb_data()
{
    QTest::addColumn<QString>("file");
    for (const char* file : test::kAllClips)
        QTest::newRow(file) << QString(file);
}

// BVH -> GLB -> Motion -> BVH: every joint and end site of every frame stays in place.
void TestGltfExporter::roundTripGlb()
{
    QFETCH(QString, file);
    const Motion original = clip(file.toUtf8().constData());
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(original);
    QVERIFY(glb.size() > 12);
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(glb.data()), 4), QByteArray("glTF"));

    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", file.toStdString());
    compareLayout(original, back);
    const double scale = animatedExtent(original);
    const double glbError = maxWorldError(original, back);
    qInfo("%s: %d frames, max world error after GLB %.3g (%.2g of the figure)", qPrintable(file), original.frameCount(),
          glbError, glbError / scale);
    // Within 1e-5 of the skeleton's height, as the BVH reader and writer are.
    QVERIFY2(glbError <= 1e-5 * original.skeleton().height(),
             qPrintable(QString("error %1, height %2").arg(glbError).arg(original.skeleton().height())));

    // The imported motion is a plain BVH skeleton: the root and any other
    // translated joint have position channels, everything else ZYX rotations.
    QVERIFY(back.skeleton().joint(0).translationSlot >= 0);
    for (const Joint& joint : back.skeleton().joints())
        QCOMPARE(joint.rotationOrder, RotationOrder::ZYX);

    const Motion bvh = BvhReader::readText(BvhWriter::toText(back), file.toStdString() + " (written)");
    compareLayout(original, bvh);
    const double bvhError = maxWorldError(original, bvh);
    QVERIFY2(bvhError <= 1e-4 * scale, qPrintable(QString("error %1, figure %2").arg(bvhError).arg(scale)));
}

void TestGltfExporter::roundTripGltfFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Motion original = clip("runleap_cmu_49_04_makehuman.bvh");
    const std::string path = dir.filePath("runleap.gltf").toStdString();
    GltfExporter::writeFile(original, path);
    QVERIFY(QFileInfo::exists(dir.filePath("runleap.gltf")));
    QVERIFY(QFileInfo::exists(dir.filePath("runleap.bin")));
    const Motion back = AssimpImporter::readFile(path);
    compareLayout(original, back);
    QVERIFY(maxWorldError(original, back) <= 1e-5 * original.skeleton().height());
    // Dotted and "__" helper names of the MakeHuman rig survive the trip.
    QVERIFY(back.skeleton().findJoint("eye.l") >= 0);
    QVERIFY(back.skeleton().findJoint("finger2-1.r") >= 0);
}

void TestGltfExporter::skinAndAnimation_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("walk") << "walk_cmu_05_01.bvh";
    QTest::newRow("iClone") << "punch_cmu_02_05_iclone.bvh";
    QTest::newRow("MakeHuman") << "runleap_cmu_49_04_makehuman.bvh";
}

// What other tools build an armature from: one skin over every joint (bind
// matrices of the rest pose) used by a mesh at the root, joint nodes named as
// the joints, and one animation over the whole clip.
void TestGltfExporter::skinAndAnimation()
{
    QFETCH(QString, file);
    const Motion motion = clip(file.toUtf8().constData()).slice(0, 200);
    const Skeleton& skeleton = motion.skeleton();
    const QJsonObject gltf = glbJson(GltfExporter::toGlb(motion));
    const QJsonArray nodes = gltf["nodes"].toArray();
    QCOMPARE(gltf["asset"].toObject()["version"].toString(), QString("2.0"));

    const QJsonArray skins = gltf["skins"].toArray();
    QCOMPARE(skins.size(), 1);
    const QJsonObject skin = skins[0].toObject();
    const QJsonArray joints = skin["joints"].toArray();
    QCOMPARE(joints.size(), skeleton.jointCount());
    std::map<int, int> jointOfNode;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const QJsonObject node = nodes[joints[j].toInt()].toObject();
        QCOMPARE(node["name"].toString(), QString::fromStdString(skeleton.joint(j).name));
        QVERIFY(!node.contains("rotation") && !node.contains("matrix"));
        const QJsonArray t = node["translation"].toArray();
        const Eigen::Vector3d offset = skeleton.joint(j).offset;
        const Eigen::Vector3d written = t.isEmpty() ? Eigen::Vector3d::Zero()
                                                    : Eigen::Vector3d(t[0].toDouble(), t[1].toDouble(), t[2].toDouble());
        QVERIFY((written - offset).norm() <= 1e-12 * (1 + offset.norm()));
        jointOfNode[joints[j].toInt()] = j;
    }
    // The parent of every joint node is its parent joint's node.
    for (int n = 0; n < nodes.size(); ++n)
        for (const QJsonValue child : nodes[n].toObject()["children"].toArray())
            if (jointOfNode.count(child.toInt())) {
                const int parent = skeleton.joint(jointOfNode[child.toInt()]).parent;
                QCOMPARE(parent < 0 ? QString("Armature") : QString::fromStdString(skeleton.joint(parent).name),
                         nodes[n].toObject()["name"].toString());
            }
    QVERIFY(skin.contains("inverseBindMatrices"));
    const QJsonObject ibm = gltf["accessors"].toArray()[skin["inverseBindMatrices"].toInt()].toObject();
    QCOMPARE(ibm["type"].toString(), QString("MAT4"));
    QCOMPARE(ibm["count"].toInt(), skeleton.jointCount());

    // The skinned mesh: at the scene's root, no transform of its own.
    int skinned = -1;
    for (int n = 0; n < nodes.size(); ++n)
        if (nodes[n].toObject().contains("skin"))
            skinned = n;
    QVERIFY(skinned >= 0);
    const QJsonObject meshNode = nodes[skinned].toObject();
    QVERIFY(meshNode.contains("mesh"));
    QVERIFY(!meshNode.contains("translation") && !meshNode.contains("rotation") && !meshNode.contains("scale"));
    const QJsonArray sceneNodes = gltf["scenes"].toArray()[0].toObject()["nodes"].toArray();
    QVERIFY(sceneNodes.contains(skinned));
    QVERIFY(sceneNodes.contains(nodeNamed(nodes, "Armature")));

    const QJsonArray animations = gltf["animations"].toArray();
    QCOMPARE(animations.size(), 1);
    const QJsonObject animation = animations[0].toObject();
    const QJsonArray channels = animation["channels"].toArray();
    const QJsonArray samplers = animation["samplers"].toArray();
    QCOMPARE(channels.size(), skeleton.jointCount() + skeleton.translatedJointCount());
    std::map<QString, int> rotations, translations;
    for (const QJsonValue value : channels) {
        const QJsonObject target = value.toObject()["target"].toObject();
        const QString name = nodes[target["node"].toInt()].toObject()["name"].toString();
        ++(target["path"].toString() == "rotation" ? rotations : translations)[name];
        const QJsonObject sampler = samplers[value.toObject()["sampler"].toInt()].toObject();
        QCOMPARE(sampler["interpolation"].toString(), QString("LINEAR"));
        const QJsonObject input = gltf["accessors"].toArray()[sampler["input"].toInt()].toObject();
        QCOMPARE(input["count"].toInt(), motion.frameCount());
        QCOMPARE(input["min"].toArray()[0].toDouble(), 0.0);
        QCOMPARE(input["max"].toArray()[0].toDouble(),
                 double(static_cast<float>((motion.frameCount() - 1) * motion.frameTime())));
        QCOMPARE(gltf["accessors"].toArray()[sampler["output"].toInt()].toObject()["count"].toInt(), motion.frameCount());
    }
    for (const Joint& joint : skeleton.joints()) {
        const QString name = QString::fromStdString(joint.name);
        QCOMPARE(rotations[name], 1);
        QCOMPARE(translations[name], joint.translationSlot >= 0 ? 1 : 0);
    }
}

// Assimp's view of the proxy: one bone per joint, each bind matrix the
// inverse of the joint's rest transform, every vertex wholly on one bone and
// placed on that joint's bones of the rest pose.
void TestGltfExporter::proxyMeshIsSkinned()
{
    const Motion motion = clip("punch_cmu_02_05_iclone.bvh").slice(0, 20);
    const Skeleton& skeleton = motion.skeleton();
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(motion);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(glb.data(), glb.size(), 0, "glb");
    QVERIFY(scene);
    QCOMPARE(scene->mNumMeshes, 1u);
    const aiMesh* mesh = scene->mMeshes[0];
    QCOMPARE(int(mesh->mNumBones), skeleton.jointCount());
    const std::vector<Eigen::Vector3d> rest = skeleton.restPositions();
    std::vector<float> weight(mesh->mNumVertices, 0.0f);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        const int j = skeleton.findJoint(bone->mName.C_Str());
        QVERIFY2(j >= 0, bone->mName.C_Str());
        const aiMatrix4x4& m = bone->mOffsetMatrix;
        const Eigen::Vector3d t(m.a4, m.b4, m.c4);
        QVERIFY((t + rest[j]).norm() <= 1e-5 * skeleton.height());
        QCOMPARE(m.a1, 1.0f);
        QCOMPARE(m.b2, 1.0f);
        QCOMPARE(m.c3, 1.0f);
        QVERIFY(bone->mNumWeights >= 6);
        // Every vertex lies within the longest bone of its joint.
        double reach = 0.02 * skeleton.height();
        for (int c = 0; c < skeleton.jointCount(); ++c)
            if (skeleton.joint(c).parent == j)
                reach = std::max(reach, skeleton.joint(c).offset.norm());
        for (const EndSite& site : skeleton.endSites())
            if (site.parent == j)
                reach = std::max(reach, site.offset.norm());
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
            const aiVertexWeight& vw = bone->mWeights[w];
            weight[vw.mVertexId] += vw.mWeight;
            const aiVector3D& v = mesh->mVertices[vw.mVertexId];
            QVERIFY((Eigen::Vector3d(v.x, v.y, v.z) - rest[j]).norm() <= reach * 1.001);
        }
    }
    for (float w : weight)
        QCOMPARE(w, 1.0f);
    QCOMPARE(scene->mNumAnimations, 1u);
}

// The whole long clip, not a cut: every frame comes back in place.
void TestGltfExporter::wholeLongClip()
{
    const Motion original = test::loadClip("long_basketball_cmu_06_13.bvh");
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(original);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "long");
    compareLayout(original, back);
    const double error = maxWorldError(original, back);
    const double height = original.skeleton().height();
    qInfo("long clip: %d frames, max world error %.3g (%.2g of the height, %.2g of the figure)", original.frameCount(),
          error, error / height, error / animatedExtent(original));
    QVERIFY2(error <= 1e-5 * height, qPrintable(QString("error %1").arg(error)));
}

// A .gltf's buffer is named after it. Assimp decodes no %-escapes in a URI,
// so characters a URI cannot hold as they are become "_", with a hash of the
// name that keeps "a b.gltf" and "a_b.gltf" in one folder apart.
void TestGltfExporter::gltfFileNameNeedsEncoding()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Motion original = clip("walk_cmu_05_01.bvh").slice(0, 30);
    QStringList uris;
    for (const QString name : {"walk 50% #2.GLTF", "walk_50___2.gltf"}) {
        const QString path = dir.filePath(name);
        GltfExporter::writeFile(original, path.toStdString());
        QFile json(path);
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject buffer =
            QJsonDocument::fromJson(json.readAll()).object()["buffers"].toArray()[0].toObject();
        const QString uri = buffer["uri"].toString();
        QVERIFY2(QRegularExpression("^[A-Za-z0-9._~-]+\\.bin$").match(uri).hasMatch(), qPrintable(uri));
        QVERIFY2(uri.startsWith("walk_50___2"), qPrintable(uri));
        QCOMPARE(qint64(buffer["byteLength"].toDouble()), QFileInfo(dir.filePath(uri)).size());
        uris << uri;
        const Motion back = AssimpImporter::readFile(path.toStdString());
        compareLayout(original, back);
        QVERIFY(maxWorldError(original, back) <= 1e-4 * animatedExtent(original));
    }
    QCOMPARE(uris[1], QString("walk_50___2.bin"));
    QVERIFY(uris[0] != uris[1]);
}

void TestGltfExporter::keepsHeightAndRoles()
{
    const Motion original = clip("walk_cmu_131_01_3dsmax.bvh");
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(original);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "3dsmax");
    QVERIFY(std::abs(back.skeleton().height() - original.skeleton().height()) < 1e-4 * original.skeleton().height());
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QCOMPARE(back.skeleton().roleJoint(role), original.skeleton().roleJoint(role));
    }
    QVERIFY(back.skeleton().hasRole(JointRole::LeftHand));
}

void TestGltfExporter::uniqueNames()
{
    Skeleton skeleton;
    skeleton.addJoint(Joint{"A",
                            -1,
                            {0, 0, 0},
                            {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                             Channel::Yrotation, Channel::Xrotation}});
    skeleton.addJoint(Joint{"A", 0, {0, 1, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}});
    skeleton.addJoint(Joint{"", 1, {0, 1, 0}, {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}});
    skeleton.addEndSite(EndSite{2, {0, 0.5, 0}});
    Motion motion(skeleton, 3, 0.1);
    for (int f = 0; f < 3; ++f) {
        motion.setLocalTranslation(f, 0, Eigen::Vector3d(f, 1, 0));
        motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d::UnitZ()));
    }
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(motion);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "names");
    QCOMPARE(back.jointCount(), 3);
    QCOMPARE(QString::fromStdString(back.skeleton().joint(0).name), QString("A"));
    QCOMPARE(QString::fromStdString(back.skeleton().joint(1).name), QString("A_2"));
    QCOMPARE(QString::fromStdString(back.skeleton().joint(2).name), QString("joint2"));
    QVERIFY(maxWorldError(motion, back) < 1e-5);
}

// A joint below the root with position channels (a prop bone, a stretchy
// spine) comes back translated; joints whose translation never changes do not.
void TestGltfExporter::translatedChildJoint()
{
    const std::vector<Channel> six = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                      Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    const std::vector<Channel> three = {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation};
    // Depth-first order, as every BVH has it and as the import produces it.
    Skeleton skeleton;
    skeleton.addJoint(Joint{"Root", -1, {0, 0, 0}, six});
    skeleton.addJoint(Joint{"Slider", 0, {0, 1, 0}, six});
    skeleton.addJoint(Joint{"Tip", 1, {0, 0.5, 0}, three});
    skeleton.addJoint(Joint{"Still", 0, {0.5, 0, 0}, six}); // position channels that never change
    skeleton.addEndSite(EndSite{2, {0, 0.25, 0}});
    skeleton.addEndSite(EndSite{3, {0.1, 0, 0}});
    Motion motion(skeleton, 20, 1.0 / 60.0);
    for (int f = 0; f < 20; ++f) {
        motion.setLocalTranslation(f, 0, Eigen::Vector3d(0.01 * f, 0, 0));
        motion.setLocalTranslation(f, 1, Eigen::Vector3d(0, 1 + 0.05 * f, 0));
        motion.setLocalTranslation(f, 3, Eigen::Vector3d(0.5, 0, 0));
        motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * f, Eigen::Vector3d::UnitX()));
        motion.rotation(f, 2) = Eigen::Quaterniond(Eigen::AngleAxisd(-0.2 * f, Eigen::Vector3d::UnitY()));
    }
    const std::vector<std::uint8_t> glb = GltfExporter::toGlb(motion);
    const Motion back = AssimpImporter::readData(glb.data(), glb.size(), "glb", "slider");
    compareLayout(motion, back);
    QCOMPARE(back.skeleton().translatedJointCount(), 2);
    QVERIFY(back.skeleton().joint(1).translationSlot >= 0);
    QCOMPARE(back.skeleton().joint(3).translationSlot, -1);
    QVERIFY((back.skeleton().joint(3).offset - Eigen::Vector3d(0.5, 0, 0)).norm() < 1e-6);
    QCOMPARE(back.skeleton().joint(1).channels.size(), size_t(6));
    QVERIFY(maxWorldError(motion, back) < 1e-5);
}

void TestGltfExporter::refusesBadMotion_data()
{
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("message");
    QTest::newRow("no frames") << 0 << "without frames";
    QTest::newRow("no joints") << 1 << "no joints";
    QTest::newRow("NaN rotation") << 2 << "rotation";
    QTest::newRow("infinite translation") << 3 << "translation";
    QTest::newRow("zero frame time") << 4 << "frame time";
}

void TestGltfExporter::refusesBadMotion()
{
    QFETCH(int, defect);
    QFETCH(QString, message);
    Motion motion = clip("walk_cmu_05_01.bvh").slice(0, 10);
    switch (defect) {
    case 0:
        motion = motion.slice(0, 0);
        break;
    case 1:
        motion = Motion(Skeleton{}, 3, 0.1);
        break;
    case 2:
        motion.rotation(4, 7).coeffs().setConstant(NAN);
        break;
    case 3:
        motion.setLocalTranslation(2, 0, Eigen::Vector3d(INFINITY, 0, 0));
        break;
    case 4:
        motion.setFrameTime(0.0);
        break;
    }
    try {
        GltfExporter::toGlb(motion);
        QFAIL("a bad motion was exported");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::BadInput);
        QVERIFY2(QString(error.what()).contains(message), error.what());
    }
}

void TestGltfExporter::reportsIoErrors()
{
    const Motion motion = clip("walk_cmu_05_01.bvh").slice(0, 5);
    try {
        GltfExporter::writeFile(motion, "/nonexistent-kinema-dir/sub/out.glb");
        QFAIL("wrote into a missing directory");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::Io);
        QVERIFY(QString(error.what()).contains("out.glb"));
    }
    try {
        GltfExporter::writeFile(motion, "/tmp/out.fbx");
        QFAIL("wrote an FBX file");
    } catch (const FormatError& error) {
        QCOMPARE(error.kind(), FormatError::Kind::BadInput);
        QVERIFY(QString(error.what()).contains(".glb"));
    }
}

QTEST_APPLESS_MAIN(TestGltfExporter)
#include "test_gltfexporter.moc"
