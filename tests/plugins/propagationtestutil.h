#pragma once

// Helpers of the pose propagation tests: documents holding a prepared clip,
// bit-exact comparisons, and the measurements the tests check edits by, each
// computed here independently of the plugin.

#include <testdata.h>

#include <document/document.h>
#include <document/documentcommand.h>
#include <motion/displacementcurve.h>
#include <motion/forwardkinematics.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

namespace kinema::test {

constexpr double kDeg = std::numbers::pi / 180.0;

struct TestDocument {
    std::unique_ptr<Document> document = std::make_unique<Document>();
    ClipId clip = kNoClip;
    Document& doc() { return *document; }
    const Clip& c() const { return *document->clip(clip); }
    const Motion& motion() const { return c().motion; }
    int joint(const char* name) const { return motion().skeleton().findJoint(name); }
};

inline TestDocument makeDocument(const Clip& prepared)
{
    TestDocument t;
    auto* add = new AddClipCommand(*t.document, prepared);
    t.document->undoStack().push(add);
    t.clip = add->clipId();
    return t;
}

inline bool bitEqual(const Motion& a, const Motion& b)
{
    return a.rotations().size() == b.rotations().size() && a.translations().size() == b.translations().size() &&
           std::memcmp(a.rotations().data(), b.rotations().data(), a.rotations().size() * sizeof(Eigen::Quaterniond)) ==
               0 &&
           std::memcmp(a.translations().data(), b.translations().data(),
                       a.translations().size() * sizeof(Eigen::Vector3d)) == 0;
}

inline bool bitEqual(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

inline double quaternionError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

inline const MotionEditCommand* topEdit(const Document& document)
{
    const QUndoStack& stack = document.undoStack();
    return stack.index() > 0 ? dynamic_cast<const MotionEditCommand*>(stack.command(stack.index() - 1)) : nullptr;
}

inline std::vector<int> frames(const QJsonValue& array)
{
    std::vector<int> out;
    for (const QJsonValue& v : array.toArray())
        out.push_back(v.toInt());
    return out;
}

// The bars an operation was run with, from its explicit "interval".
inline std::vector<DisplacementKey> barsOf(const QJsonObject& operation, int frameCount)
{
    std::vector<DisplacementKey> bars;
    for (const QJsonValue& v : operation["interval"].toArray()) {
        const QJsonObject o = v.toObject();
        const double key = o["frame"].toDouble();
        bars.push_back({std::max(0.0, key - o["before"].toDouble()), key,
                        std::min(frameCount - 1.0, key + o["after"].toDouble())});
    }
    return bars;
}

// True when some bar gives frame `t` a weight (an end of one bar can sit on
// the key of the next selected key pose, which holds the offset there).
inline bool weighedByAny(const std::vector<DisplacementKey>& bars, double t)
{
    return std::any_of(bars.begin(), bars.end(),
                       [t](const DisplacementKey& bar) { return DisplacementCurve::weight(bar, t) > 0.0; });
}

// Each foot's lowest point (ankle subtree, end sites included) above the
// floor: computed here independently of the plugin's chain FK.
inline std::array<double, 2> footHeights(const Clip& clip, const Motion& motion, int frame)
{
    const Skeleton& skeleton = motion.skeleton();
    const std::vector<Eigen::Vector3d> p = forwardKinematics(motion, frame);
    auto under = [&](int joint, int foot) {
        for (; joint >= 0; joint = skeleton.joint(joint).parent)
            if (joint == foot)
                return true;
        return false;
    };
    std::array<double, 2> out = {INFINITY, INFINITY};
    const int feet[2] = {skeleton.roleJoint(JointRole::LeftFoot), skeleton.roleJoint(JointRole::RightFoot)};
    for (int side = 0; side < 2; ++side) {
        for (int j = 0; j < skeleton.jointCount(); ++j)
            if (under(j, feet[side]))
                out[side] = std::min(out[side], clip.ground.height(p[j]));
        for (int e = 0; e < skeleton.endSiteCount(); ++e)
            if (under(skeleton.endSites()[e].parent, feet[side]))
                out[side] = std::min(out[side], clip.ground.height(p[skeleton.jointCount() + e]));
    }
    return out;
}

inline Eigen::Vector3d upAxis(const Clip& clip)
{
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    up[clip.ground.upAxis] = clip.ground.upSign;
    return up;
}

// The walking direction: the root's horizontal travel over the clip.
inline Eigen::Vector3d walkingDirection(const Clip& clip)
{
    const Motion& m = clip.motion;
    Eigen::Vector3d d = m.rootTranslation(m.frameCount() - 1) - m.rootTranslation(0);
    const Eigen::Vector3d up = upAxis(clip);
    return (d - d.dot(up) * up).normalized();
}

// How far the right upper arm swings forward, in degrees: the angle of the
// shoulder-to-elbow bone from hanging straight down, in the plane of the
// walking direction and up (positive ahead).
inline double forwardSwing(const Clip& clip, const Motion& motion, int frame)
{
    const Skeleton& s = motion.skeleton();
    const std::vector<Eigen::Vector3d> p = forwardKinematics(motion, frame);
    const Eigen::Vector3d bone = p[s.roleJoint(JointRole::RightElbow)] - p[s.roleJoint(JointRole::RightShoulder)];
    return std::atan2(bone.dot(walkingDirection(clip)), -bone.dot(upAxis(clip))) / kDeg;
}

// Right hand ahead of the pelvis along the walking direction, in skeleton heights.
inline double handAhead(const Clip& clip, int frame)
{
    const Skeleton& s = clip.motion.skeleton();
    const std::vector<Eigen::Vector3d> p = forwardKinematics(clip.motion, frame);
    return (p[s.roleJoint(JointRole::RightHand)] - p[s.roleJoint(JointRole::Pelvis)]).dot(walkingDirection(clip)) /
           s.height();
}

inline QJsonArray quaternionJson(const Eigen::Quaterniond& q)
{
    return QJsonArray{q.w(), q.x(), q.y(), q.z()};
}

inline QString compact(const QJsonObject& o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

}  // namespace kinema::test
