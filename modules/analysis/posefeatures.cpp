#include "posefeatures.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace kinema {

namespace {

constexpr std::array<std::string_view, kPoseFeatureCount> kFeatureNames = {
    "hand-hand",
    "foot-foot",
    "left-hand-head",
    "right-hand-head",
    "left-hand-left-shoulder",
    "right-hand-right-shoulder",
    "left-hand-pelvis",
    "right-hand-pelvis",
    "left-foot-pelvis",
    "right-foot-pelvis",
    "left-hand-right-foot",
    "right-hand-left-foot",
    "left-hand-height",
    "right-hand-height",
    "left-foot-height",
    "right-foot-height",
    "pelvis-height",
};

// The point indices each feature reads, resolved once per skeleton so the
// per-frame loop does no role look-ups.
struct FeaturePoints {
    // Pairs for the 12 distances; -1 where a role is missing.
    std::array<std::array<int, 2>, 12> pairs{};
    int leftHand = -1, rightHand = -1, pelvis = -1;
    // A foot's height is its lowest point (ankle, toes, their end sites): the
    // ankle joint itself stays a few centimetres up while the sole is planted,
    // and the floor estimate is taken from the same points, so a planted foot
    // reads ~0 whatever the rig's ankle height.
    std::vector<int> leftFootPoints, rightFootPoints;
};

std::vector<int> subtreePoints(const Skeleton& skeleton, int root)
{
    std::vector<int> points;
    if (root < 0)
        return points;
    std::vector<char> inside(skeleton.jointCount(), 0);
    inside[root] = 1;
    points.push_back(root);
    // Parents come before children, so one forward pass marks the subtree.
    for (int j = root + 1; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.joint(j).parent;
        if (p >= 0 && inside[p]) {
            inside[j] = 1;
            points.push_back(j);
        }
    }
    for (int e = 0; e < skeleton.endSiteCount(); ++e) {
        const int p = skeleton.endSites()[e].parent;
        if (p >= 0 && p < skeleton.jointCount() && inside[p])
            points.push_back(skeleton.jointCount() + e);
    }
    return points;
}

FeaturePoints resolve(const Skeleton& skeleton)
{
    FeaturePoints fp;
    auto role = [&](JointRole r) { return skeleton.roleJoint(r); };
    const int lh = role(JointRole::LeftHand), rh = role(JointRole::RightHand);
    const int lf = role(JointRole::LeftFoot), rf = role(JointRole::RightFoot);
    const int head = role(JointRole::Head), pelvis = role(JointRole::Pelvis);
    const int ls = role(JointRole::LeftShoulder), rs = role(JointRole::RightShoulder);
    fp.pairs = {{{lh, rh},
                 {lf, rf},
                 {lh, head},
                 {rh, head},
                 {lh, ls},
                 {rh, rs},
                 {lh, pelvis},
                 {rh, pelvis},
                 {lf, pelvis},
                 {rf, pelvis},
                 {lh, rf},
                 {rh, lf}}};
    fp.leftHand = lh;
    fp.rightHand = rh;
    fp.pelvis = pelvis;
    fp.leftFootPoints = subtreePoints(skeleton, lf);
    fp.rightFootPoints = subtreePoints(skeleton, rf);
    return fp;
}

double finiteOrZero(double v)
{
    return std::isfinite(v) ? v : 0.0;
}

void computeWith(const FeaturePoints& fp, std::span<const Eigen::Vector3d> positions, const Ground& ground,
                 double inverseScale, PoseFeatureVector& out)
{
    const int n = static_cast<int>(positions.size());
    auto valid = [n](int i) { return i >= 0 && i < n; };
    for (size_t k = 0; k < fp.pairs.size(); ++k) {
        const int a = fp.pairs[k][0], b = fp.pairs[k][1];
        out[k] = valid(a) && valid(b) ? finiteOrZero((positions[a] - positions[b]).norm() * inverseScale) : 0.0;
    }
    auto height = [&](int i) { return valid(i) ? finiteOrZero(ground.height(positions[i]) * inverseScale) : 0.0; };
    auto lowest = [&](const std::vector<int>& points) {
        double low = INFINITY;
        for (int i : points)
            if (valid(i))
                low = std::min(low, ground.height(positions[i]));
        return std::isfinite(low) ? finiteOrZero(low * inverseScale) : 0.0;
    };
    out[12] = height(fp.leftHand);
    out[13] = height(fp.rightHand);
    out[14] = lowest(fp.leftFootPoints);
    out[15] = lowest(fp.rightFootPoints);
    out[16] = height(fp.pelvis);
}

double inverseOf(double scale)
{
    return scale > 0.0 && std::isfinite(scale) ? 1.0 / scale : 1.0;
}

}  // namespace

std::string_view PoseFeatures::featureName(int index)
{
    if (index < 0 || index >= kPoseFeatureCount)
        return {};
    return kFeatureNames[index];
}

std::vector<PoseFeatureVector> PoseFeatures::compute(const Motion& motion)
{
    const std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(motion);
    return compute(motion, positions, estimateGround(motion, positions));
}

std::vector<PoseFeatureVector>
PoseFeatures::compute(const Motion& motion, std::span<const Eigen::Vector3d> allPositions, const Ground& ground)
{
    const Skeleton& skeleton = motion.skeleton();
    const size_t points = skeleton.pointCount();
    const int frames =
        points == 0 ? 0 : static_cast<int>(std::min<size_t>(motion.frameCount(), allPositions.size() / points));
    std::vector<PoseFeatureVector> features(std::max(motion.frameCount(), 0), PoseFeatureVector{});
    if (frames == 0)
        return features;
    const FeaturePoints fp = resolve(skeleton);
    const double inverseScale = inverseOf(skeleton.height());
    for (int f = 0; f < frames; ++f)
        computeWith(fp, allPositions.subspan(f * points, points), ground, inverseScale, features[f]);
    return features;
}

PoseFeatureVector PoseFeatures::computeFrame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                                             const Ground& ground, double scale)
{
    PoseFeatureVector out{};
    computeWith(resolve(skeleton), positions, ground, inverseOf(scale), out);
    return out;
}

}  // namespace kinema
