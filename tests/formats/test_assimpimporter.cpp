#include <formats/assimpimporter.h>
#include <formats/bvhreader.h>
#include <motion/forwardkinematics.h>

#include "testdata.h"

#include <assimp/scene.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <memory>

using namespace kinema;

namespace {

// Builds small aiScenes by hand for the cases no file at hand exercises.
class SceneBuilder {
public:
    SceneBuilder() { m_scene->mRootNode = new aiNode("Root"); }

    aiNode* root() const { return m_scene->mRootNode; }

    aiNode* add(const char* name, aiNode* parent, const aiVector3D& t = {}, const aiQuaternion& r = aiQuaternion(),
                const aiVector3D& s = aiVector3D(1, 1, 1))
    {
        auto* node = new aiNode(name);
        node->mTransformation = aiMatrix4x4(s, r, t);
        node->mParent = parent;
        m_children[parent].push_back(node);
        return node;
    }

    aiNodeAnim* channel(const char* node)
    {
        auto* c = new aiNodeAnim;
        c->mNodeName = aiString(node);
        m_channels.push_back(c);
        return c;
    }

    static void rotationKeys(aiNodeAnim* c, const std::vector<std::pair<double, aiQuaternion>>& keys)
    {
        c->mNumRotationKeys = static_cast<unsigned>(keys.size());
        c->mRotationKeys = new aiQuatKey[keys.size()];
        for (size_t i = 0; i < keys.size(); ++i)
            c->mRotationKeys[i] = aiQuatKey(keys[i].first, keys[i].second);
    }

    static void positionKeys(aiNodeAnim* c, const std::vector<std::pair<double, aiVector3D>>& keys)
    {
        c->mNumPositionKeys = static_cast<unsigned>(keys.size());
        c->mPositionKeys = new aiVectorKey[keys.size()];
        for (size_t i = 0; i < keys.size(); ++i)
            c->mPositionKeys[i] = aiVectorKey(keys[i].first, keys[i].second);
    }

    const aiScene& finish(double ticksPerSecond = 10.0, bool withAnimation = true)
    {
        for (auto& [parent, children] : m_children) {
            parent->mNumChildren = static_cast<unsigned>(children.size());
            parent->mChildren = new aiNode*[children.size()];
            std::copy(children.begin(), children.end(), parent->mChildren);
        }
        m_children.clear();
        if (withAnimation) {
            auto* animation = new aiAnimation;
            animation->mTicksPerSecond = ticksPerSecond;
            animation->mNumChannels = static_cast<unsigned>(m_channels.size());
            animation->mChannels = new aiNodeAnim*[m_channels.size()];
            std::copy(m_channels.begin(), m_channels.end(), animation->mChannels);
            m_scene->mNumAnimations = 1;
            m_scene->mAnimations = new aiAnimation* [1] { animation };
        } else {
            for (aiNodeAnim* c : m_channels)
                delete c;
        }
        m_channels.clear();
        return *m_scene;
    }

    aiScene& scene() { return *m_scene; }

private:
    std::unique_ptr<aiScene> m_scene = std::make_unique<aiScene>();
    std::map<aiNode*, std::vector<aiNode*>> m_children;
    std::vector<aiNodeAnim*> m_channels;
};

aiQuaternion aiRotation(double degrees, const aiVector3D& axis)
{
    return aiQuaternion(axis, static_cast<ai_real>(degrees * M_PI / 180.0));
}

// World position of a node as Assimp composes it, with the given local
// transforms replacing the static ones.
aiVector3D assimpWorld(const aiNode* node, const std::map<const aiNode*, aiMatrix4x4>& animated)
{
    aiMatrix4x4 m;
    for (const aiNode* n = node; n; n = n->mParent) {
        const auto it = animated.find(n);
        m = (it != animated.end() ? it->second : n->mTransformation) * m;
    }
    return aiVector3D(m.a4, m.b4, m.c4);
}

Eigen::Vector3d toEigen(const aiVector3D& v)
{
    return {v.x, v.y, v.z};
}

template <typename F> void expectError(F&& call, FormatError::Kind kind, const char* fragment)
{
    try {
        call();
        QFAIL("no FormatError");
    } catch (const FormatError& error) {
        qInfo("%s", error.what());
        QCOMPARE(error.kind(), kind);
        QVERIFY2(QString(error.what()).contains(fragment), error.what());
    }
}

// Best similarity (scale, rotation, translation) taking `from` onto `to`, and
// the largest residual after it.
struct Fit {
    double scale = 1.0;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    double residual = 0.0;
};

Fit fitSimilarity(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to)
{
    Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
    for (size_t i = 0; i < from.size(); ++i) {
        a.col(static_cast<Eigen::Index>(i)) = from[i];
        b.col(static_cast<Eigen::Index>(i)) = to[i];
    }
    const Eigen::Matrix4d t = Eigen::umeyama(a, b, true);
    Fit fit;
    const Eigen::Matrix3d sr = t.topLeftCorner<3, 3>();
    fit.scale = std::cbrt(sr.determinant());
    fit.rotation = sr / fit.scale;
    for (size_t i = 0; i < from.size(); ++i)
        fit.residual = std::max(fit.residual, (sr * from[i] + t.topRightCorner<3, 1>() - to[i]).norm());
    return fit;
}

const char* const kFixtures = "interchange/walk_cmu_05_01_100_blender";

} // namespace

class TestAssimpImporter : public QObject {
    Q_OBJECT

private slots:
    void blenderFixtures_data();
    void blenderFixtures();
    void missingFile();
    void garbage_data();
    void garbage();
    void refusesBadScenes_data();
    void refusesBadScenes();
    void foldsPivotHelpersAndNulls();
    void interpolatesUnevenKeys();
    void unknownTickRate();
    void skipsCamerasAndKeepsMeshBones();
};

void TestAssimpImporter::blenderFixtures_data()
{
    QTest::addColumn<QString>("extension");
    QTest::addColumn<int>("endSites");
    QTest::addColumn<double>("unitScale"); // file units per BVH unit
    // Blender writes FBX in centimetres with its metre-sized scene unit, so
    // the armature carries a 100x scale; glTF and Collada keep the units.
    // Every exporter undoes the Y-up -> Z-up turn of the BVH import, so the
    // figure comes back Y-up with its original heading (identity rotation).
    // Blender's FBX exporter adds leaf bones ("LeftToeBase_end") for the 7
    // End Sites; its glTF and Collada exporters write none.
    QTest::newRow("fbx") << "fbx" << 7 << 100.0;
    QTest::newRow("dae") << "dae" << 0 << 1.0;
    QTest::newRow("glb") << "glb" << 0 << 1.0;
}

// The Blender-made fixtures (see tests/data/interchange/README.md) against the
// BVH excerpt they were made from.
void TestAssimpImporter::blenderFixtures()
{
    QFETCH(QString, extension);
    QFETCH(int, endSites);
    QFETCH(double, unitScale);
    const std::string path = test::dataPath(kFixtures) + "." + extension.toStdString();
    const Motion imported = AssimpImporter::readFile(path);
    const Motion bvh = test::loadClip("walk_cmu_05_01.bvh").slice(0, 100);

    QCOMPARE(imported.jointCount(), 31);
    QCOMPARE(imported.skeleton().endSiteCount(), endSites);
    QCOMPARE(imported.frameCount(), 100);
    QVERIFY2(std::abs(imported.frameTime() - bvh.frameTime()) < 1e-4 * bvh.frameTime(),
             qPrintable(QString::number(imported.frameTime(), 'g', 10)));
    QCOMPARE(QString::fromStdString(imported.skeleton().joint(0).name), QString("Hips"));
    QVERIFY(imported.skeleton().joint(0).translationSlot >= 0);
    QVERIFY(imported.skeleton().hasRole(JointRole::LeftFoot));
    QCOMPARE(imported.skeleton().roleJoint(JointRole::Head), imported.skeleton().findJoint("Head"));

    std::vector<int> match(imported.jointCount());
    for (int j = 0; j < imported.jointCount(); ++j) {
        match[j] = bvh.skeleton().findJoint(imported.skeleton().joint(j).name);
        QVERIFY2(match[j] >= 0, imported.skeleton().joint(j).name.c_str());
        const int parent = imported.skeleton().joint(j).parent;
        QCOMPARE(bvh.skeleton().joint(match[j]).parent, parent < 0 ? -1 : match[parent]);
    }

    std::vector<Eigen::Vector3d> from, to;
    const auto pi = forwardKinematicsAll(imported);
    const auto pb = forwardKinematicsAll(bvh);
    const int ni = imported.skeleton().pointCount(), nb = bvh.skeleton().pointCount();
    for (int f = 0; f < 100; ++f)
        for (int j = 0; j < imported.jointCount(); ++j) {
            from.push_back(pi[f * ni + j]);
            to.push_back(pb[f * nb + match[j]]);
        }
    const Fit fit = fitSimilarity(from, to);
    const double height = bvh.skeleton().height();
    qInfo("%s: scale %.6g, rotation off identity %.3g, residual %.3g (%.2g of the height)", qPrintable(extension),
          1.0 / fit.scale, (fit.rotation - Eigen::Matrix3d::Identity()).norm(), fit.residual, fit.residual / height);
    QVERIFY(std::abs(1.0 / fit.scale - unitScale) < 1e-3 * unitScale);
    QVERIFY((fit.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-3);
    QVERIFY2(fit.residual < 1e-3 * height, qPrintable(QString::number(fit.residual)));

    // Not a static pose: the hips travel about half a metre in these 100 frames.
    const Eigen::Vector3d travel = imported.rootTranslation(99) - imported.rootTranslation(1);
    QVERIFY(travel.norm() / unitScale > 0.2 * height);
}

void TestAssimpImporter::missingFile()
{
    const std::string path = test::dataPath("interchange/no-such-file.glb");
    expectError([&] { AssimpImporter::readFile(path); }, FormatError::Kind::Io, "no-such-file.glb");
}

void TestAssimpImporter::garbage_data()
{
    QTest::addColumn<QString>("extension");
    QTest::addColumn<QByteArray>("bytes");
    static const char random[] = "\x13\x37garbage\xff\xfe\x00\x01 not a scene";
    static const char header[] = "glTF\x02\x00\x00\x00";
    QTest::newRow("random glb") << "glb" << QByteArray(random, sizeof random - 1);
    QTest::newRow("truncated glb header") << "glb" << QByteArray(header, sizeof header - 1);
    QTest::newRow("json that is not glTF") << "gltf" << QByteArray("{\"hello\": [1, 2, 3]}");
    QTest::newRow("empty fbx") << "fbx" << QByteArray();
    QTest::newRow("text as dae") << "dae" << QByteArray("<COLLADA><broken");
    QTest::newRow("nodes without animation")
        << "gltf" << QByteArray(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                          "nodes": [{"name": "Hips", "children": [1]}, {"name": "Spine", "translation": [0, 1, 0]}]})");
}

void TestAssimpImporter::garbage()
{
    QFETCH(QString, extension);
    QFETCH(QByteArray, bytes);
    QTemporaryDir dir;
    const QString path = dir.filePath("bad." + extension);
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(bytes);
    file.close();
    expectError([&] { AssimpImporter::readFile(path.toStdString()); }, FormatError::Kind::BadInput, "bad.");
}

void TestAssimpImporter::refusesBadScenes_data()
{
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("message");
    QTest::newRow("no animation") << 0 << "no animation";
    QTest::newRow("channels without keys") << 1 << "no keys";
    QTest::newRow("NaN rotation key") << 2 << "not a finite number";
    QTest::newRow("infinite key time") << 3 << "not a finite number";
    QTest::newRow("NaN node transform") << 4 << "not finite";
    QTest::newRow("lying key time") << 5 << "refusing";
    QTest::newRow("channel for a missing node") << 6 << "does not have (\"Elsewhere\")";
    QTest::newRow("zero quaternion") << 7 << "zero quaternion";
}

void TestAssimpImporter::refusesBadScenes()
{
    QFETCH(int, defect);
    QFETCH(QString, message);
    SceneBuilder b;
    aiNode* hips = b.add("Hips", b.root(), aiVector3D(0, 1, 0));
    aiNode* spine = b.add("Spine", hips, aiVector3D(0, 0.5, 0));
    const aiQuaternion q = aiRotation(10, aiVector3D(0, 0, 1));
    aiNodeAnim* c = b.channel(defect == 6 ? "Elsewhere" : "Hips");
    if (defect != 1)
        SceneBuilder::rotationKeys(c, {{0, aiQuaternion()}, {1, q}, {2, aiQuaternion()}});
    if (defect == 2)
        c->mRotationKeys[1].mValue.x = NAN;
    if (defect == 3)
        c->mRotationKeys[2].mTime = INFINITY;
    if (defect == 4)
        spine->mTransformation.b4 = NAN;
    if (defect == 5)
        c->mRotationKeys[2].mTime = 1e9; // 1e8 s at 10 ticks per second, after two keys 0.1 s apart
    if (defect == 7)
        c->mRotationKeys[1].mValue = aiQuaternion(0, 0, 0, 0);
    const aiScene& scene = b.finish(10.0, defect != 0);
    expectError([&] { AssimpImporter::fromScene(scene, "hand-made", {}); }, FormatError::Kind::BadInput,
                message.toUtf8().constData());
}

// FBX pivot helpers fold into their joint, an FBX Null above the root folds
// into the root, rest rotations are baked: the world positions stay Assimp's.
void TestAssimpImporter::foldsPivotHelpersAndNulls()
{
    SceneBuilder b;
    aiNode* armature = b.add("Armature", b.root(), aiVector3D(0, 0, 0), aiRotation(-90, aiVector3D(1, 0, 0)),
                             aiVector3D(100, 100, 100));
    armature->mMetaData = aiMetadata::Alloc(1);
    armature->mMetaData->Set(0, "IsNull", true);
    aiNode* translation = b.add("Hips_$AssimpFbx$_Translation", armature, aiVector3D(0, 0, 1));
    aiNode* preRotation = b.add("Hips_$AssimpFbx$_PreRotation", translation, {}, aiRotation(90, aiVector3D(1, 0, 0)));
    aiNode* hips = b.add("Hips", preRotation);
    aiNode* spine = b.add("Spine", hips, aiVector3D(0, 0.3f, 0), aiRotation(30, aiVector3D(0, 0, 1)));
    aiNode* head = b.add("Head", spine, aiVector3D(0.1f, 0.4f, 0));
    aiNode* leaf = b.add("Head_end", head, aiVector3D(0, 0.2f, 0));
    b.add("Body", b.root()); // a sibling outside the skeleton

    std::vector<std::pair<double, aiVector3D>> moves;
    std::vector<std::pair<double, aiQuaternion>> turns, bends;
    for (int k = 0; k < 6; ++k) {
        moves.emplace_back(k, aiVector3D(0.1f * k, 0, 1));
        turns.emplace_back(k, aiRotation(7.0 * k, aiVector3D(0, 1, 0)));
        bends.emplace_back(k, aiRotation(30 + 5.0 * k, aiVector3D(0, 0, 1)));
    }
    // Blender keys its armature object with constant values.
    aiNodeAnim* still = b.channel("Armature");
    SceneBuilder::rotationKeys(still,
                               {{0, aiRotation(-90, aiVector3D(1, 0, 0))}, {5, aiRotation(-90, aiVector3D(1, 0, 0))}});
    still->mNumScalingKeys = 1;
    still->mScalingKeys = new aiVectorKey[1]{aiVectorKey(0, aiVector3D(100, 100, 100))};
    SceneBuilder::positionKeys(b.channel("Hips_$AssimpFbx$_Translation"), moves);
    SceneBuilder::rotationKeys(b.channel("Hips"), turns);
    SceneBuilder::rotationKeys(b.channel("Spine"), bends);
    SceneBuilder::rotationKeys(b.channel("Head"), {{0, aiQuaternion()}, {5, aiQuaternion()}});
    const aiScene& scene = b.finish(25.0);

    const Motion motion = AssimpImporter::fromScene(scene, "pivots", {});
    QCOMPARE(motion.jointCount(), 3);
    QCOMPARE(QString::fromStdString(motion.skeleton().joint(0).name), QString("Hips"));
    QCOMPARE(QString::fromStdString(motion.skeleton().joint(2).name), QString("Head"));
    QCOMPARE(motion.skeleton().endSiteCount(), 1);
    QCOMPARE(motion.frameCount(), 6);
    QCOMPARE(motion.frameTime(), 1.0 / 25.0);
    QVERIFY(motion.skeleton().joint(1).translationSlot < 0);
    QVERIFY(motion.skeleton().joint(2).translationSlot < 0);

    const std::vector<const aiNode*> points = {hips, spine, head, leaf};
    for (int f = 0; f < 6; ++f) {
        std::map<const aiNode*, aiMatrix4x4> animated;
        animated[translation] = aiMatrix4x4(aiVector3D(1, 1, 1), aiQuaternion(), moves[f].second);
        animated[hips] = aiMatrix4x4(aiVector3D(1, 1, 1), turns[f].second, aiVector3D());
        animated[spine] = aiMatrix4x4(aiVector3D(1, 1, 1), bends[f].second, aiVector3D(0, 0.3f, 0));
        const auto positions = forwardKinematics(motion, f);
        for (size_t p = 0; p < points.size(); ++p) {
            const Eigen::Vector3d expected = toEigen(assimpWorld(points[p], animated));
            QVERIFY2(
                (positions[p] - expected).norm() < 1e-4,
                qPrintable(QString("frame %1 point %2: %3 away").arg(f).arg(p).arg((positions[p] - expected).norm())));
        }
    }
}

// Channels keyed at different times are sampled on the finest key grid, with
// slerp between a sparse channel's keys.
void TestAssimpImporter::interpolatesUnevenKeys()
{
    SceneBuilder b;
    aiNode* hips = b.add("Hips", b.root());
    b.add("Spine", hips, aiVector3D(0, 1, 0));
    std::vector<std::pair<double, aiQuaternion>> dense;
    for (int k = 0; k <= 4; ++k)
        dense.emplace_back(k * 2.0, aiRotation(5.0 * k, aiVector3D(1, 0, 0)));
    SceneBuilder::rotationKeys(b.channel("Hips"), dense);
    SceneBuilder::rotationKeys(b.channel("Spine"), {{0.0, aiQuaternion()}, {8.0, aiRotation(80, aiVector3D(0, 0, 1))}});
    const Motion motion = AssimpImporter::fromScene(b.finish(20.0), "uneven", {});
    QCOMPARE(motion.frameCount(), 5);
    QVERIFY(std::abs(motion.frameTime() - 0.1) < 1e-12);
    for (int f = 0; f < 5; ++f) {
        const Eigen::AngleAxisd spine(motion.rotation(f, 1));
        QVERIFY2(std::abs(spine.angle() - 20.0 * f * M_PI / 180.0) < 1e-6, // float keys
                 qPrintable(QString("frame %1: %2").arg(f).arg(spine.angle())));
        const Eigen::AngleAxisd hipsTurn(motion.rotation(f, 0));
        QVERIFY(std::abs(hipsTurn.angle() - 5.0 * f * M_PI / 180.0) < 1e-6);
    }
}

void TestAssimpImporter::unknownTickRate()
{
    SceneBuilder b;
    aiNode* hips = b.add("Hips", b.root());
    b.add("Hips_end", hips, aiVector3D(0, 1, 0));
    SceneBuilder::rotationKeys(b.channel("Hips"),
                               {{0, aiQuaternion()}, {1, aiRotation(10, aiVector3D(0, 1, 0))}, {2, aiQuaternion()}});
    const aiScene& scene = b.finish(0.0);
    QCOMPARE(AssimpImporter::fromScene(scene, "no rate", {}).frameTime(), 1.0 / 30.0);
    AssimpImporter::Options options;
    options.defaultFrameRate = 24.0;
    const Motion motion = AssimpImporter::fromScene(scene, "no rate", options);
    QCOMPARE(motion.frameTime(), 1.0 / 24.0);
    QCOMPARE(motion.frameCount(), 3);
    QCOMPARE(motion.skeleton().endSiteCount(), 1);
}

void TestAssimpImporter::skipsCamerasAndKeepsMeshBones()
{
    SceneBuilder b;
    aiNode* hips = b.add("Hips", b.root());
    aiNode* thigh = b.add("Thigh", hips, aiVector3D(0.2f, 0, 0));
    b.add("Knee", thigh, aiVector3D(0, -0.5f, 0));
    b.add("Camera", b.root(), aiVector3D(0, 1, 5));
    aiScene& scene = b.scene();
    scene.mNumCameras = 1;
    scene.mCameras = new aiCamera* [1] { new aiCamera };
    scene.mCameras[0]->mName = aiString("Camera");
    // A skinned mesh whose bones name the knee, which no channel animates.
    auto* mesh = new aiMesh;
    mesh->mNumBones = 2;
    mesh->mBones = new aiBone* [2] { new aiBone, new aiBone };
    mesh->mBones[0]->mName = aiString("Thigh");
    mesh->mBones[1]->mName = aiString("Knee");
    scene.mNumMeshes = 1;
    scene.mMeshes = new aiMesh* [1] { mesh };
    SceneBuilder::rotationKeys(b.channel("Hips"), {{0, aiQuaternion()}, {1, aiRotation(10, aiVector3D(0, 1, 0))}});
    SceneBuilder::positionKeys(b.channel("Camera"), {{0, aiVector3D(0, 1, 5)}, {1, aiVector3D(0, 1, 6)}});
    const Motion motion = AssimpImporter::fromScene(b.finish(10.0), "camera", {});
    QCOMPARE(motion.jointCount(), 3);
    QCOMPARE(QString::fromStdString(motion.skeleton().joint(0).name), QString("Hips"));
    QCOMPARE(QString::fromStdString(motion.skeleton().joint(2).name), QString("Knee"));
    QCOMPARE(motion.skeleton().findJoint("Camera"), -1);
    QCOMPARE(motion.skeleton().endSiteCount(), 0);
}

QTEST_APPLESS_MAIN(TestAssimpImporter)
#include "test_assimpimporter.moc"
