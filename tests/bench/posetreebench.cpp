// Pose tree figures: a 5,000-frame embedded clip (beside a plain LU solve of
// the same RBF system), reading tree files of up to 100,000 nodes, and the
// rebuild table of the experiment of Spatial keyframes with mocap (§IV) on
// every shipped clip, every layout of the keys.

#include "benchsupport.h"

#include <analysis/keyposeextractor.h>
#include <analysis/reconstruction.h>
#include <formats/bvhreader.h>
#include <posetree/motionembedding.h>
#include <posetree/posetreefile.h>
#include <synthesis/poseencoding.h>

#include <QByteArray>
#include <QJsonDocument>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace kinema::bench {

namespace {

double since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SpatialPoseTree treeWith(const Motion& motion, const std::string& path)
{
    SpatialPoseTree tree(motion.skeleton());
    tree.setFrameTime(motion.frameTime());
    tree.addClip(PoseTreeClip{path, std::make_shared<const Motion>(motion)});
    return tree;
}

// The eq. 1 system of a node from scratch with a pivoted LU: the peer of the
// interpolator the tree solves with.
double plainLuSeconds(const SpatialPoseTree& tree, PoseTreeNodeId id)
{
    const PoseTreeNode* node = tree.node(id);
    const int n = static_cast<int>(node->targets.size());
    const int dims = node->dims;
    const PoseEncoding encoding(tree.skeleton(), *node->targets.front().pose);
    const int size = n + dims + 1;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(size, encoding.size());
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd ci = node->targets[static_cast<size_t>(i)].at.head(dims);
        for (int j = 0; j < n; ++j)
            a(i, j) = (ci - node->targets[static_cast<size_t>(j)].at.head(dims)).norm();
        a(i, n) = a(n, i) = 1.0;
        for (int d = 0; d < dims; ++d)
            a(i, n + 1 + d) = a(n + 1 + d, i) = ci[d];
        b.row(i) = encoding.encode(*node->targets[static_cast<size_t>(i)].pose).transpose();
    }
    const auto start = std::chrono::steady_clock::now();
    const Eigen::MatrixXd w = a.partialPivLu().solve(b);
    const double seconds = since(start);
    if (!w.allFinite())
        std::printf("  (plain LU gave non-finite weights)\n");
    return seconds;
}

void embeddingBench()
{
    printHeading("posetree: motion embedding");
    const Motion longClip = BvhReader::readFile(longClipPath());
    const Motion motion = longClip.slice(0, std::min(5000, longClip.frameCount()));
    for (auto layout : {EmbeddingOptions::Layout::Pca2, EmbeddingOptions::Layout::Pca3}) {
        SpatialPoseTree tree = treeWith(motion, "long.bvh");
        EmbeddingOptions options;
        options.layout = layout;
        int reports = 0;
        options.progress = [&](double) {
            ++reports;
            return true;
        };
        PoseTreeNodeId id = kNoPoseTreeNode;
        const auto start = std::chrono::steady_clock::now();
        const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id);
        const double seconds = since(start);
        if (!error.empty()) {
            std::printf("embedding failed: %s\n", error.c_str());
            return;
        }
        const auto playStart = std::chrono::steady_clock::now();
        const Motion played = tree.play(id);
        const double playSeconds = since(playStart);
        const ReconstructionError exact = compareMotions(motion, 0, played);
        const double lu = plainLuSeconds(tree, id);
        char peers[200];
        std::snprintf(peers, sizeof peers, "plain LU solve alone %s; play %s, max error %.1e%%",
                      kinema::bench::seconds(lu).c_str(), kinema::bench::seconds(playSeconds).c_str(), exact.max);
        const std::string name =
            std::string("embed 5,000 frames, ") + (layout == EmbeddingOptions::Layout::Pca2 ? "pca2" : "pca3");
        printRow(BenchRow::atMost(name, {seconds, Unit::Seconds}, 3.0, peers));
        // A long embedding must say how far it is.
        printRow(BenchRow::atLeast("  progress reports", {double(reports), Unit::Count}, 3.0));
    }
}

struct RebuildClip {
    const char* file;
    int frames;  // 0: all
};

struct RebuildLayout {
    SpatialKeyframeOptions::Layout layout;
    ProjectionMethod projection;
    const char* name;
};

// Every layout of the keys with every placement of the in-betweens, beside
// slerp from the same keys. The line's segment column is the node's blend
// with the plane taken out: in 1D the eq. 1 interpolant is piecewise linear
// between neighbouring keys, so that is the slerp rebuild up to normalised
// lerp against slerp and the encoding's signs; what a layout adds on top of
// it is the plane's.
void rebuildTable()
{
    printHeading("posetree: spatial keyframes rebuild (keys: simplify at 10%)");
    std::printf("long_basketball: its first 1,500 frames (the whole clip takes minutes per projection)\n");
    std::printf("mean / max error, percent of the skeleton height; x = mean over the slerp rebuild's mean, then max "
                "over its max\n");
    std::printf("spiral: the default layout; line: the keys by frame number; force..pca: the plain projections\n");
    std::printf("%-32s %-7s %-15s %-26s %-26s %-26s\n", "clip", "layout", "slerp", "fitted (default)", "segment (time)",
                "lamp (plain)");
    const RebuildClip clips[] = {
        {"walk_cmu_05_01.bvh", 0},
        {"run_cmu_02_03_iclone.bvh", 0},
        {"jump_cmu_01_01.bvh", 0},
        {"punch_cmu_02_05_iclone.bvh", 0},
        {"armgesture_cmu_02_10_iclone.bvh", 0},
        {"dance_cmu_05_02.bvh", 0},
        {"long_basketball_cmu_06_13.bvh", 1500},
        {"walk_cmu_131_01_3dsmax.bvh", 0},
        {"runleap_cmu_49_04_makehuman.bvh", 0},
    };
    using Layout = SpatialKeyframeOptions::Layout;
    const RebuildLayout layouts[] = {
        {Layout::Spiral, ProjectionMethod::Force, "spiral"},    {Layout::TimeLine, ProjectionMethod::Force, "line"},
        {Layout::Projection, ProjectionMethod::Force, "force"}, {Layout::Projection, ProjectionMethod::Mds, "mds"},
        {Layout::Projection, ProjectionMethod::Lamp, "lamp"},   {Layout::Projection, ProjectionMethod::Pca, "pca"},
    };
    double worstMean = 0.0, worstMax = 0.0, worstProjectionMean = 0.0;
    int withinBounds = 0;
    for (const RebuildClip& clip : clips) {
        Motion motion = BvhReader::readFile(dataPath(std::string("mocap/") + clip.file));
        if (clip.frames > 0 && clip.frames < motion.frameCount())
            motion = motion.slice(0, clip.frames);
        KeyPoseOptions keyOptions;
        keyOptions.target = KeyPoseTarget::ratio(0.1);
        const std::vector<int> keys = KeyPoseExtractor::simplify(motion, keyOptions);
        const ReconstructionError slerp = Reconstruction::evaluate(motion, keys);
        for (const RebuildLayout& layout : layouts) {
            char cells[3][64];
            int column = 0;
            for (auto mode : {SpatialKeyframeOptions::InBetween::Fitted, SpatialKeyframeOptions::InBetween::Segment,
                              SpatialKeyframeOptions::InBetween::Lamp}) {
                SpatialPoseTree tree = treeWith(motion, clip.file);
                SpatialKeyframeOptions options;
                options.keys = KeyPoseMethod::Simplify;
                options.ratio = 0.1;
                options.layout = layout.layout;
                options.projection = layout.projection;
                options.inBetween = mode;
                PoseTreeNodeId id = kNoPoseTreeNode;
                const std::string error = buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id);
                if (!error.empty()) {
                    std::snprintf(cells[column++], sizeof cells[0], "failed");
                    std::printf("  %s: %s\n", clip.file, error.c_str());
                    continue;
                }
                const ReconstructionError e = compareMotions(motion, 0, tree.play(id));
                const double meanRatio = slerp.mean > 0.0 ? e.mean / slerp.mean : 0.0;
                const double maxRatio = slerp.max > 0.0 ? e.max / slerp.max : 0.0;
                if (mode == SpatialKeyframeOptions::InBetween::Fitted && layout.layout == Layout::Spiral) {
                    worstMean = std::max(worstMean, meanRatio);
                    worstMax = std::max(worstMax, maxRatio);
                    withinBounds += meanRatio <= 1.5 && maxRatio <= 2.0;
                }
                if (mode == SpatialKeyframeOptions::InBetween::Fitted && layout.layout == Layout::Projection)
                    worstProjectionMean = std::max(worstProjectionMean, meanRatio);
                std::snprintf(cells[column++], sizeof cells[0], "%.2f / %.2f  %.2fx %.2fx", e.mean, e.max, meanRatio,
                              maxRatio);
            }
            char slerpCell[64];
            std::snprintf(slerpCell, sizeof slerpCell, "%.2f / %.2f", slerp.mean, slerp.max);
            std::printf("%-32s %-7s %-15s %-26s %-26s %-26s\n", clip.file, layout.name, slerpCell, cells[0], cells[1],
                        cells[2]);
            std::fflush(stdout);
        }
    }
    char projections[96];
    std::snprintf(projections, sizeof projections, "the plain projections, fitted: worst mean %.2fx",
                  worstProjectionMean);
    printRow(BenchRow::atLeast("rebuild, default: clips within 1.5x slerp mean, 2x max",
                               {double(withinBounds), Unit::Count}, 7, "of 9"));
    printRow(BenchRow::atMost("rebuild, default: worst mean / slerp mean", {worstMean, Unit::Ratio}, 1.5, projections));
    printRow(BenchRow::atMost("rebuild, default: worst max / slerp max", {worstMax, Unit::Ratio}, 2.0));
}

// The product's location suggestion (the swarm of §3.1 through the tree:
// one particle per target, batches blended in single precision, the answer
// measured again in double) on a node of 200 targets, the first 200 frames
// of the long clip embedded by PCA, for a pose from elsewhere in the clip.
void suggestionBench()
{
    printHeading("posetree: location suggestion");
    const Motion longClip = BvhReader::readFile(longClipPath());
    const Motion motion = longClip.slice(0, std::min(2000, longClip.frameCount()));
    SpatialPoseTree tree = treeWith(motion, "long.bvh");
    EmbeddingOptions options;
    options.layout = EmbeddingOptions::Layout::Pca2;
    options.last = 199;
    PoseTreeNodeId id = kNoPoseTreeNode;
    if (const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id); !error.empty()) {
        std::printf("embedding failed: %s\n", error.c_str());
        return;
    }
    const Pose wanted = motion.pose(motion.frameCount() - 1);
    tree.poseAt(id, Eigen::Vector3d::Zero(), 0.0);  // solved before the clock starts
    LocationSuggestion suggestion;
    double best = 1e300;
    for (int repeat = 0; repeat < 3; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        suggestion = suggestLocation(tree, id, wanted, 0.0);
        best = std::min(best, since(start));
    }
    char peers[160];
    std::snprintf(peers, sizeof peers, "200 particles x 100 iterations; error %.3f%% of the height", suggestion.error);
    printRow(BenchRow::atMost("suggest a location, 200 targets (suggestLocation)", {best, Unit::Seconds}, 0.05, peers));
}

// A tree file of `nodes` nodes as the writer lays them out, ten children to
// a node, each node two targets on frames of the walk.
std::string treeText(int nodes, const std::string& clip)
{
    std::ostringstream out;
    out << "{\n  \"format\": \"kinema-posetree\",\n  \"version\": 1,\n  \"clips\": [\n    {\n      \"path\": \"" << clip
        << "\"\n    }\n  ],\n  \"root\": 0,\n  \"nodes\": [\n";
    for (int i = 0; i < nodes; ++i) {
        out << "    {\n      \"id\": " << i << ",\n      \"name\": \"n" << i << "\",\n      \"dims\": 2,\n";
        if (i * 10 + 1 < nodes) {
            out << "      \"children\": [";
            for (int c = i * 10 + 1; c <= std::min(nodes - 1, i * 10 + 10); ++c)
                out << (c > i * 10 + 1 ? ", " : "") << c;
            out << "],\n";
        }
        out << "      \"targets\": [\n        {\n          \"at\": [0, 0],\n          \"clip\": 0,\n          "
               "\"frame\": "
            << i % 300
            << "\n        },\n        {\n          \"at\": [1, 0.5],\n          \"clip\": 0,\n          "
               "\"frame\": "
            << (i + 7) % 300 << "\n        }\n      ]\n    }" << (i + 1 < nodes ? ",\n" : "\n");
    }
    out << "  ]\n}\n";
    return out.str();
}

// Reading a tree file costs what parsing its JSON costs and a little more:
// before the line index, the messages' line lookups made it grow as N^2
// (1,000 nodes 0.65 s, 4,000 nodes 7.7 s). The clip is the walk, read once
// and handed to the reader, so the figure is the tree's alone.
void treeReadBench()
{
    printHeading("posetree: reading tree files");
    const std::string clipPath = dataPath("mocap/walk_cmu_05_01.bvh");
    const auto clip = std::make_shared<const Motion>(BvhReader::readFile(clipPath));
    PoseTreeFile::ReadOptions options;
    options.loadClip = [&](const std::string&) { return clip; };
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("kinema-bench-trees-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    double small = 0.0, medium = 0.0;
    for (int nodes : {1000, 4000, 100000}) {
        const std::string text = treeText(nodes, clipPath);
        const std::string path = (folder / ("tree" + std::to_string(nodes) + ".kptree.json")).string();
        std::ofstream(path, std::ios::binary) << text;
        size_t read = 0;
        const double seconds = bestOf(3, [&] { read = PoseTreeFile::read(path, options).nodeIds().size(); });
        if (read != static_cast<size_t>(nodes)) {
            printRow(BenchRow::failed("read a 100,000-node tree", Unit::Seconds, 1.0, "read another tree"));
            break;
        }
        if (nodes == 1000)
            small = seconds;
        if (nodes == 4000)
            medium = seconds;
        if (nodes < 100000)
            continue;
        const QByteArray bytes = QByteArray::fromStdString(text);
        const double parse = bestOf(3, [&] { QJsonDocument::fromJson(bytes); });
        char peers[200];
        std::snprintf(peers, sizeof peers, "%.1f MB; QJsonDocument::fromJson alone %s; 1,000 nodes %s, 4,000 %s",
                      text.size() / 1e6, kinema::bench::seconds(parse).c_str(), kinema::bench::seconds(small).c_str(),
                      kinema::bench::seconds(medium).c_str());
        printRow(BenchRow::atMost("read a 100,000-node tree", {seconds, Unit::Seconds}, 1.0, peers));
    }
    std::filesystem::remove_all(folder);
}

}  // namespace

void runPoseTreeBench()
{
    treeReadBench();
    embeddingBench();
    suggestionBench();
    rebuildTable();
}

}  // namespace kinema::bench
