// The analysis commands: key poses, similarity, similar intervals, periodicity
// and time warping, each a thin layer over modules/analysis.

#include "commands.h"

#include <analysis/intervalsearch.h>
#include <analysis/keyposeextractor.h>
#include <analysis/periodicity.h>
#include <analysis/posefeatures.h>
#include <analysis/posesimilarity.h>
#include <analysis/reconstruction.h>
#include <analysis/timewarp.h>
#include <formats/motionio.h>
#include <motion/jointroles.h>

#include <QJsonArray>

#include <cstdio>
#include <optional>

namespace kinema::cli {

namespace {

// What a clip's key poses are when a command needs them and the user did not
// say: Timeline-based motion editing's feature method at one key pose in twenty frames,
// about six per gait cycle of a 120 fps walk.
constexpr KeyPoseMethod kDefaultMethod = KeyPoseMethod::Features;
constexpr double kDefaultRatio = 0.05;

QJsonArray intArray(const std::vector<int>& values)
{
    QJsonArray array;
    for (int v : values)
        array.append(v);
    return array;
}

std::string joined(const std::vector<int>& values)
{
    std::string text;
    for (size_t i = 0; i < values.size(); ++i)
        text.append(i ? " " : "").append(std::to_string(values[i]));
    return text;
}

double thresholdArgument(const CliArgs& args)
{
    const double threshold = args.number("threshold").value_or(PoseSimilarity::kDefaultThreshold);
    if (threshold < -1.0 || threshold > 1.0)
        throw UsageError("--threshold must lie in [-1, 1] (a correlation)");
    return threshold;
}

std::pair<int, int> rangeArguments(const CliArgs& args, const Motion& motion)
{
    const int from = frameArgument(args, "from", motion, "first frame");
    const int to = frameArgument(args, "to", motion, "last frame");
    if (to <= from)
        throw UsageError("--to must come after --from");
    return {from, to};
}

std::vector<int> defaultKeyPoses(const Motion& motion)
{
    Progress progress("key poses");
    KeyPoseOptions options;
    options.target = KeyPoseTarget::ratio(kDefaultRatio);
    options.progress = progress.callback();
    return KeyPoseExtractor::extract(motion, kDefaultMethod, options);
}

}  // namespace

int runKeyPoses(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    args.exclusive({"ratio", "count", "tolerance"});
    const std::string methodText = args.value("method").value_or("features");
    const bool uniform = methodText == "uniform";  // the evenly spaced baseline, for comparisons
    const auto method = KeyPoseExtractor::methodFromName(methodText);
    if (!method && !uniform)
        throw UsageError("--method must be features, simplify, cluster or uniform, not '" + methodText + "'");

    KeyPoseOptions options;
    options.target = KeyPoseTarget::ratio(kDefaultRatio);
    if (const auto ratio = args.number("ratio")) {
        if (*ratio <= 0.0 || *ratio > 1.0)
            throw UsageError("--ratio must lie in (0, 1]");
        options.target = KeyPoseTarget::ratio(*ratio);
    } else if (const auto count = args.integer("count")) {
        if (*count < 1)
            throw UsageError("--count must be at least 1");
        options.target = KeyPoseTarget::count(*count);
    } else if (const auto tolerance = args.number("tolerance")) {
        if (*tolerance <= 0.0)
            throw UsageError("--tolerance must be positive (percent of the skeleton height)");
        if (uniform)
            throw UsageError("--method uniform takes --ratio or --count");
        options.target = KeyPoseTarget::tolerance(*tolerance);
    }

    const Motion motion = loadMotion(args.positional(0, "FILE"), args);
    std::vector<int> frames;
    {
        Progress progress("key poses");
        options.progress = progress.callback();
        if (uniform) {
            const int count = options.target.kind == KeyPoseTarget::Kind::Ratio
                                  ? KeyPoseExtractor::countForRatio(motion.frameCount(), options.target.value)
                                  : static_cast<int>(options.target.value);
            frames = KeyPoseExtractor::evenlySpaced(motion.frameCount(), count);
        } else {
            frames = KeyPoseExtractor::extract(motion, *method, options);
        }
    }
    const ReconstructionError error = Reconstruction::evaluate(motion, frames);

    if (args.flag("json")) {
        printJson(QJsonObject{{"method", QString::fromStdString(methodText)},
                              {"frames", intArray(frames)},
                              {"error", QJsonObject{{"mean", error.mean}, {"max", error.max}}}});
        return kExitOk;
    }
    std::printf("%zu key poses of %d frames (%s)\n", frames.size(), motion.frameCount(), methodText.c_str());
    std::printf("frames      %s\n", joined(frames).c_str());
    std::printf("rebuild     mean %.3f%%, max %.3f%% of the skeleton height (worst at frame %d)\n", error.mean,
                error.max, error.worstFrame);
    return kExitOk;
}

int runSimilar(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    const double threshold = thresholdArgument(args);
    const Motion motion = loadMotion(args.positional(0, "FILE"), args);
    const int frame = frameArgument(args, "frame", motion, "the chosen pose");

    const PoseSimilarity similarity(PoseFeatures::compute(motion));
    const std::vector<int> keys = defaultKeyPoses(motion);
    const std::vector<int> similar = similarity.similarKeyFrames(keys, frame, threshold);

    QJsonArray list;
    for (int key : similar)
        list.append(QJsonObject{{"frame", key}, {"similarity", similarity.similarity(frame, key)}});
    if (args.flag("json")) {
        printJson(
            QJsonObject{{"frame", frame}, {"threshold", threshold}, {"keyPoses", intArray(keys)}, {"similar", list}});
        return kExitOk;
    }
    std::printf("%zu of %zu key poses are similar to frame %d (correlation >= %.2f)\n", similar.size(), keys.size(),
                frame, threshold);
    for (int key : similar)
        std::printf("  frame %6d  similarity %.3f\n", key, similarity.similarity(frame, key));
    return kExitOk;
}

int runIntervals(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    const double threshold = thresholdArgument(args);
    const Motion motion = loadMotion(args.positional(0, "FILE"), args);
    const auto [from, to] = rangeArguments(args, motion);

    const PoseSimilarity similarity(PoseFeatures::compute(motion));
    const std::vector<int> keys = defaultKeyPoses(motion);
    const IntervalSearch::Result result =
        IntervalSearch::searchSimilarIntervals(similarity, keys, from, to, IntervalSearchOptions{threshold});

    QJsonArray intervals;
    for (const KeyInterval& interval : result.intervals)
        intervals.append(QJsonObject{{"from", interval.firstFrame}, {"to", interval.lastFrame}});
    if (args.flag("json")) {
        printJson(QJsonObject{
            {"selection", QJsonObject{{"from", result.selection.firstFrame}, {"to", result.selection.lastFrame}}},
            {"threshold", threshold},
            {"keyPoses", intArray(keys)},
            {"intervals", intervals}});
        return kExitOk;
    }
    std::printf("selection   frames %d..%d (snapped to key poses)\n", result.selection.firstFrame,
                result.selection.lastFrame);
    std::printf("%zu similar intervals\n", result.intervals.size());
    for (const KeyInterval& interval : result.intervals)
        std::printf("  frames %6d..%d\n", interval.firstFrame, interval.lastFrame);
    return kExitOk;
}

int runPeriod(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    const std::string partName = args.value("part").value_or("all");
    const auto part = bodyPartFromName(partName);
    if (!part && partName != "all")
        throw UsageError("--part must be all, head, torso, left-arm, right-arm, left-leg, right-leg, upper-body or "
                         "lower-body, not '" +
                         partName + "'");
    const Motion motion = loadMotion(args.positional(0, "FILE"), args);
    const auto [from, to] = rangeArguments(args, motion);

    const JointMask mask = part ? motion.skeleton().bodyPartMask(*part) : JointMask::all(motion.jointCount());
    if (mask.empty())
        throw UsageError("this skeleton has no " + partName + ": its joint roles were not found");
    const PeriodEstimate estimate = Periodicity::estimate(motion, from, to, mask);

    if (args.flag("json")) {
        QJsonObject o{{"from", from},
                      {"to", to},
                      {"part", QString::fromStdString(partName)},
                      {"confidence", estimate.confidence}};
        o["period"] = estimate.found ? QJsonValue(estimate.period) : QJsonValue(QJsonValue::Null);
        o["seconds"] = estimate.found ? QJsonValue(estimate.period * motion.frameTime()) : QJsonValue(QJsonValue::Null);
        printJson(o);
        return kExitOk;
    }
    if (estimate.found)
        std::printf("%s repeats every %.1f frames (%.3f s), confidence %.2f\n", partName.c_str(), estimate.period,
                    estimate.period * motion.frameTime(), estimate.confidence);
    else
        std::printf("%s: no period in frames %d..%d (best confidence %.2f)\n", partName.c_str(), from, to,
                    estimate.confidence);
    return kExitOk;
}

int runTimeWarp(const CliArgs& args)
{
    args.expectPositionals(6, 6);
    const Motion a = readClip(args.positional(0, "FILE_A"), args);
    const Motion b = readClip(args.positional(3, "FILE_B"), args);
    auto frame = [&](size_t index, const Motion& motion, const char* what) {
        const int f = CliArgs::parseInteger(args.positional(index, what), what);
        if (f < 0 || f >= motion.frameCount())
            throw UsageError(std::string(what) + " " + std::to_string(f) + " is outside its clip (frames 0.." +
                             std::to_string(motion.frameCount() - 1) + ")");
        return f;
    };
    const int a0 = frame(1, a, "A0"), a1 = frame(2, a, "A1");
    const int b0 = frame(4, b, "B0"), b1 = frame(5, b, "B1");
    if (a1 <= a0 || b1 <= b0)
        throw UsageError("each range must end after it starts");
    TimeWarp::Options options;
    if (const auto band = args.integer("band")) {
        if (*band < 1)
            throw UsageError("--band must be at least 1 frame");
        options.band = *band;
    }
    const TimeWarp::Result result = TimeWarp::align(a, a0, a1, b, b0, b1, options);

    if (args.flag("json")) {
        QJsonArray path;
        for (const auto& [i, j] : result.path)
            path.append(QJsonArray{a0 + i, b0 + j});
        QJsonArray warp;
        for (double t : result.aTimeOfB)
            warp.append(a0 + t);
        printJson(QJsonObject{{"cost", result.cost},
                              {"meanCost", result.meanCost},
                              {"band", result.band},
                              {"path", path},
                              {"warp", warp}});
        return kExitOk;
    }
    std::printf("aligned A %d..%d with B %d..%d: %zu path steps, mean cost %.4f%s\n", a0, a1, b0, b1,
                result.path.size(), result.meanCost,
                result.band >= 0 ? (", band " + std::to_string(result.band)).c_str() : "");
    std::printf("B frame -> A time\n");
    const int step = std::max(1, static_cast<int>(result.aTimeOfB.size() / 20));
    for (size_t j = 0; j < result.aTimeOfB.size(); j += step)
        std::printf("  %6zu -> %.2f\n", b0 + j, a0 + result.aTimeOfB[j]);
    return kExitOk;
}

}  // namespace kinema::cli
