#include "reconstruction.h"

#include <motion/forwardkinematics.h>
#include <motion/rotation.h>
#include <runtime/parallel.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace kinema {

namespace {

// Per-thread buffers so the hot per-frame calls allocate nothing.
struct Scratch {
    std::vector<Eigen::Quaterniond> rotations;
    std::vector<Eigen::Quaterniond> global;
    std::vector<Eigen::Vector3d> translations;
    std::vector<Eigen::Vector3d> positions;
};

Scratch& scratchFor(const Skeleton& skeleton)
{
    thread_local Scratch scratch;
    scratch.rotations.resize(skeleton.jointCount());
    scratch.global.resize(skeleton.jointCount());
    scratch.translations.resize(skeleton.translatedJointCount());
    scratch.positions.resize(skeleton.pointCount());
    return scratch;
}

// Rebuilding a frame costs about this much per point (slerps, FK, distances).
constexpr double kCostPerPoint = 40.0;

// Tells scanSegment to visit only frames [first, last) of a segment: a piece
// of frames scans only its share of a segment that crosses its ends.
template <typename Visit> struct ClippedVisit {
    int first, last;
    Visit visit;
    void operator()(int f, double sum, double worst) { visit(f, sum, worst); }
};
template <typename Visit> ClippedVisit(int, int, Visit) -> ClippedVisit<Visit>;
template <typename V>
concept Clipped = requires(const V& v)
{
    v.first;
    v.last;
};

}  // namespace

Reconstruction::Reconstruction(const Motion& motion) : Reconstruction(motion, forwardKinematicsAll(motion)) {}

Reconstruction::Reconstruction(const Motion& motion, std::vector<Eigen::Vector3d> positions)
    : m_motion(motion), m_positions(std::move(positions)), m_points(motion.skeleton().pointCount())
{
    const size_t needed = static_cast<size_t>(m_points) * std::max(motion.frameCount(), 0);
    if (m_positions.size() != needed)
        m_positions = forwardKinematicsAll(motion);
    const Skeleton& skeleton = motion.skeleton();
    for (int i = 0; i < skeleton.jointCount(); ++i) {
        const Joint& j = skeleton.joint(i);
        m_fkJoints.push_back({j.parent < i ? j.parent : -1, j.translationSlot, j.offset});
    }
    for (const EndSite& e : skeleton.endSites())
        m_fkSites.push_back({e.parent >= 0 && e.parent < skeleton.jointCount() ? e.parent : -1, -1, e.offset});
    const double height = skeleton.height();
    m_percentPerUnit = height > 0.0 && std::isfinite(height) ? 100.0 / height : 1.0;
}

std::vector<int> Reconstruction::normalizedKeys(std::span<const int> keys, int frameCount)
{
    std::vector<int> out;
    out.reserve(keys.size());
    for (int k : keys)
        if (k >= 0 && k < frameCount)
            out.push_back(k);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void Reconstruction::runFk(const Eigen::Quaterniond* rotations, const Eigen::Vector3d* translations,
                           Eigen::Vector3d* positions, Eigen::Quaterniond* global) const
{
    // The same composition as forwardKinematics (quaternions, parents first).
    const int n = static_cast<int>(m_fkJoints.size());
    for (int i = 0; i < n; ++i) {
        const FkNode& node = m_fkJoints[i];
        const Eigen::Vector3d& local = node.slot >= 0 ? translations[node.slot] : node.offset;
        if (node.parent < 0) {
            positions[i] = local;
            global[i] = rotations[i];
        } else {
            positions[i] = positions[node.parent] + global[node.parent] * local;
            global[i] = global[node.parent] * rotations[i];
        }
    }
    for (size_t e = 0; e < m_fkSites.size(); ++e) {
        const FkNode& site = m_fkSites[e];
        positions[n + e] =
            site.parent < 0 ? site.offset : Eigen::Vector3d(positions[site.parent] + global[site.parent] * site.offset);
    }
}

void Reconstruction::rebuiltPositions(int a, int b, double t, std::span<Eigen::Vector3d> positions) const
{
    const Skeleton& skeleton = m_motion.skeleton();
    if (static_cast<int>(positions.size()) < m_points)
        return;
    Scratch& s = scratchFor(skeleton);
    if (t == 0.5 && a != b) {
        const auto ra = m_motion.frameRotations(a), rb = m_motion.frameRotations(b);
        const auto ta = m_motion.frameTranslations(a), tb = m_motion.frameTranslations(b);
        for (size_t j = 0; j < ra.size(); ++j)
            s.rotations[j] = Eigen::Quaterniond(ra[j].coeffs() + alignedTo(rb[j], ra[j]).coeffs()).normalized();
        for (size_t j = 0; j < ta.size(); ++j)
            s.translations[j] = 0.5 * (ta[j] + tb[j]);
    } else {
        const auto ra = m_motion.frameRotations(a), rb = m_motion.frameRotations(b);
        const auto ta = m_motion.frameTranslations(a), tb = m_motion.frameTranslations(b);
        const double u = std::clamp(t, 0.0, 1.0);
        for (size_t j = 0; j < ra.size(); ++j)
            s.rotations[j] = slerpShortest(ra[j], rb[j], u);
        for (size_t j = 0; j < ta.size(); ++j)
            s.translations[j] = ta[j] + u * (tb[j] - ta[j]);
    }
    runFk(s.rotations.data(), s.translations.data(), positions.data(), s.global.data());
}

void Reconstruction::rebuildFrame(int a, int b, int frame, std::span<Eigen::Quaterniond> rotations,
                                  std::span<Eigen::Vector3d> translations) const
{
    const auto ra = m_motion.frameRotations(a);
    const auto ta = m_motion.frameTranslations(a);
    if (a == b || frame <= a) {
        std::copy(ra.begin(), ra.end(), rotations.begin());
        std::copy(ta.begin(), ta.end(), translations.begin());
        return;
    }
    const auto rb = m_motion.frameRotations(b);
    const auto tb = m_motion.frameTranslations(b);
    if (frame >= b) {
        std::copy(rb.begin(), rb.end(), rotations.begin());
        std::copy(tb.begin(), tb.end(), translations.begin());
        return;
    }
    const double t = double(frame - a) / double(b - a);
    for (size_t j = 0; j < ra.size(); ++j)
        rotations[j] = slerpShortest(ra[j], rb[j], t);
    for (size_t j = 0; j < ta.size(); ++j)
        translations[j] = ta[j] + t * (tb[j] - ta[j]);
}

double Reconstruction::frameError(int a, int b, int frame, double* maxDistance) const
{
    if (frame == a || frame == b) {
        if (maxDistance)
            *maxDistance = 0.0;
        return 0.0;
    }
    const Skeleton& skeleton = m_motion.skeleton();
    Scratch& s = scratchFor(skeleton);
    rebuildFrame(a, b, frame, s.rotations, s.translations);
    runFk(s.rotations.data(), s.translations.data(), s.positions.data(), s.global.data());
    const Eigen::Vector3d* original = m_positions.data() + static_cast<size_t>(frame) * m_points;
    double sum = 0.0, worst = 0.0;
    for (int p = 0; p < m_points; ++p) {
        const double d = (s.positions[p] - original[p]).norm();
        sum += d;
        worst = std::max(worst, d);
    }
    if (maxDistance)
        *maxDistance = worst;
    return sum;
}

double Reconstruction::segmentCost(int a, int b) const
{
    double unused = 0.0;
    return segmentCost(a, b, unused);
}

template <typename PerFrame> void Reconstruction::scanSegment(int a, int b, PerFrame&& perFrame) const
{
    if (b - a < 2)
        return;
    const Skeleton& skeleton = m_motion.skeleton();
    const int joints = skeleton.jointCount();
    const int length = b - a;
    const auto ra = m_motion.frameRotations(a);
    const auto rb = m_motion.frameRotations(b);
    const auto ta = m_motion.frameTranslations(a);
    const auto tb = m_motion.frameTranslations(b);
    Scratch& s = scratchFor(skeleton);
    // The same slerp as slerpShortest, with what depends only on the key pair
    // hoisted out of the frame loop: the aligned end, the angle, and the sines
    // of i * angle / length for every i by the Chebyshev recurrence (exact to
    // rounding, ~1e-11 relative at worst here), so frames cost no trigonometry.
    thread_local std::vector<Eigen::Quaterniond> aligned;
    thread_local std::vector<double> sines;  // joints x (length + 1), 0 marks the nlerp case
    thread_local std::vector<char> linear;
    aligned.resize(joints);
    linear.resize(joints);
    sines.resize(static_cast<size_t>(joints) * (length + 1));
    for (int j = 0; j < joints; ++j) {
        aligned[j] = alignedTo(rb[j], ra[j]);
        const double cosTheta = std::clamp(ra[j].dot(aligned[j]), -1.0, 1.0);
        linear[j] = cosTheta > 0.9995;
        if (linear[j])
            continue;
        const double theta = std::acos(cosTheta);
        const double inverseSin = 1.0 / std::sin(theta);
        const double step = theta / length;
        const double twoCos = 2.0 * std::cos(step);
        double* row = sines.data() + static_cast<size_t>(j) * (length + 1);
        row[0] = 0.0;
        row[1] = std::sin(step);
        for (int i = 2; i <= length; ++i)
            row[i] = twoCos * row[i - 1] - row[i - 2];
        for (int i = 0; i <= length; ++i)
            row[i] *= inverseSin;
    }
    int first = a + 1, last = b;
    if constexpr (Clipped<std::remove_cvref_t<PerFrame>>) {
        first = std::max(first, perFrame.first);
        last = std::min(last, perFrame.last);
    }
    for (int f = first; f < last; ++f) {
        const int i = f - a;
        const double t = double(i) / length;
        for (int j = 0; j < joints; ++j) {
            if (linear[j]) {
                s.rotations[j] = Eigen::Quaterniond(ra[j].coeffs() + t * (aligned[j].coeffs() - ra[j].coeffs()));
            } else {
                const double* row = sines.data() + static_cast<size_t>(j) * (length + 1);
                s.rotations[j] = Eigen::Quaterniond(row[length - i] * ra[j].coeffs() + row[i] * aligned[j].coeffs());
            }
            s.rotations[j].normalize();
        }
        for (size_t k = 0; k < ta.size(); ++k)
            s.translations[k] = ta[k] + t * (tb[k] - ta[k]);
        runFk(s.rotations.data(), s.translations.data(), s.positions.data(), s.global.data());
        const Eigen::Vector3d* original = m_positions.data() + static_cast<size_t>(f) * m_points;
        double sum = 0.0, worst = 0.0;
        for (int p = 0; p < m_points; ++p) {
            const double d = (s.positions[p] - original[p]).norm();
            sum += d;
            worst = std::max(worst, d);
        }
        perFrame(f, sum, worst);
    }
}

double Reconstruction::segmentCost(int a, int b, double& maxDistance) const
{
    maxDistance = 0.0;
    double total = 0.0;
    scanSegment(a, b, [&](int, double sum, double worst) {
        total += sum;
        maxDistance = std::max(maxDistance, worst);
    });
    return total;
}

// Calls visit(a, b, frame) for every frame with the keys that rebuild it,
// a == b outside the key range. Frames are split over the cores.
template <typename Visit> void Reconstruction::forEachSegment(const std::vector<int>& keys, Visit&& visit) const
{
    const int frames = m_motion.frameCount();
    // Each piece of frames finds its key pair by search.
    runtime::parallelFor(frames, runtime::grainFor(frames, kCostPerPoint * m_points), [&](long begin, long end) {
        for (int f = int(begin); f < end; ++f) {
            auto it = std::upper_bound(keys.begin(), keys.end(), f);
            const int b = it == keys.end() ? keys.back() : *it;
            const int a = it == keys.begin() ? keys.front() : *(it - 1);
            visit(a, b, f);
        }
    });
}

void Reconstruction::measure(std::span<const int> keySpan, std::vector<double>& sums, std::vector<double>& worst) const
{
    const int frames = m_motion.frameCount();
    sums.assign(std::max(frames, 0), 0.0);
    worst.assign(std::max(frames, 0), 0.0);
    if (frames == 0 || m_points == 0)
        return;
    const std::vector<int> keys = normalizedKeys(keySpan, frames);
    if (keys.empty()) {
        const auto rest = forwardKinematics(m_motion.skeleton(), m_motion.restPose());
        for (int f = 0; f < frames; ++f) {
            for (int p = 0; p < m_points; ++p) {
                const double d = (rest[p] - m_positions[size_t(f) * m_points + p]).norm();
                sums[f] += d;
                worst[f] = std::max(worst[f], d);
            }
        }
        return;
    }
    // Outside the key range the nearest key holds.
    auto held = [&](int key, int f) { sums[f] = frameError(key, key, f, &worst[f]); };
    runtime::parallelFor(frames, runtime::grainFor(frames, kCostPerPoint * m_points), [&](long from, long to) {
        // This piece's frames: the held ones before the first key and after
        // the last, and its share of the segments in between.
        const int begin = int(from), end = int(to);
        for (int f = begin; f < std::min(end, keys.front()); ++f)
            held(keys.front(), f);
        for (int f = std::max(begin, keys.back() + 1); f < end; ++f)
            held(keys.back(), f);
        auto it = std::upper_bound(keys.begin(), keys.end(), begin);
        for (auto k = it == keys.begin() ? it : it - 1; k + 1 < keys.end() && *k < end; ++k)
            scanSegment(*k, *(k + 1), ClippedVisit{begin, end, [&](int f, double sum, double w) {
                                                       sums[f] = sum;
                                                       worst[f] = w;
                                                   }});
    });
}

ReconstructionError Reconstruction::error(std::span<const int> keys) const
{
    ReconstructionError result;
    const int frames = m_motion.frameCount();
    if (frames == 0 || m_points == 0)
        return result;
    std::vector<double> sums, worst;
    measure(keys, sums, worst);
    double total = 0.0;
    for (int f = 0; f < frames; ++f) {
        total += sums[f];
        if (result.worstFrame < 0 || worst[f] * m_percentPerUnit > result.max) {
            result.max = worst[f] * m_percentPerUnit;
            result.worstFrame = f;
        }
    }
    result.mean = total * m_percentPerUnit / (double(frames) * m_points);
    return result;
}

std::vector<double> Reconstruction::frameErrors(std::span<const int> keys) const
{
    std::vector<double> sums, worst;
    measure(keys, sums, worst);
    const double scale = m_points > 0 ? m_percentPerUnit / m_points : 0.0;
    for (double& v : sums)
        v *= scale;
    return sums;
}

Motion Reconstruction::rebuild(std::span<const int> keySpan) const
{
    Motion out = m_motion;
    const int frames = m_motion.frameCount();
    const std::vector<int> keys = normalizedKeys(keySpan, frames);
    if (frames == 0)
        return out;
    if (keys.empty()) {
        const Pose rest = m_motion.restPose();
        for (int f = 0; f < frames; ++f)
            out.setPose(f, rest);
        return out;
    }
    forEachSegment(
        keys, [&](int a, int b, int f) { rebuildFrame(a, b, f, out.frameRotations(f), out.frameTranslations(f)); });
    return out;
}

ReconstructionError Reconstruction::evaluate(const Motion& motion, std::span<const int> keys)
{
    return Reconstruction(motion).error(keys);
}

}  // namespace kinema
