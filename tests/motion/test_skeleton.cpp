#include "testdata.h"

#include <motion/jointroles.h>
#include <motion/skeleton.h>

#include <QStringList>
#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

// Expected joints in JointRole order: pelvis, spine, neck, head, shoulders,
// elbows, hands, hips, knees, feet, toes (left before right).
const QStringList kCmuRoles = {"Hips",         "Spine1",       "Neck",        "Head",         "LeftArm",
                               "RightArm",     "LeftForeArm",  "RightForeArm", "LeftHand",    "RightHand",
                               "LeftUpLeg",    "RightUpLeg",   "LeftLeg",     "RightLeg",     "LeftFoot",
                               "RightFoot",    "LeftToeBase",  "RightToeBase"};
const QStringList kMaxRoles = {"Hips",      "Chest2",     "lowerneck", "Head",       "LeftShoulder", "RightShoulder",
                               "LeftElbow", "RightElbow", "LeftWrist", "RightWrist", "LeftHip",      "RightHip",
                               "LeftKnee",  "RightKnee",  "LeftAnkle", "RightAnkle", "LeftToe",      "RightToe"};
const QStringList kICloneRoles = {"CC_Base_Hip",       "CC_Base_Spine02",   "CC_Base_NeckTwist01", "CC_Base_Head",
                                  "CC_Base_L_Upperarm", "CC_Base_R_Upperarm", "CC_Base_L_Forearm",  "CC_Base_R_Forearm",
                                  "CC_Base_L_Hand",    "CC_Base_R_Hand",    "CC_Base_L_Thigh",     "CC_Base_R_Thigh",
                                  "CC_Base_L_Calf",    "CC_Base_R_Calf",    "CC_Base_L_Foot",      "CC_Base_R_Foot",
                                  "CC_Base_L_ToeBase", "CC_Base_R_ToeBase"};
const QStringList kMakeHumanRoles = {"hip",    "chest",  "neck",  "head",  "lshoulder", "rshoulder",
                                     "lelbow", "relbow", "lhand", "rhand", "lhip",      "rhip",
                                     "lknee",  "rknee",  "lfoot", "rfoot", "toe1-1.l",  "toe1-1.r"};

QStringList expectedRoles(const QString& clip)
{
    if (clip.contains("iclone"))
        return kICloneRoles;
    if (clip.contains("3dsmax"))
        return kMaxRoles;
    if (clip.contains("makehuman"))
        return kMakeHumanRoles;
    return kCmuRoles;
}

QString roleJointName(const Skeleton& skeleton, JointRole role)
{
    const int j = skeleton.roleJoint(role);
    return j >= 0 ? QString::fromStdString(skeleton.joint(j).name) : QStringLiteral("<none>");
}

// The same hierarchy with meaningless names, so only structure can find roles.
Skeleton renamed(const Skeleton& skeleton, const Eigen::Matrix3d& restRotation = Eigen::Matrix3d::Identity())
{
    Skeleton out;
    for (Joint joint : skeleton.joints()) {
        joint.name = "j" + std::to_string(out.jointCount());
        joint.offset = restRotation * joint.offset;
        out.addJoint(joint);
    }
    for (EndSite site : skeleton.endSites()) {
        site.offset = restRotation * site.offset;
        out.addEndSite(site);
    }
    out.assignRoles();
    return out;
}

Joint joint(const char* name, int parent, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    return j;
}

void addClipRows()
{
    test::addClipRows();
}

JointRole mirrored(JointRole role)
{
    const int r = static_cast<int>(role);
    if (r < static_cast<int>(JointRole::LeftShoulder))
        return role;
    // Left and right alternate from LeftShoulder on.
    return static_cast<JointRole>(r % 2 == 0 ? r + 1 : r - 1);
}

}  // namespace

class TestSkeleton : public QObject {
    Q_OBJECT

private slots:
    void roleNames();
    void bodyPartNames();
    void addJointDerivesLayout();
    void badParentsAreRepaired();
    void restPoseAndHeight();
    void rolesByName_data();
    void rolesByName();
    void structureMatchesNames_data();
    void structureMatchesNames();
    void structureSurvivesZUpRestPose();
    void structureFindsSidesFromGeometry();
    void overrideRoles();
    void bodyPartMasks_data();
    void bodyPartMasks();
    void cmuMaskContents();
    void degenerateSkeletons();
};

void TestSkeleton::roleNames()
{
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QVERIFY(!jointRoleName(role).empty());
        QCOMPARE(jointRoleFromName(jointRoleName(role)), std::optional(role));
    }
    QCOMPARE(jointRoleName(JointRole::LeftShoulder), std::string_view("left-shoulder"));
    QCOMPARE(jointRoleFromName("Left_Hand"), std::optional(JointRole::LeftHand));
    QCOMPARE(jointRoleFromName("rightToe"), std::optional(JointRole::RightToe));
    QVERIFY(!jointRoleFromName("left-tail"));
    QVERIFY(!jointRoleFromName(""));
}

void TestSkeleton::bodyPartNames()
{
    for (int p = 0; p < kBodyPartCount; ++p) {
        const auto part = static_cast<BodyPart>(p);
        QCOMPARE(bodyPartFromName(bodyPartName(part)), std::optional(part));
    }
    QCOMPARE(bodyPartName(BodyPart::UpperBody), std::string_view("upper-body"));
    QCOMPARE(bodyPartFromName("LowerBody"), std::optional(BodyPart::LowerBody));
    QVERIFY(!bodyPartFromName("wings"));
}

void TestSkeleton::addJointDerivesLayout()
{
    Skeleton s;
    Joint root{"root", -1, Eigen::Vector3d::Zero(),
               {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation, Channel::Xrotation,
                Channel::Yrotation}};
    QCOMPARE(s.addJoint(root), 0);
    Joint child{"child", 0, Eigen::Vector3d(0, 1, 0), {Channel::Yrotation, Channel::Xrotation}};
    QCOMPARE(s.addJoint(child), 1);
    Joint slider{"slider", 1, Eigen::Vector3d(0, 1, 0), {Channel::Zposition}};
    s.addJoint(slider);
    QCOMPARE(s.joint(0).rotationOrder, RotationOrder::ZXY);
    QCOMPARE(s.joint(0).translationSlot, 0);
    // Missing axes follow the listed ones in X, Y, Z order.
    QCOMPARE(s.joint(1).rotationOrder, RotationOrder::YXZ);
    QCOMPARE(s.joint(1).translationSlot, -1);
    QCOMPARE(s.joint(2).translationSlot, 1);
    QCOMPARE(s.translatedJointCount(), 2);
    QCOMPARE(s.channelCount(), 9);
    QCOMPARE(s.findJoint("child"), 1);
    QCOMPARE(s.findJoint("nobody"), -1);
    QCOMPARE(s.children(0), std::vector<int>{1});
    QCOMPARE(s.depth(2), 2);
}

void TestSkeleton::badParentsAreRepaired()
{
    Skeleton s;
    s.addJoint(joint("a", -1));
    s.addJoint(joint("b", 5));   // parent not there yet
    s.addJoint(joint("c", -7));
    QCOMPARE(s.joint(1).parent, -1);
    QCOMPARE(s.joint(2).parent, -1);
    s.addEndSite({3, Eigen::Vector3d(1, 0, 0)});
    s.addEndSite({-1, Eigen::Vector3d(1, 0, 0)});
    QCOMPARE(s.endSiteCount(), 0);
    s.addEndSite({2, Eigen::Vector3d(1, 0, 0)});
    QCOMPARE(s.endSiteCount(), 1);
}

void TestSkeleton::restPoseAndHeight()
{
    Skeleton s;
    s.addJoint(joint("root", -1, Eigen::Vector3d(1, 1, 1)));
    s.addJoint(joint("up", 0, Eigen::Vector3d(0, 2, 0)));
    s.addJoint(joint("side", 0, Eigen::Vector3d(-0.5, 0, 0)));
    s.addEndSite({1, Eigen::Vector3d(0, 0, 3)});
    const auto rest = s.restPositions();
    QCOMPARE(int(rest.size()), 4);
    QVERIFY((rest[1] - Eigen::Vector3d(1, 3, 1)).norm() < 1e-15);
    QVERIFY((rest[3] - Eigen::Vector3d(1, 3, 4)).norm() < 1e-15);
    QCOMPARE(s.height(), 3.0);  // the z extent beats y (2) and x (0.5)

    // The CMU walk: about 25 ASF units from toes to head in the T-pose.
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    QVERIFY(walk.skeleton().height() > 20.0 && walk.skeleton().height() < 30.0);
}

void TestSkeleton::rolesByName_data()
{
    addClipRows();
}

void TestSkeleton::rolesByName()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const Skeleton& skeleton = motion.skeleton();
    const QStringList expected = expectedRoles(clip);
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QVERIFY2(roleJointName(skeleton, role) == expected[r],
                 qPrintable(QString("%1: %2, expected %3")
                                .arg(QString::fromUtf8(jointRoleName(role).data()), roleJointName(skeleton, role),
                                     expected[r])));
    }
}

void TestSkeleton::structureMatchesNames_data()
{
    addClipRows();
}

void TestSkeleton::structureMatchesNames()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const Skeleton anonymous = renamed(motion.skeleton());
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QVERIFY2(anonymous.roleJoint(role) == motion.skeleton().roleJoint(role),
                 qPrintable(QString("%1: %2 by structure, %3 by name")
                                .arg(QString::fromUtf8(jointRoleName(role).data()))
                                .arg(anonymous.roleJoint(role))
                                .arg(motion.skeleton().roleJoint(role))));
    }
}

// A Z-up rest pose facing -Y (Blender's convention): the BVH hierarchy turned
// about X by +90 degrees maps Y to Z and Z to -Y.
void TestSkeleton::structureSurvivesZUpRestPose()
{
    const Eigen::Matrix3d toZUp = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (const char* clip : {"walk_cmu_05_01.bvh", "walk_cmu_131_01_3dsmax.bvh", "runleap_cmu_49_04_makehuman.bvh"}) {
        const Motion motion = test::loadClip(clip);
        const Skeleton turned = renamed(motion.skeleton(), toZUp);
        for (int r = 0; r < kJointRoleCount; ++r)
            QCOMPARE(turned.roleJoint(static_cast<JointRole>(r)), motion.skeleton().roleJoint(static_cast<JointRole>(r)));
    }
}

// Left and right by structure come from the rest pose: a mirrored rest pose
// (x -> -x) swaps them, while names override the mirror.
void TestSkeleton::structureFindsSidesFromGeometry()
{
    const Motion motion = test::loadClip("dance_cmu_05_02.bvh");
    const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
    const Skeleton anonymous = renamed(motion.skeleton(), mirror);
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        QCOMPARE(anonymous.roleJoint(role), motion.skeleton().roleJoint(mirrored(role)));
    }

    Skeleton named;
    for (Joint joint : motion.skeleton().joints()) {
        joint.offset = mirror * joint.offset;
        named.addJoint(joint);
    }
    for (EndSite site : motion.skeleton().endSites())
        named.addEndSite({site.parent, mirror * site.offset});
    named.assignRoles();
    for (int r = 0; r < kJointRoleCount; ++r)
        QCOMPARE(named.roleJoint(static_cast<JointRole>(r)), motion.skeleton().roleJoint(static_cast<JointRole>(r)));
}

void TestSkeleton::overrideRoles()
{
    Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    Skeleton& skeleton = motion.skeleton();
    const int head = skeleton.roleJoint(JointRole::Head);
    const std::map<JointRole, std::string> overrides = {
        {JointRole::LeftHand, "LeftFingerBase"},
        {JointRole::Spine, "spine"},  // case differs: accepted when unambiguous
        {JointRole::RightFoot, "NoSuchJoint"},
    };
    const std::vector<std::string> missing = skeleton.overrideRoles(overrides);
    QCOMPARE(missing, std::vector<std::string>{"NoSuchJoint"});
    QCOMPARE(roleJointName(skeleton, JointRole::LeftHand), QString("LeftFingerBase"));
    QCOMPARE(roleJointName(skeleton, JointRole::Spine), QString("Spine"));
    QCOMPARE(roleJointName(skeleton, JointRole::RightFoot), QString("RightFoot"));  // untouched
    QCOMPARE(skeleton.roleJoint(JointRole::Head), head);

    // Detection again restores the detected roles.
    skeleton.assignRoles();
    QCOMPARE(roleJointName(skeleton, JointRole::LeftHand), QString("LeftHand"));
}

void TestSkeleton::bodyPartMasks_data()
{
    addClipRows();
}

void TestSkeleton::bodyPartMasks()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const Skeleton& s = motion.skeleton();
    const int n = s.jointCount();
    auto mask = [&](BodyPart p) { return s.bodyPartMask(p); };
    auto role = [&](JointRole r) { return s.roleJoint(r); };
    for (int p = 0; p < kBodyPartCount; ++p) {
        QCOMPARE(mask(static_cast<BodyPart>(p)).size(), n);
        QVERIFY(!mask(static_cast<BodyPart>(p)).empty());
    }

    const JointMask upper = mask(BodyPart::UpperBody), lower = mask(BodyPart::LowerBody);
    for (int j = 0; j < n; ++j)
        QVERIFY2(upper.contains(j) != lower.contains(j), s.joint(j).name.c_str());

    // Head, arms, legs and torso do not overlap, and together with what lies
    // above the pelvis (iClone's RL_BoneRoot) they are the whole skeleton.
    const BodyPart parts[] = {BodyPart::Head, BodyPart::Torso, BodyPart::LeftArm, BodyPart::RightArm,
                              BodyPart::LeftLeg, BodyPart::RightLeg};
    auto aboveOrAtPelvis = [&](int j) {
        for (int p = role(JointRole::Pelvis); p >= 0; p = s.joint(p).parent)
            if (p == j)
                return true;
        return false;
    };
    for (int j = 0; j < n; ++j) {
        int owners = 0;
        for (BodyPart p : parts)
            owners += mask(p).contains(j);
        QVERIFY2(owners == 1 || (owners == 0 && aboveOrAtPelvis(j) && lower.contains(j)), s.joint(j).name.c_str());
    }

    const JointMask head = mask(BodyPart::Head);
    QVERIFY(head.contains(role(JointRole::Head)) && head.contains(role(JointRole::Neck)));
    QVERIFY(!head.contains(role(JointRole::Spine)));

    const JointMask torso = mask(BodyPart::Torso);
    QVERIFY(torso.contains(role(JointRole::Pelvis)) && torso.contains(role(JointRole::Spine)));
    for (JointRole r : {JointRole::Neck, JointRole::LeftShoulder, JointRole::RightHip, JointRole::LeftHand})
        QVERIFY(!torso.contains(role(r)));

    for (int side = 0; side < 2; ++side) {
        const JointMask arm = mask(side == 0 ? BodyPart::LeftArm : BodyPart::RightArm);
        const JointMask leg = mask(side == 0 ? BodyPart::LeftLeg : BodyPart::RightLeg);
        const auto r = [&](JointRole left) { return role(side == 0 ? left : mirrored(left)); };
        const auto other = [&](JointRole left) { return role(side == 0 ? mirrored(left) : left); };
        for (JointRole j : {JointRole::LeftShoulder, JointRole::LeftElbow, JointRole::LeftHand})
            QVERIFY(arm.contains(r(j)) && !arm.contains(other(j)));
        for (JointRole j : {JointRole::LeftHip, JointRole::LeftKnee, JointRole::LeftFoot, JointRole::LeftToe})
            QVERIFY(leg.contains(r(j)) && !leg.contains(other(j)));
        // The clavicle (the shoulder's parent) belongs to the arm, not the torso.
        QVERIFY(arm.contains(s.joint(r(JointRole::LeftShoulder)).parent));
        QVERIFY(!leg.contains(role(JointRole::Pelvis)));
        QVERIFY(upper.contains(r(JointRole::LeftHand)) && lower.contains(r(JointRole::LeftFoot)));
    }
    QVERIFY(upper.contains(role(JointRole::Spine)) && upper.contains(role(JointRole::Head)));
    QVERIFY(lower.contains(role(JointRole::Pelvis)) && !upper.contains(role(JointRole::Pelvis)));
    QVERIFY(lower.contains(0));  // the root, whatever it is
}

void TestSkeleton::cmuMaskContents()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton& s = motion.skeleton();
    auto names = [&](BodyPart part) {
        QStringList out;
        for (int j : s.bodyPartMask(part).indices())
            out << QString::fromStdString(s.joint(j).name);
        return out;
    };
    QCOMPARE(names(BodyPart::Head), QStringList({"Neck", "Neck1", "Head"}));
    QCOMPARE(names(BodyPart::Torso), QStringList({"Hips", "LowerBack", "Spine", "Spine1"}));
    QCOMPARE(names(BodyPart::LeftLeg),
             QStringList({"LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}));
    QCOMPARE(names(BodyPart::RightArm), QStringList({"RightShoulder", "RightArm", "RightForeArm", "RightHand",
                                                     "RightFingerBase", "RightHandIndex1", "RThumb"}));
    QCOMPARE(s.bodyPartMask(BodyPart::UpperBody).count(), 20);
    QCOMPARE(s.bodyPartMask(BodyPart::LowerBody).count(), 11);

    // The iClone run clip's extra root sits in the lower body.
    const Motion run = test::loadClip("run_cmu_02_03_iclone.bvh");
    QVERIFY(run.skeleton().bodyPartMask(BodyPart::LowerBody).contains(run.skeleton().findJoint("RL_BoneRoot")));
    QVERIFY(run.skeleton().bodyPartMask(BodyPart::Torso).contains(run.skeleton().findJoint("CC_Base_L_RibsTwist")));
}

void TestSkeleton::degenerateSkeletons()
{
    Skeleton empty;
    empty.assignRoles();
    for (int r = 0; r < kJointRoleCount; ++r)
        QVERIFY(!empty.hasRole(static_cast<JointRole>(r)));
    for (int p = 0; p < kBodyPartCount; ++p)
        QVERIFY(empty.bodyPartMask(static_cast<BodyPart>(p)).empty());

    // A chain of three: no limbs to find, no crash, no masks.
    Skeleton chain;
    chain.addJoint(joint("a", -1));
    chain.addJoint(joint("b", 0, Eigen::Vector3d(0, 1, 0)));
    chain.addJoint(joint("c", 1, Eigen::Vector3d(0, 1, 0)));
    chain.assignRoles();
    QVERIFY(!chain.hasRole(JointRole::Pelvis));
    QVERIFY(chain.bodyPartMask(BodyPart::LowerBody).empty());

    // All offsets zero: names still give what they can.
    Skeleton flat;
    for (const char* name : {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "Head"})
        flat.addJoint(joint(name, flat.jointCount() - 1));
    flat.assignRoles();
    QCOMPARE(roleJointName(flat, JointRole::LeftFoot), QString("LeftFoot"));
    QCOMPARE(roleJointName(flat, JointRole::Head), QString("Head"));
}

QTEST_APPLESS_MAIN(TestSkeleton)
#include "test_skeleton.moc"
