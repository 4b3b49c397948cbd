// The analysis targets on the long clip, and the key pose quality check:
// simplify against evenly spaced frames and against the exact optimum.

#include "benchsupport.h"

#include <analysis/keyposeextractor.h>
#include <analysis/posefeatures.h>
#include <analysis/reconstruction.h>
#include <analysis/timewarp.h>
#include <formats/bvhreader.h>
#include <motion/forwardkinematics.h>

#include <chrono>
#include <cstdio>

namespace kinema::bench {

namespace {

std::string percentPair(const ReconstructionError& e)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.3f / %.3f", e.mean, e.max);
    return text;
}

void runSpeed(const Motion& motion)
{
    printHeading("analysis on the long clip (49,060 frames, 31 joints + 7 end sites)");
    std::vector<Eigen::Vector3d> positions;
    const double fk = bestOf(5, [&] { positions = forwardKinematicsAll(motion); });
    // A kept buffer is how the editor calls it (the positions cache lives on);
    // a fresh vector adds the first-touch page faults of 45 MB to the figure.
    const double fkKept = bestOf(5, [&] { forwardKinematicsRange(motion, 0, motion.frameCount(), positions); });
    printRow(BenchRow::atMost("forward kinematics, every frame", {fkKept, Unit::Seconds}, 0.020,
                              "into a new vector: " + seconds(fk)));

    KeyPoseOptions features;
    features.target = KeyPoseTarget::ratio(0.05);
    std::vector<int> keys;
    const double featureTime = bestOf(3, [&] { keys = KeyPoseExtractor::features(motion, features); });
    printRow(BenchRow::atMost("17-feature key poses (5%, FK included)", {featureTime, Unit::Seconds}, 0.050,
                              std::to_string(keys.size()) + " key poses"));

    KeyPoseOptions simplify;
    simplify.target = KeyPoseTarget::ratio(0.10);
    const double simplifyTime = bestOf(2, [&] { keys = KeyPoseExtractor::simplify(motion, simplify); });
    printRow(BenchRow::atMost("curve simplification to 10%", {simplifyTime, Unit::Seconds}, 0.5,
                              std::to_string(keys.size()) + " key poses"));

    const auto allFeatures = PoseFeatures::compute(motion);
    const std::span<const PoseFeatureVector> a(allFeatures.data(), 2000);
    const std::span<const PoseFeatureVector> b(allFeatures.data() + 2000, 2000);
    TimeWarp::Result warp;
    const double dtw = bestOf(5, [&] { warp = TimeWarp::align(a, b); });
    printRow(BenchRow::atMost("DTW 2,000 x 2,000 frames (no band)", {dtw, Unit::Seconds}, 0.030,
                              std::to_string(warp.path.size()) + " path steps"));
    TimeWarp::Options banded;
    banded.band = 100;
    const double dtwBand = bestOf(5, [&] { warp = TimeWarp::align(a, b, banded); });
    printRow(BenchRow::shown("DTW 2,000 x 2,000 frames (band 100)", seconds(dtwBand)));
}

void runQuality()
{
    printHeading("simplify at 5% key frames: rebuild error mean / max, % of skeleton height");
    std::printf("%-34s %6s %-18s %-18s %-18s %-10s %-10s %s\n", "clip", "keys", "simplify", "evenly spaced",
                "optimum (DP)", "vs even", "vs optimum", "DP time");
    const char* clips[] = {"walk_cmu_05_01.bvh",         "run_cmu_02_03_iclone.bvh",       "jump_cmu_01_01.bvh",
                           "punch_cmu_02_05_iclone.bvh", "armgesture_cmu_02_10_iclone.bvh", "dance_cmu_05_02.bvh",
                           "long_basketball_cmu_06_13.bvh", "walk_cmu_131_01_3dsmax.bvh",
                           "runleap_cmu_49_04_makehuman.bvh"};
    for (const char* clip : clips) {
        const Motion motion = BvhReader::readFile(dataPath(std::string("mocap/") + clip));
        const Reconstruction reconstruction(motion);
        const int count = KeyPoseExtractor::countForRatio(motion.frameCount(), 0.05);
        KeyPoseOptions options;
        options.target = KeyPoseTarget::count(count);
        const ReconstructionError simplified = reconstruction.error(KeyPoseExtractor::simplify(motion, options));
        const ReconstructionError even =
            reconstruction.error(KeyPoseExtractor::evenlySpaced(motion.frameCount(), count));
        const auto start = std::chrono::steady_clock::now();
        const KeyPoseExtractor::Optimum optimum = KeyPoseExtractor::optimal(motion, count);
        const std::chrono::duration<double> dpTime = std::chrono::steady_clock::now() - start;
        std::string optimumText = "n/a", vsOptimum = "n/a";
        bool withinTenPercent = true;
        if (!optimum.frames.empty()) {
            const ReconstructionError best = reconstruction.error(optimum.frames);
            optimumText = percentPair(best);
            char text[32];
            std::snprintf(text, sizeof text, "%.3f", best.mean > 0 ? simplified.mean / best.mean : 1.0);
            vsOptimum = text;
            withinTenPercent = simplified.mean <= 1.10 * best.mean + 1e-12;
        }
        char vsEven[32];
        std::snprintf(vsEven, sizeof vsEven, "%.3f", even.mean > 0 ? simplified.mean / even.mean : 1.0);
        const bool notWorse = simplified.mean <= even.mean + 1e-12 && simplified.max <= even.max + 1e-12;
        std::printf("%-34s %6d %-18s %-18s %-18s %-10s %-10s %s%s%s\n", clip, count, percentPair(simplified).c_str(),
                    percentPair(even).c_str(), optimumText.c_str(), vsEven, vsOptimum.c_str(),
                    seconds(dpTime.count()).c_str(), notWorse ? "" : "  WORSE THAN EVEN",
                    withinTenPercent ? "" : "  MISSED (> 1.10 x optimum)");
        std::fflush(stdout);
    }
    std::printf("targets: simplify never worse than evenly spaced (mean and max); mean within 1.10 x the optimum\n");
}

}  // namespace

void runAnalysisBench()
{
    const Motion motion = BvhReader::readFile(longClipPath());
    runSpeed(motion);
    runQuality();
}

}  // namespace kinema::bench
