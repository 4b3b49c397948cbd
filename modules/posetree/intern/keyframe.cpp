// Spatial keyframes with mocap (§III): key poses on a plane, the capture's
// other frames mapped between them, the capture's timing kept.

#include "../motionembedding.h"

#include "embedsupport.h"
#include "keylayout.h"

#include <analysis/reconstruction.h>
#include <motion/forwardkinematics.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <algorithm>
#include <cmath>

namespace kinema {

using namespace intern;

namespace {

// An RBF over the key poses, as the node blends them, to place in-between
// frames where the blend comes closest to them.
class KeyBlend {
public:
    KeyBlend(const Motion& motion, const std::vector<Pose>& keyPoses, const Eigen::MatrixXd& keyPositions, int up)
        : m_motion(motion), m_encoding(motion.skeleton(), keyPoses.front()), m_up(up)
    {
        // Signs aligned as the node will align its targets, so the frames are
        // placed for the blend the node plays.
        m_error = m_rbf.solve(keyPositions, m_encoding.encodeTargets(keyPoses, keyPositions));
        m_value.resize(m_encoding.size());
        m_pose = keyPoses.front();
        m_positions.resize(static_cast<size_t>(motion.skeleton().pointCount()));
    }
    const std::string& error() const { return m_error; }

    // Sum of world point distances to `original` of the blend at `c`, the
    // root's horizontal position taken from `frame` (as the node plays it).
    double cost(const Eigen::Vector2d& c, const Pose& frame, std::span<const Eigen::Vector3d> original)
    {
        m_rbf.evaluate(c, m_value);
        m_encoding.decode(m_value, m_pose);
        keepHorizontalRoot(m_motion.skeleton(), m_up, frame, m_pose);
        forwardKinematics(m_motion.skeleton(), m_pose.rotations, m_pose.translations, m_positions);
        double sum = 0.0;
        for (size_t i = 0; i < m_positions.size(); ++i)
            sum += (m_positions[i] - original[i]).norm();
        return sum;
    }

private:
    const Motion& m_motion;
    PoseEncoding m_encoding;
    RbfInterpolator m_rbf;
    int m_up;
    std::string m_error;
    Eigen::VectorXd m_value;
    Pose m_pose;
    std::vector<Eigen::Vector3d> m_positions;
};

// Places frame f where the blend rebuilds it best, near the segment from its
// keys pa to pb: a scan along the segment (the fraction of the time elapsed,
// the slerp rebuild's choice, among the candidates), LAMP's point and the
// previous frame's place as further starts, then a compass search in the
// plane from the best of them. The result is never worse than any start.
Eigen::Vector2d fittedPlace(KeyBlend& blend, const Eigen::Vector2d& pa, const Eigen::Vector2d& pb, double timeFraction,
                            const Eigen::Vector2d& lampPoint, const Eigen::Vector2d& previous, const Pose& frame,
                            std::span<const Eigen::Vector3d> original)
{
    auto cost = [&](const Eigen::Vector2d& c) { return blend.cost(c, frame, original); };
    Eigen::Vector2d best = pa + timeFraction * (pb - pa);
    double bestCost = cost(best);
    auto consider = [&](const Eigen::Vector2d& c) {
        const double value = cost(c);
        if (value < bestCost) {
            best = c;
            bestCost = value;
        }
    };
    constexpr int kSamples = 8;
    for (int s = 1; s < kSamples; ++s)
        consider(pa + (double(s) / kSamples) * (pb - pa));
    consider(lampPoint);
    consider(previous);
    const double length = (pb - pa).norm();
    double step = 0.5 * length / kSamples;
    const double smallest = 1e-3 * step;
    const Eigen::Vector2d axes[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int evaluations = 0; step > smallest && evaluations < 48;) {
        bool moved = false;
        for (const Eigen::Vector2d& axis : axes) {
            const Eigen::Vector2d c = best + step * axis;
            const double value = cost(c);
            ++evaluations;
            if (value < bestCost) {
                best = c;
                bestCost = value;
                moved = true;
                break;
            }
        }
        if (!moved)
            step *= 0.5;
    }
    return best;
}

// The layout's name in messages and node names: the projection's for the
// paper's layouts.
std::string layoutSuffix(const SpatialKeyframeOptions& options)
{
    return std::string(options.layout == SpatialKeyframeOptions::Layout::Projection
                           ? projectionMethodName(options.projection)
                           : keyLayoutName(options.layout));
}

}  // namespace

std::string_view keyLayoutName(SpatialKeyframeOptions::Layout layout)
{
    switch (layout) {
    case SpatialKeyframeOptions::Layout::Projection:
        return "projection";
    case SpatialKeyframeOptions::Layout::TimeLine:
        return "line";
    case SpatialKeyframeOptions::Layout::Spiral:
        return "spiral";
    }
    return "spiral";
}

std::string_view inBetweenName(SpatialKeyframeOptions::InBetween mode)
{
    switch (mode) {
    case SpatialKeyframeOptions::InBetween::Lamp:
        return "lamp";
    case SpatialKeyframeOptions::InBetween::Segment:
        return "segment";
    case SpatialKeyframeOptions::InBetween::Fitted:
        return "fitted";
    }
    return "fitted";
}

std::string buildSpatialKeyframes(SpatialPoseTree& tree, int clip, const SpatialKeyframeOptions& options,
                                  PoseTreeNodeId parent, PoseTreeNodeId* id)
{
    if (std::string error = checkClip(tree, clip); !error.empty())
        return error;
    if (!(options.ratio > 0.0 && options.ratio <= 1.0))
        return "the key pose ratio must lie in (0, 1]";
    const Motion& motion = *tree.clips()[clip].motion;
    const int n = motion.frameCount();
    auto progress = [&](double fraction) { return !options.progress || options.progress(fraction); };

    KeyPoseOptions keyOptions;
    keyOptions.target = KeyPoseTarget::ratio(options.ratio);
    keyOptions.progress = [&](double f) { return progress(0.4 * f); };
    const std::vector<int> keys = KeyPoseExtractor::extract(motion, options.keys, keyOptions);
    if (keys.empty())
        return "cancelled";
    const int k = static_cast<int>(keys.size());

    const Eigen::MatrixXd data = poseFeatureMatrix(motion, options.metric);
    Eigen::MatrixXd keyData(data.rows(), k);
    for (int i = 0; i < k; ++i)
        keyData.col(i) = data.col(keys[i]);
    Eigen::MatrixXd keyLayout = placeKeyPoses(keyData, keys, options);
    if (keyLayout.rows() != 2 || keyLayout.cols() != k || !keyLayout.allFinite())
        return "the " + layoutSuffix(options) + " layout of the key poses failed";
    std::vector<Pose> keyPoses(static_cast<size_t>(k));
    for (int i = 0; i < k; ++i)
        keyPoses[static_cast<size_t>(i)] = motion.pose(keys[i]);
    // Keys the projection put on one spot: equal poses share a target, others step apart.
    const Placement placement = separateTargets(keyLayout, keyPoses);
    keyLayout = placement.positions;
    if (!progress(0.5))
        return "cancelled";

    // Every frame's place on the plane.
    const Eigen::MatrixXd lampMapped = lamp(data, keyData, keyLayout);
    Eigen::MatrixXd mapped(2, n);
    if (options.inBetween == SpatialKeyframeOptions::InBetween::Lamp) {
        mapped = lampMapped;
    } else {
        for (int i = 0; i + 1 < k; ++i)
            for (int f = keys[i]; f <= keys[i + 1]; ++f)
                mapped.col(f) = keyLayout.col(i) + double(f - keys[i]) / double(keys[i + 1] - keys[i]) *
                                                       (keyLayout.col(i + 1) - keyLayout.col(i));
        for (int f = 0; f < keys.front(); ++f)
            mapped.col(f) = keyLayout.col(0);
        for (int f = keys.back(); f < n; ++f)
            mapped.col(f) = keyLayout.col(k - 1);
    }
    if (options.inBetween == SpatialKeyframeOptions::InBetween::Fitted && k > 1) {
        std::vector<Pose> targetPoses;
        Eigen::MatrixXd targetPositions(2, static_cast<Eigen::Index>(placement.targetFrames.size()));
        for (size_t t = 0; t < placement.targetFrames.size(); ++t) {
            targetPoses.push_back(keyPoses[static_cast<size_t>(placement.targetFrames[t])]);
            targetPositions.col(static_cast<Eigen::Index>(t)) = keyLayout.col(placement.targetFrames[t]);
        }
        KeyBlend blend(motion, targetPoses, targetPositions, upAxis(motion));
        if (!blend.error().empty())
            return blend.error();
        const std::vector<Eigen::Vector3d> world = forwardKinematicsAll(motion);
        const size_t points = static_cast<size_t>(motion.skeleton().pointCount());
        for (int i = 0; i + 1 < k; ++i) {
            const Eigen::Vector2d pa = keyLayout.col(i), pb = keyLayout.col(i + 1);
            for (int f = keys[i] + 1; f < keys[i + 1]; ++f) {
                const double timeFraction = double(f - keys[i]) / double(keys[i + 1] - keys[i]);
                mapped.col(f) =
                    fittedPlace(blend, pa, pb, timeFraction, lampMapped.col(f), mapped.col(f - 1), motion.pose(f),
                                std::span(world).subspan(static_cast<size_t>(f) * points, points));
            }
            if (!progress(0.5 + 0.4 * double(i + 1) / double(k - 1)))
                return "cancelled";
        }
    }
    if (!mapped.allFinite())
        return "the mapping of the frames onto the plane is not finite";

    std::vector<PoseTarget> targets;
    for (int column : placement.targetFrames) {
        PoseTarget target;
        target.at = toVector3(keyLayout.col(column));
        target.pose = keyPoses[static_cast<size_t>(column)];
        target.sourceClip = clip;
        target.sourceFrame = keys[static_cast<size_t>(column)];
        targets.push_back(std::move(target));
    }
    if (tree.nodeIds().empty())
        tree.setFrameTime(motion.frameTime());
    // The path passes every frame's mapped point at that frame's time; the
    // timing curve starts as the identity, so the capture's timing plays, and
    // retiming edits only that curve.
    std::vector<double> times(static_cast<size_t>(n));
    std::vector<Eigen::Vector3d> path(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        times[static_cast<size_t>(f)] = CursorTrack::frameTime(f, tree.frameTime());
        path[static_cast<size_t>(f)] = toVector3(mapped.col(f));
    }
    const std::string suffix = std::string(KeyPoseExtractor::methodName(options.keys)) + "-" + layoutSuffix(options);
    PoseTreeNodeId node = kNoPoseTreeNode;
    if (std::string error = addEmbeddedNode(tree, clip, 0, 2, suffix, parent, std::move(targets),
                                            CursorTrack(std::move(times), std::move(path)), &node);
        !error.empty())
        return error;
    if (std::string error = tree.solveAll([&](double f) { return progress(0.9 + 0.1 * f); }); !error.empty()) {
        tree.removeNode(node);
        return error;
    }
    if (id)
        *id = node;
    return {};
}

ReconstructionError compareMotions(const Motion& original, int first, const Motion& rebuilt)
{
    ReconstructionError result;
    const int frames = std::min(rebuilt.frameCount(), original.frameCount() - first);
    if (frames <= 0 || first < 0)
        return result;
    const std::vector<Eigen::Vector3d> a = forwardKinematicsRange(original, first, frames);
    const std::vector<Eigen::Vector3d> b = forwardKinematicsAll(rebuilt);
    const size_t points = static_cast<size_t>(original.skeleton().pointCount());
    if (b.size() < a.size() || points == 0)
        return result;
    const double height = original.skeleton().height();
    const double perUnit = height > 0.0 ? 100.0 / height : 1.0;
    double sum = 0.0;
    for (int f = 0; f < frames; ++f)
        for (size_t p = 0; p < points; ++p) {
            const size_t i = static_cast<size_t>(f) * points + p;
            const double d = (a[i] - b[i]).norm() * perUnit;
            sum += d;
            if (d > result.max) {
                result.max = d;
                result.worstFrame = first + f;
            }
        }
    result.mean = sum / (double(frames) * double(points));
    return result;
}

}  // namespace kinema
