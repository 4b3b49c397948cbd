#pragma once

#include <analysis/analysisexport.h>
#include <motion/motion.h>

#include <Eigen/Geometry>

#include <functional>
#include <span>
#include <vector>

namespace kinema {

// Rebuild error of a key frame set, in percent of Skeleton::height().
struct ReconstructionError {
    double mean = 0.0;  // over every frame x every joint and end site (key frames count, with 0)
    double max = 0.0;   // worst single point of any frame
    int worstFrame = -1;
};

// The one definition of reconstruction error used everywhere (CLI, bench,
// optimisers, tests): every frame is rebuilt from the key frames around it by
// slerp of the local joint rotations and linear interpolation of the
// translation channels, then forward kinematics; the error of a frame is the
// world distance of each joint and end site to the original.
//
// Key frames are sorted and deduplicated first; indices out of range are
// dropped. Frames before the first key or after the last hold that key (the
// extractors always include both ends, so this only matters for user sets).
// With no key at all every point counts as an error against the rest pose.
// A skeleton of zero height gives errors in skeleton units instead of percent.
//
// The object keeps a reference to the motion and its world positions, so the
// optimisers can ask for many segment costs without recomputing the original.
class KINEMA_ANALYSIS_EXPORT Reconstruction {
public:
    explicit Reconstruction(const Motion& motion);
    // `positions`: world positions of every frame (forwardKinematicsAll), reused.
    Reconstruction(const Motion& motion, std::vector<Eigen::Vector3d> positions);

    const Motion& motion() const { return m_motion; }
    std::span<const Eigen::Vector3d> originalPositions() const { return m_positions; }
    int pointCount() const { return m_points; }
    // Divisor from a sum of point distances to percent of height per point.
    double percentPerUnit() const { return m_percentPerUnit; }

    // Channels of `frame` rebuilt from key frames a <= frame <= b (a == b holds a).
    void rebuildFrame(int a, int b, int frame, std::span<Eigen::Quaterniond> rotations,
                      std::span<Eigen::Vector3d> translations) const;
    // World positions (joints then end sites, pointCount() of them) of the pose
    // rebuilt at fraction t in [0, 1] of the way from key a to key b. The
    // optimisers probe the rebuilt path between frames with it (t = 1/2 is fast:
    // slerp there is a normalised sum).
    void rebuiltPositions(int a, int b, double t, std::span<Eigen::Vector3d> positions) const;

    // Sum over joints and end sites of the world distance of `frame` rebuilt
    // between keys a and b, in skeleton units. `maxDistance` receives the worst point.
    // (One frame on its own: equal to the segment scans below to ~1e-12.)
    double frameError(int a, int b, int frame, double* maxDistance = nullptr) const;
    // Sum of frameError over the frames strictly between a and b (what a key
    // pair costs; the key frames themselves are exact). Skeleton units.
    double segmentCost(int a, int b) const;
    // Same, and the worst point distance in the segment.
    double segmentCost(int a, int b, double& maxDistance) const;

    // Mean and max error of a key set, in percent of height. Uses both cores.
    ReconstructionError error(std::span<const int> keys) const;
    // Per-frame mean point error (percent of height) of a key set.
    std::vector<double> frameErrors(std::span<const int> keys) const;
    // The rebuilt motion itself.
    Motion rebuild(std::span<const int> keys) const;

    // Convenience: one-off evaluation.
    static ReconstructionError evaluate(const Motion& motion, std::span<const int> keys);

    // Sorted, unique, in-range copy of a key set (what every function above uses).
    static std::vector<int> normalizedKeys(std::span<const int> keys, int frameCount);

private:
    void measure(std::span<const int> keys, std::vector<double>& sums, std::vector<double>& worst) const;
    template <typename PerFrame> void scanSegment(int a, int b, PerFrame&& perFrame) const;
    template <typename Visit> void forEachSegment(const std::vector<int>& keys, Visit&& visit) const;

    // Forward kinematics over a flat copy of the skeleton, reused for every
    // rebuilt frame (the single-frame forwardKinematics rebuilds its plan per call).
    struct FkNode {
        int parent;
        int slot;
        Eigen::Vector3d offset;
    };
    void runFk(const Eigen::Quaterniond* rotations, const Eigen::Vector3d* translations, Eigen::Vector3d* positions,
               Eigen::Quaterniond* global) const;

    const Motion& m_motion;
    std::vector<FkNode> m_fkJoints;
    std::vector<FkNode> m_fkSites;
    std::vector<Eigen::Vector3d> m_positions;
    int m_points = 0;
    double m_percentPerUnit = 1.0;
};

}  // namespace kinema
