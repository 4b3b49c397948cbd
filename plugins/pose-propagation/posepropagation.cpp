#include "posepropagation.h"

#include "intern/feetchains.h"
#include "intern/propagationparameters.h"

#include <motion/displacementcurve.h>
#include <motion/rotation.h>

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace kinema {

namespace {

using intern::Parameters;

bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

// Frames where bar `key` weighs more than zero: strictly inside its ends, and
// the key itself (which weighs 1 even when an end sits on it).
std::pair<int, int> barFrames(const DisplacementKey& bar, int frameCount)
{
    const int first = std::max(0, std::min(static_cast<int>(bar.key), static_cast<int>(std::floor(bar.start)) + 1));
    const int last =
        std::min(frameCount - 1, std::max(static_cast<int>(bar.key), static_cast<int>(std::ceil(bar.end)) - 1));
    return {first, last};
}

// The frames the bars weigh, numbered as the command's MotionDelta will
// number them.
FrameSlots barSlots(const std::vector<DisplacementKey>& bars, int frameCount)
{
    std::vector<FrameSpan> spans;
    for (const DisplacementKey& bar : bars) {
        const auto [first, last] = barFrames(bar, frameCount);
        if (last >= first)
            spans.push_back({first, last - first + 1});
    }
    return FrameSlots(std::move(spans), frameCount);
}

// Root lift per frame (0 where none is needed): for each frame where a foot
// ends lower than both its height before the edit and the floor, the bar
// weighing most there takes the shortfall; each bar's lift is the least
// L_k with L_k w_k(f) >= shortfall(f) over the frames it took, and the lift
// at a frame is sum_k L_k w_k(f): the same cubic as the rotation, never
// pulling a foot down, and exact where bars do not overlap.
std::vector<double> floorLift(const Clip& clip, const Parameters& p, const DisplacementCurve& curve,
                              const FrameSlots& frameSlots, const std::vector<Eigen::Quaterniond>& edited,
                              const DragOrigin& origin, const intern::FeetChains& feet)
{
    const Motion& motion = clip.motion;
    const int covered = frameSlots.covered();
    const int lift = feet.liftJoint();
    const double tolerance = 1e-9 * std::max(1.0, motion.skeleton().height());
    std::vector<double> shortfall(covered, 0.0);
    bool any = false;
    frameSlots.forEachFrame([&](int slot, int frame) {
        const auto rotations = motion.frameRotations(frame);
        const auto translations = motion.frameTranslations(frame);
        const Eigen::Vector3d rootAt = origin.translation(frame, lift);
        const auto before =
            feet.footHeights(clip.ground, rotations, translations, p.joint, origin.rotation(frame, p.joint), rootAt);
        const auto after = feet.footHeights(clip.ground, rotations, translations, p.joint, edited[slot], rootAt);
        for (int side = 0; side < 2; ++side) {
            // A foot the capture already holds below the floor may not sink
            // further, but is not pulled up to it either.
            const double allowed = std::min(before[side], 0.0);
            const double s = allowed - after[side];
            if (std::isfinite(s) && s > tolerance) {
                shortfall[slot] = std::max(shortfall[slot], s);
                any = true;
            }
        }
    });
    if (!any)
        return {};
    std::vector<double> bestWeight(covered, 0.0);
    std::vector<int> bestBar(covered, -1);
    for (int k = 0; k < curve.keyCount(); ++k) {
        const auto [first, last] = barFrames(curve.keys()[k], motion.frameCount());
        for (int f = first, slot = frameSlots.slotOf(first); f <= last; ++f, ++slot) {
            const double w = curve.weight(k, f);
            if (w > bestWeight[slot]) {
                bestWeight[slot] = w;
                bestBar[slot] = k;
            }
        }
    }
    std::vector<double> barLift(curve.keyCount(), 0.0);
    for (int slot = 0; slot < covered; ++slot)
        if (shortfall[slot] > 0.0 && bestBar[slot] >= 0)
            barLift[bestBar[slot]] = std::max(barLift[bestBar[slot]], shortfall[slot] / bestWeight[slot]);
    std::vector<double> perFrame(covered, 0.0);
    for (int k = 0; k < curve.keyCount(); ++k) {
        if (barLift[k] <= 0.0)
            continue;
        const auto [first, last] = barFrames(curve.keys()[k], motion.frameCount());
        for (int f = first, slot = frameSlots.slotOf(first); f <= last; ++f, ++slot)
            perFrame[slot] += barLift[k] * curve.weight(k, f);
    }
    return perFrame;
}

}  // namespace

QString PosePropagation::describeRotation(const Eigen::Quaterniond& offset)
{
    Eigen::Quaterniond q = offset.normalized();
    if (q.w() < 0.0)
        q.coeffs() = -q.coeffs();
    const double degrees = 2.0 * std::acos(std::min(1.0, q.w())) * 180.0 / 3.14159265358979323846;
    const Eigen::Vector3d v = q.vec();
    const double length = v.norm();
    const QString angle = QString::number(degrees, 'f', 1);
    if (length < 1e-12)
        return tr("by %1°").arg(angle);
    const Eigen::Vector3d axis = v / length;
    // A rotation about one of the joint's own axes (what a ring drag or a
    // typed angle gives) is named by it; any other by its direction.
    static const char* const kAxes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i)
        if (std::abs(axis[i]) >= 0.9995)
            return tr("%1° about %2").arg(axis[i] > 0 ? angle : QStringLiteral("−") + angle, QLatin1String(kAxes[i]));
    return tr("%1° about (%2, %3, %4)")
        .arg(angle)
        .arg(axis.x(), 0, 'f', 2)
        .arg(axis.y(), 0, 'f', 2)
        .arg(axis.z(), 0, 'f', 2);
}

PosePropagationTechnique::PosePropagationTechnique()
    : Technique(QString::fromLatin1(PosePropagation::kTechniqueId), intern::parameterNames())
{
}

std::unique_ptr<DocumentCommand> PosePropagationTechnique::build(const TechniqueEdit& edit)
{
    const DragOrigin& origin = edit.origin();
    const QJsonObject firstOperation = origin.firstOperation();
    intern::DragContext drag;
    if (origin.continuesDrag()) {
        drag.firstOperation = &firstOperation;
        drag.originRotation = [&origin](int frame, int joint) { return origin.rotation(frame, joint); };
    }
    const std::optional<Parameters> parsed = intern::parse(edit.parameters(), edit.dragId(), drag);
    if (!parsed)
        return nullptr;
    const Parameters& p = *parsed;
    const Clip& clip = edit.clip();
    const Motion& motion = clip.motion;
    const Skeleton& skeleton = motion.skeleton();
    const int frameCount = motion.frameCount();

    DisplacementCurve curve;
    for (const DisplacementKey& bar : p.bars)
        curve.addKey(bar.start, bar.key, bar.end);
    const FrameSlots frameSlots = barSlots(p.bars, frameCount);

    // The offset each key actually gets: the target clamped by the joint's
    // limits (widened to hold the original, so an untouched axis stays put).
    std::vector<Eigen::Quaterniond> offsets;
    offsets.reserve(p.bars.size());
    for (const DisplacementKey& bar : p.bars) {
        const Eigen::Quaterniond original = origin.rotation(static_cast<int>(bar.key), p.joint);
        const Eigen::Quaterniond target = original * p.offset;
        const Eigen::Quaterniond clamped = clip.limits.clamp(skeleton, p.joint, target, original);
        // Unclamped keys keep the requested offset itself, so the key lands on
        // original x offset exactly rather than through an inverse.
        offsets.push_back(sameBits(clamped, target) ? p.offset
                                                    : Eigen::Quaterniond(original.conjugate() * clamped).normalized());
    }

    // The edited joint over the bars, composed in key order where bars overlap
    // (DisplacementCurve::apply's rule, on just these frames and this joint).
    std::vector<Eigen::Quaterniond> edited(frameSlots.covered());
    frameSlots.forEachFrame([&](int slot, int frame) { edited[slot] = origin.rotation(frame, p.joint); });
    for (int k = 0; k < curve.keyCount(); ++k) {
        const auto [first, last] = barFrames(curve.keys()[k], frameCount);
        const Eigen::Quaterniond& offset = offsets[k];
        for (int f = first, slot = frameSlots.slotOf(first); f <= last; ++f, ++slot) {
            const double w = curve.weight(k, f);
            if (w <= 0.0)
                continue;
            edited[slot] =
                edited[slot] * (w == 1.0 ? offset : slerpShortest(Eigen::Quaterniond::Identity(), offset, w));
        }
    }

    const intern::FeetChains feet(skeleton);
    const bool canLift = feet.hasFeet() && feet.movedBy(p.joint) && feet.liftJoint() >= 0;
    const std::vector<double> lift =
        canLift ? floorLift(clip, p, curve, frameSlots, edited, origin, feet) : std::vector<double>();
    // A drag keeps the root in its mask from the first step whenever it could
    // lift, so every step has the same mask and the steps merge into one.
    const bool withRoot = canLift && (!lift.empty() || p.dragId != 0);

    JointMask mask(skeleton.jointCount());
    mask.set(p.joint);
    if (withRoot)
        mask.set(feet.liftJoint());
    MotionDelta delta = MotionDelta::capture(motion, frameSlots.spans(), mask);
    const int jointSlot = delta.jointSlot(p.joint);
    const int jointTr = delta.translationSlot(p.joint);
    const int root = withRoot ? feet.liftJoint() : -1;
    const int rootSlot = delta.jointSlot(root), rootTr = delta.translationSlot(root);
    frameSlots.forEachFrame([&](int slot, int frame) {
        delta.after(slot, jointSlot) = edited[slot];
        if (jointTr >= 0)
            delta.afterTranslation(slot, jointTr) = origin.translation(frame, p.joint);
        if (rootSlot >= 0 && root != p.joint)
            delta.after(slot, rootSlot) = origin.rotation(frame, root);
        if (rootTr >= 0) {
            Eigen::Vector3d t = origin.translation(frame, root);
            // Only a real lift touches the value, and only along up: adding 0
            // to an axis would turn its -0.0 into +0.0.
            if (!lift.empty() && lift[slot] > 0.0)
                t[clip.ground.upAxis] += clip.ground.upSign * lift[slot];
            delta.afterTranslation(slot, rootTr) = t;
        }
    });

    const QString jointName = QString::fromStdString(skeleton.joint(p.joint).name);
    const QString text = PosePropagation::tr("Rotate %1 %2 at %n key pose(s)", "", static_cast<int>(p.selected.size()))
                             .arg(jointName, PosePropagation::describeRotation(p.offset));
    return edit.motionCommand(std::move(delta), text, EditFocus{edit.clipId(), p.keyFrame, p.selected, p.joint});
}

std::optional<QJsonObject> PosePropagationTechnique::gestureOperation(const Document& document, const Gesture& gesture,
                                                                      QString* error) const
{
    auto refuse = [error](const QString& message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const Clip* clip = document.clip(gesture.clip);
    if (!clip)
        return refuse(PosePropagation::tr("There is no clip to edit."));
    if (gesture.keyFrame < 0)
        return refuse(PosePropagation::tr("Choose a key pose to edit first."));
    if (gesture.joint < 0 || gesture.joint >= clip->motion.jointCount())
        return refuse(PosePropagation::tr("Pick a joint to rotate first."));
    return PosePropagation::poseEditOperation(document, gesture.clip, gesture.keyFrame, gesture.joint, gesture.offset,
                                              gesture.dragId);
}

RunResult PosePropagation::run(Document& document, ClipId clip, const QJsonObject& parameters)
{
    return PosePropagationTechnique().run(document, clip, parameters);
}

std::unique_ptr<MotionEditCommand> PosePropagation::buildCommand(Document& document, ClipId clip,
                                                                 const QJsonObject& parameters, QString* error)
{
    std::unique_ptr<DocumentCommand> command =
        PosePropagationTechnique().buildCommand(document, clip, parameters, error);
    // build() makes nothing but motion edits.
    return std::unique_ptr<MotionEditCommand>(static_cast<MotionEditCommand*>(command.release()));
}

QJsonObject PosePropagation::poseEditOperation(const Document& document, ClipId clipId, int keyFrame, int joint,
                                               const Eigen::Quaterniond& offset, quint64 dragId)
{
    QJsonObject op{{"technique", QString::fromLatin1(kTechniqueId)}, {"keyFrame", keyFrame}};
    const Clip* clip = document.clip(clipId);
    if (!clip)
        return op;
    const KeyPoseSet& keys = clip->keyPoses;

    // The selection the user sees, where it belongs to this clip; frames no
    // longer key poses (the set was re-extracted) are dropped, the edited
    // key always kept.
    std::vector<int> selected;
    const SelectionModel& selection = document.selection();
    if (selection.clip() == clipId)
        for (int f : selection.keyFrames())
            if (keys.indexOf(f) >= 0)
                selected.push_back(f);
    if (std::find(selected.begin(), selected.end(), keyFrame) == selected.end())
        selected.push_back(keyFrame);
    std::sort(selected.begin(), selected.end());
    QJsonArray select;
    for (int f : selected)
        select.append(f);
    // The selected key poses stand for the key pose set: selection and bars
    // are explicit, and a drag step then costs what the selection is, not
    // what the clip is long. A key frame that is not a key pose gets the
    // whole set, so the run refuses it and names the nearest ones.
    if (keys.indexOf(keyFrame) >= 0) {
        op["keyPoses"] = select;
    } else {
        QJsonArray all;
        for (int f : keys.frames)
            all.append(f);
        op["keyPoses"] = all;
    }
    op["select"] = select;
    op["threshold"] = selection.threshold();
    // No "interval": the run resolves the document's bars for this joint
    // (KeyPoseSet::editBars) and records them explicitly, and a drag's later
    // steps keep the ends its first step found, before the edit moved the
    // joint they follow.
    const Skeleton& skeleton = clip->motion.skeleton();
    if (joint >= 0 && joint < skeleton.jointCount())
        op["joint"] = QString::fromStdString(skeleton.joint(joint).name);
    op["quaternion"] = QJsonArray{offset.w(), offset.x(), offset.y(), offset.z()};
    if (dragId != 0)
        op["dragId"] = static_cast<double>(dragId);
    return op;
}

}  // namespace kinema
