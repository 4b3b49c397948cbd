#include "posepropagation.h"

#include "intern/feetchains.h"
#include "intern/propagationparameters.h"

#include <document/mergeids.h>
#include <motion/displacementcurve.h>
#include <motion/rotation.h>

#include <QJsonArray>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace kinema {

namespace {

using propagation::Parameters;

// The commands of the drag being continued, the oldest first. Each one's
// before values are the state its step started from; the oldest one holding
// a value has the state the whole drag started from.
std::vector<const MotionEditCommand*> dragChain(const Document& document, ClipId clip, quint64 dragId)
{
    std::vector<const MotionEditCommand*> chain;
    if (dragId == 0)
        return chain;
    const MotionEditCommand* top =
        MotionEditCommand::continuedDrag(document, clip, mergeid::kPosePropagationDrag, dragId);
    if (!top)
        return chain;
    chain.push_back(top);
    // A step whose frames or joints differ from the one before starts a new
    // command of the same drag (they cannot merge); those below still hold
    // the drag's origin for what they cover.
    const QUndoStack& stack = document.undoStack();
    if (stack.index() >= 1 && stack.command(stack.index() - 1) == top) {
        for (int i = stack.index() - 2; i >= 0; --i) {
            const auto* below = dynamic_cast<const MotionEditCommand*>(stack.command(i));
            if (!below || below->clip() != clip || below->id() != mergeid::kPosePropagationDrag ||
                below->dragId() != dragId)
                break;
            chain.push_back(below);
        }
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

// The clip as it was when the drag began (the current clip when there is no
// drag): the edit is always computed from it, so N steps of a drag end where
// one edit with the last offset would.
class Origin {
public:
    Origin(const Motion& motion, std::vector<const MotionEditCommand*> chain)
        : m_motion(motion), m_chain(std::move(chain))
    {
    }
    Eigen::Quaterniond rotation(int frame, int joint) const
    {
        for (const MotionEditCommand* command : m_chain) {
            const MotionDelta& d = command->delta();
            const int fs = d.frameSlot(frame), js = d.jointSlot(joint);
            if (fs >= 0 && js >= 0)
                return d.before(fs, js);
        }
        return m_motion.rotation(frame, joint);
    }
    bool continuesDrag() const { return !m_chain.empty(); }
    Eigen::Vector3d translation(int frame, int joint) const
    {
        for (const MotionEditCommand* command : m_chain) {
            const MotionDelta& d = command->delta();
            const int fs = d.frameSlot(frame), ts = d.translationSlot(joint);
            if (fs >= 0 && ts >= 0)
                return d.beforeTranslation(fs, ts);
        }
        return m_motion.localTranslation(frame, joint);
    }

private:
    const Motion& m_motion;
    std::vector<const MotionEditCommand*> m_chain;
};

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

// Sorted, merged where they touch: the spans MotionDelta::capture keeps, so
// slot i here is slot i there.
std::vector<FrameSpan> barSpans(const std::vector<DisplacementKey>& bars, int frameCount)
{
    std::vector<FrameSpan> spans;
    for (const DisplacementKey& bar : bars) {
        const auto [first, last] = barFrames(bar, frameCount);
        if (last >= first)
            spans.push_back({first, last - first + 1});
    }
    std::sort(spans.begin(), spans.end(), [](const FrameSpan& a, const FrameSpan& b) { return a.first < b.first; });
    std::vector<FrameSpan> merged;
    for (const FrameSpan& s : spans) {
        if (!merged.empty() && s.first <= merged.back().end())
            merged.back().count = std::max(merged.back().end(), s.end()) - merged.back().first;
        else
            merged.push_back(s);
    }
    return merged;
}

class SlotMap {
public:
    explicit SlotMap(const std::vector<FrameSpan>& spans) : m_spans(spans)
    {
        int slot = 0;
        for (const FrameSpan& s : spans) {
            m_start.push_back(slot);
            slot += s.count;
        }
        m_covered = slot;
    }
    int covered() const { return m_covered; }
    // Bars lie inside one merged span, so a bar's frames map to consecutive slots.
    int slotOf(int frame) const
    {
        auto it = std::upper_bound(m_spans.begin(), m_spans.end(), frame,
                                   [](int f, const FrameSpan& s) { return f < s.first; });
        --it;
        return m_start[it - m_spans.begin()] + (frame - it->first);
    }
    template <typename F> void forEachFrame(F&& f) const
    {
        int slot = 0;
        for (const FrameSpan& s : m_spans)
            for (int frame = s.first; frame < s.end(); ++frame)
                f(slot++, frame);
    }

private:
    const std::vector<FrameSpan>& m_spans;
    std::vector<int> m_start;
    int m_covered = 0;
};

// Root lift per frame (0 where none is needed): for each frame where a foot
// ends lower than both its height before the edit and the floor, the bar
// weighing most there takes the shortfall; each bar's lift is the least
// L_k with L_k w_k(f) >= shortfall(f) over the frames it took, and the lift
// at a frame is sum_k L_k w_k(f): the same cubic as the rotation, never
// pulling a foot down, and exact where bars do not overlap.
std::vector<double> floorLift(const Clip& clip, const Parameters& p, const DisplacementCurve& curve,
                              const SlotMap& frameSlots, const std::vector<Eigen::Quaterniond>& edited,
                              const Origin& origin, const propagation::FeetChains& feet)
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

std::unique_ptr<MotionEditCommand> PosePropagation::buildCommand(Document& document, ClipId clipId,
                                                                 const QJsonObject& parameters, QString* error)
{
    const auto dragId = propagation::parseDragId(parameters, error);
    if (!dragId)
        return nullptr;
    std::vector<const MotionEditCommand*> chain = dragChain(document, clipId, *dragId);
    const QJsonObject firstOperation = chain.empty() ? QJsonObject() : chain.front()->operation();
    const Clip* found = document.clip(clipId);
    if (!found) {
        propagation::parse(document, clipId, parameters, {}, error);  // says which clip is missing
        return nullptr;
    }
    const Clip& clip = *found;
    const Motion& motion = clip.motion;
    const Origin origin(motion, std::move(chain));
    propagation::DragContext drag;
    if (origin.continuesDrag()) {
        drag.firstOperation = &firstOperation;
        drag.originRotation = [&origin](int frame, int joint) { return origin.rotation(frame, joint); };
    }
    const std::optional<Parameters> parsed = propagation::parse(document, clipId, parameters, drag, error);
    if (!parsed)
        return nullptr;
    const Parameters& p = *parsed;
    const Skeleton& skeleton = motion.skeleton();
    const int frameCount = motion.frameCount();

    DisplacementCurve curve;
    for (const DisplacementKey& bar : p.bars)
        curve.addKey(bar.start, bar.key, bar.end);
    const std::vector<FrameSpan> spans = barSpans(p.bars, frameCount);
    const SlotMap frameSlots(spans);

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

    const propagation::FeetChains feet(skeleton);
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
    MotionDelta delta = MotionDelta::capture(motion, spans, mask);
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
    const QString text = tr("Rotate %1 %2 at %n key pose(s)", "", static_cast<int>(p.selected.size()))
                             .arg(jointName, describeRotation(p.offset));
    auto command = std::make_unique<MotionEditCommand>(document, clipId, std::move(delta), text,
                                                       mergeid::kPosePropagationDrag, p.dragId, p.operation);
    command->setFocus(EditFocus{clipId, p.keyFrame, p.selected, p.joint});
    return command;
}

RunResult PosePropagation::run(Document& document, ClipId clip, const QJsonObject& parameters)
{
    QString error;
    std::unique_ptr<MotionEditCommand> command = buildCommand(document, clip, parameters, &error);
    if (!command)
        return RunResult::failure(error);
    document.undoStack().push(command.release());
    return RunResult::success();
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
