// The pose tree editor's automatic layout (views/treelayout.h) beside
// Graphviz's dot laying out the same tree in the same run: the well-kept
// general-graph layout the issue names, here as `dot -Tplain`, a subprocess
// timed from outside (its process start is shown on its own).

#include "benchsupport.h"

#include <views/treelayout.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

namespace kinema::bench {

namespace {

// The boxes the editor draws: one line of a node's name, 7 px a character
// and 8 px of padding each side.
constexpr double kBoxHeight = 28.0;
double boxWidth(size_t nameLength)
{
    return 16.0 + 7.0 * static_cast<double>(nameLength);
}

// A tree as users grow them: a random node that has none yet gets 1 to 8
// children, names of 4 to 20 characters.
TreeLayoutInput realisticTree(int nodes, unsigned seed)
{
    std::mt19937 rng(seed);
    TreeLayoutInput tree;
    const auto n = static_cast<size_t>(nodes);
    tree.parent.assign(n, -1);
    tree.children.resize(n);
    tree.root = 0;
    std::vector<int> childless{0};
    int next = 1;
    while (next < nodes && !childless.empty()) {
        const size_t pick = std::uniform_int_distribution<size_t>(0, childless.size() - 1)(rng);
        const int parent = childless[pick];
        childless[pick] = childless.back();
        childless.pop_back();
        const int fanOut = std::uniform_int_distribution<int>(1, 8)(rng);
        for (int k = 0; k < fanOut && next < nodes; ++k, ++next) {
            tree.parent[static_cast<size_t>(next)] = parent;
            tree.children[static_cast<size_t>(parent)].push_back(next);
            childless.push_back(next);
        }
    }
    std::uniform_int_distribution<size_t> nameLength(4, 20);
    for (size_t v = 0; v < n; ++v)
        tree.width.push_back(boxWidth(nameLength(rng)));
    tree.height.assign(n, kBoxHeight);
    return tree;
}

// The same boxes and gaps for dot, in inches (72 points). Edges point down,
// parent to child, so dot ranks the root first; ordering=out keeps the
// children's order. Empty labels: dot places fixed boxes and measures no text,
// as the tidy layout does.
std::string dotText(const TreeLayoutInput& tree, const TreeLayoutOptions& options)
{
    std::ostringstream out;
    out << "digraph tree {\n  graph [ordering=out, nodesep=" << options.siblingGap / 72.0
        << ", ranksep=" << options.levelGap / 72.0 << "];\n  node [shape=box, fixedsize=true, label=\"\"];\n";
    for (size_t v = 0; v < tree.parent.size(); ++v)
        out << "  n" << v << " [width=" << tree.width[v] / 72.0 << ", height=" << tree.height[v] / 72.0 << "];\n";
    for (size_t v = 0; v < tree.parent.size(); ++v)
        for (int c : tree.children[v])
            out << "  n" << v << " -> n" << c << ";\n";
    out << "}\n";
    return out.str();
}

// One dot run's wall time and its drawing's size in points; seconds < 0 when
// dot is missing or failed (its plain output ends with "stop").
struct DotRun {
    double seconds = -1.0;
    double width = 0.0, height = 0.0;
};

DotRun runDot(const std::string& path, int repeats)
{
    DotRun run;
    ChildResult child;
    const double seconds = bestOf(repeats, [&] { child = runChild({"dot", "-Tplain", path}); });
    const size_t stop = child.output.rfind("stop");
    if (stop == std::string::npos || stop + 6 < child.output.size())
        return run;
    double scale = 0.0;
    if (std::sscanf(child.output.c_str(), "graph %lf %lf %lf", &scale, &run.width, &run.height) != 3)
        return run;
    run.width *= 72.0;
    run.height *= 72.0;
    run.seconds = seconds;
    return run;
}

struct Extent {
    double width = 0.0, height = 0.0;
};

Extent extentOf(const TreeLayoutInput& tree, const std::vector<TreeLayoutBox>& boxes)
{
    Extent extent;
    for (size_t v = 0; v < boxes.size(); ++v) {
        extent.width = std::max(extent.width, boxes[v].x + tree.width[v]);
        extent.height = std::max(extent.height, boxes[v].y + tree.height[v]);
    }
    return extent;
}

std::string writeFile(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

}  // namespace

void runLayoutBench()
{
    printHeading("posetree: node graph layout (tidy tree, Buchheim-Juenger-Leipert)");
    const TreeLayoutOptions options;
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("kinema-bench-layout-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);

    const TreeLayoutInput small = realisticTree(1000, 1);
    std::vector<TreeLayoutBox> boxes;
    const double seconds = bestOf(20, [&] { boxes = layoutTree(small, options); });
    const Extent ours = extentOf(small, boxes);

    const DotRun start = runDot(writeFile(folder / "one.dot", dotText(realisticTree(1, 1), options)), 3);
    const DotRun dot = runDot(writeFile(folder / "tree1000.dot", dotText(small, options)), 3);
    char peers[240];
    if (dot.seconds < 0.0 || start.seconds < 0.0)
        std::snprintf(peers, sizeof peers, "dot -Tplain: not installed or failed (tools/dev deps installs graphviz)");
    else
        std::snprintf(peers, sizeof peers,
                      "dot -Tplain %s (its start alone %s); drawings %.0f x %.0f, dot's %.0f x %.0f "
                      "(its parents off their children's middle)",
                      kinema::bench::seconds(dot.seconds).c_str(), kinema::bench::seconds(start.seconds).c_str(),
                      ours.width, ours.height, dot.width, dot.height);
    printRow(BenchRow::atMost("auto layout, 1,000 nodes", {seconds, Unit::FineSeconds}, 0.2, peers));

    // Linear: the same work a node at any size; a node costs more only as
    // its records leave the cache. dot grows about as n^2 from 1,000 to
    // 4,000 nodes (network simplex ranking and ordering), so it is shown on
    // 4,000, once: 100,000 would take it some 25 minutes.
    const TreeLayoutInput large = realisticTree(100000, 2);
    const double largeSeconds = bestOf(3, [&] { boxes = layoutTree(large, options); });
    const DotRun dotMedium = runDot(writeFile(folder / "tree4000.dot", dotText(realisticTree(4000, 3), options)), 1);
    std::snprintf(peers, sizeof peers, "%.0f ns a node (1,000 nodes: %.0f ns); dot -Tplain on 4,000 nodes %s",
                  largeSeconds / 1e5 * 1e9, seconds / 1e3 * 1e9,
                  dotMedium.seconds < 0.0 ? "failed" : kinema::bench::seconds(dotMedium.seconds).c_str());
    printRow(BenchRow::shown("auto layout, 100,000 nodes", format({largeSeconds, Unit::Seconds}), peers));
    std::filesystem::remove_all(folder);
}

}  // namespace kinema::bench
