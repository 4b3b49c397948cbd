// The pose tree editor's tidy layout (views/treelayout.h): boxes that never
// overlap, children in order, parents centred, layers by depth, collapsed
// subtrees hidden, and no stack for deep trees. Pure computation: no window,
// though views' tests run on a display.

#include <views/treelayout.h>

#include "testdata.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

using namespace kinema;

namespace {

constexpr double kTolerance = 1e-6;

// A tree from its parent array (parents before children not required);
// children in node order.
TreeLayoutInput fromParents(const std::vector<int>& parent, std::vector<double> width, std::vector<double> height)
{
    TreeLayoutInput input;
    input.parent = parent;
    input.children.resize(parent.size());
    for (size_t v = 0; v < parent.size(); ++v) {
        if (parent[v] < 0)
            input.root = static_cast<int>(v);
        else
            input.children[static_cast<size_t>(parent[v])].push_back(static_cast<int>(v));
    }
    input.width = std::move(width);
    input.height = std::move(height);
    return input;
}

TreeLayoutInput uniformBoxes(const std::vector<int>& parent, double width = 80.0, double height = 30.0)
{
    return fromParents(parent, std::vector<double>(parent.size(), width), std::vector<double>(parent.size(), height));
}

enum class Shape {
    Recursive,  // each node's parent any earlier node: shallow and irregular
    Bushy,      // a random open node gets 1 to 8 children at a time
    Deep,       // each node's parent one of the last three: long chains with short branches
    Binary,     // each node's parent the one at (i - 1) / 2, children shuffled in
};

TreeLayoutInput randomTree(std::mt19937& rng, int nodes, Shape shape)
{
    std::vector<int> parent(static_cast<size_t>(nodes), -1);
    if (shape == Shape::Bushy) {
        std::vector<int> open{0};
        int next = 1;
        while (next < nodes && !open.empty()) {
            const size_t pick = std::uniform_int_distribution<size_t>(0, open.size() - 1)(rng);
            const int p = open[pick];
            open[pick] = open.back();
            open.pop_back();
            const int fanOut = std::uniform_int_distribution<int>(1, 8)(rng);
            for (int k = 0; k < fanOut && next < nodes; ++k) {
                parent[static_cast<size_t>(next)] = p;
                open.push_back(next++);
            }
        }
    } else {
        for (int v = 1; v < nodes; ++v) {
            int p = 0;
            if (shape == Shape::Recursive)
                p = std::uniform_int_distribution<int>(0, v - 1)(rng);
            else if (shape == Shape::Deep)
                p = std::max(0, v - std::uniform_int_distribution<int>(1, 3)(rng));
            else
                p = (v - 1) / 2;
            parent[static_cast<size_t>(v)] = p;
        }
    }
    std::vector<double> width(static_cast<size_t>(nodes)), height(static_cast<size_t>(nodes));
    for (int v = 0; v < nodes; ++v) {
        width[static_cast<size_t>(v)] = std::uniform_real_distribution<double>(10.0, 220.0)(rng);
        height[static_cast<size_t>(v)] = std::uniform_real_distribution<double>(16.0, 64.0)(rng);
    }
    TreeLayoutInput input = fromParents(parent, std::move(width), std::move(height));
    for (auto& children : input.children)
        std::shuffle(children.begin(), children.end(), rng);
    return input;
}

bool collapsedAt(const TreeLayoutInput& input, int v)
{
    return !input.collapsed.empty() && input.collapsed[static_cast<size_t>(v)];
}

double centreX(const TreeLayoutInput& input, const std::vector<TreeLayoutBox>& boxes, int v)
{
    return boxes[static_cast<size_t>(v)].x + input.width[static_cast<size_t>(v)] / 2.0;
}

// From the leftmost box's left edge to the rightmost box's right edge.
double drawingWidth(const TreeLayoutInput& input, const std::vector<TreeLayoutBox>& boxes)
{
    double left = 1e300, right = -1e300;
    for (size_t v = 0; v < boxes.size(); ++v) {
        if (boxes[v].visible) {
            left = std::min(left, boxes[v].x);
            right = std::max(right, boxes[v].x + input.width[v]);
        }
    }
    return right - left;
}

// The visible nodes layer by layer, each layer left to right as the tree
// orders them (preorder, children left to right).
std::vector<std::vector<int>> orderedLayers(const TreeLayoutInput& input)
{
    std::vector<std::vector<int>> layers;
    std::vector<std::pair<int, size_t>> stack{{input.root, 0}};
    while (!stack.empty()) {
        const auto [v, depth] = stack.back();
        stack.pop_back();
        if (layers.size() <= depth)
            layers.resize(depth + 1);
        layers[depth].push_back(v);
        if (collapsedAt(input, v))
            continue;
        const auto& children = input.children[static_cast<size_t>(v)];
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.emplace_back(*it, depth + 1);
    }
    return layers;
}

// Every property the layout promises, on one tree.
void checkTidy(const TreeLayoutInput& input, const std::vector<TreeLayoutBox>& boxes,
               const TreeLayoutOptions& options = {})
{
    const size_t n = input.parent.size();
    QCOMPARE(boxes.size(), n);
    const std::vector<std::vector<int>> layers = orderedLayers(input);
    std::vector<char> shown(n, 0);
    for (const auto& layer : layers)
        for (int v : layer)
            shown[static_cast<size_t>(v)] = 1;
    double left = 1e300, budget = 0.0;
    for (size_t v = 0; v < n; ++v) {
        if (boxes[v].visible != bool(shown[v]))
            QFAIL(qPrintable(QString("node %1's visible flag").arg(v)));
        if (shown[v]) {
            left = std::min(left, boxes[v].x);
            budget += input.width[v] + std::max(options.siblingGap, options.subtreeGap);
        }
    }
    QCOMPARE(boxes[static_cast<size_t>(input.root)].y, 0.0);
    QVERIFY(std::abs(left) < kTolerance);
    // Tidy: the width grows with the boxes drawn, never faster.
    const double width = drawingWidth(input, boxes);
    QVERIFY2(width <= budget + kTolerance, qPrintable(QString("width %1 over %2").arg(width).arg(budget)));
    double layerTop = 0.0;
    for (size_t d = 0; d < layers.size(); ++d) {
        double tallest = 0.0;
        for (size_t k = 0; k < layers[d].size(); ++k) {
            const int v = layers[d][k];
            const TreeLayoutBox& box = boxes[static_cast<size_t>(v)];
            if (std::abs(box.y - layerTop) > kTolerance)
                QFAIL(qPrintable(QString("node %1 in layer %2 at y %3, the layer's top is %4")
                                     .arg(v)
                                     .arg(d)
                                     .arg(box.y)
                                     .arg(layerTop)));
            tallest = std::max(tallest, input.height[static_cast<size_t>(v)]);
            if (k == 0)
                continue;
            // Left to right in the tree's order, and apart by the gap.
            const int before = layers[d][k - 1];
            const bool siblings = input.parent[static_cast<size_t>(v)] == input.parent[static_cast<size_t>(before)];
            const double gap = siblings ? options.siblingGap : options.subtreeGap;
            const double clearance =
                box.x - (boxes[static_cast<size_t>(before)].x + input.width[static_cast<size_t>(before)]);
            if (clearance < gap - kTolerance)
                QFAIL(qPrintable(QString("nodes %1 and %2 in layer %3: %4 apart, gap %5")
                                     .arg(before)
                                     .arg(v)
                                     .arg(d)
                                     .arg(clearance)
                                     .arg(gap)));
        }
        layerTop += tallest + options.levelGap;
    }
    for (size_t v = 0; v < n; ++v) {
        const auto& children = input.children[v];
        if (!shown[v] || collapsedAt(input, static_cast<int>(v)) || children.empty())
            continue;
        const double middle = (centreX(input, boxes, children.front()) + centreX(input, boxes, children.back())) / 2.0;
        if (std::abs(centreX(input, boxes, static_cast<int>(v)) - middle) > kTolerance)
            QFAIL(qPrintable(QString("node %1 is not centred over its children").arg(v)));
    }
}

// Every pair of visible boxes, against the layer check's own bookkeeping.
void checkNoOverlap(const TreeLayoutInput& input, const std::vector<TreeLayoutBox>& boxes)
{
    for (size_t a = 0; a < boxes.size(); ++a) {
        for (size_t b = a + 1; b < boxes.size(); ++b) {
            if (!boxes[a].visible || !boxes[b].visible)
                continue;
            const bool apartX = boxes[a].x + input.width[a] <= boxes[b].x + kTolerance ||
                                boxes[b].x + input.width[b] <= boxes[a].x + kTolerance;
            const bool apartY = boxes[a].y + input.height[a] <= boxes[b].y + kTolerance ||
                                boxes[b].y + input.height[b] <= boxes[a].y + kTolerance;
            if (!apartX && !apartY)
                QFAIL(qPrintable(QString("boxes %1 and %2 overlap").arg(a).arg(b)));
        }
    }
}

void collapseSome(std::mt19937& rng, TreeLayoutInput& input, double share)
{
    input.collapsed.assign(input.parent.size(), 0);
    std::bernoulli_distribution pick(share);
    for (auto& c : input.collapsed)
        c = pick(rng) ? 1 : 0;
}

std::string exceptionText(const TreeLayoutInput& input, const TreeLayoutOptions& options = {})
{
    try {
        layoutTree(input, options);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

class TestTreeLayout : public QObject {
    Q_OBJECT
private slots:
    void twoChildrenByHand();
    void randomTreesAreTidy_data();
    void randomTreesAreTidy();
    void jointHierarchiesOfTheShippedClips();
    void collapsingIsPruning();
    void numberingDoesNotMatter();
    void identicalSubtreesAreDrawnAlike();
    void completeBinaryTreeIsAsWideAsItsLeaves();
    void subtreesTuckUnderShallowNeighbours();
    void smallSubtreesBetweenAreSpacedEvenly();
    void longChainAndWideStarNeedNoStack();
    void badInputIsRejectedWithItsNode();
};

void TestTreeLayout::twoChildrenByHand()
{
    // Root 100 wide over children 40 and 60: centres 0 and 0 + 20 + 24 + 30,
    // the root at their middle, 37; the leftmost edge, -20, becomes 0.
    TreeLayoutInput input = fromParents({-1, 0, 0}, {100, 40, 60}, {30, 20, 50});
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    QCOMPARE(boxes[1].x, 0.0);
    QCOMPARE(boxes[2].x, 64.0);
    QCOMPARE(boxes[0].x, 7.0);
    QCOMPARE(boxes[0].y, 0.0);
    QCOMPARE(boxes[1].y, 90.0);
    QCOMPARE(boxes[2].y, 90.0);
    QVERIFY(boxes[0].visible && boxes[1].visible && boxes[2].visible);
    QVERIFY(layoutTree(TreeLayoutInput{}).empty());
}

void TestTreeLayout::randomTreesAreTidy_data()
{
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("nodes");
    QTest::addColumn<double>("collapsedShare");
    QTest::addColumn<double>("siblingGap");
    QTest::addColumn<double>("subtreeGap");
    const std::pair<const char*, Shape> shapes[] = {
        {"recursive", Shape::Recursive}, {"bushy", Shape::Bushy}, {"deep", Shape::Deep}, {"binary", Shape::Binary}};
    for (const auto& [name, shape] : shapes) {
        for (int nodes : {1, 2, 7, 60, 300, 3000}) {
            const int s = static_cast<int>(shape);
            QTest::addRow("%s %d", name, nodes) << s << nodes << 0.0 << 24.0 << 40.0;
            QTest::addRow("%s %d, collapsed", name, nodes) << s << nodes << 0.1 << 24.0 << 40.0;
            QTest::addRow("%s %d, sibling gap wider", name, nodes) << s << nodes << 0.0 << 50.0 << 10.0;
            QTest::addRow("%s %d, no gaps", name, nodes) << s << nodes << 0.05 << 0.0 << 0.0;
        }
    }
}

void TestTreeLayout::randomTreesAreTidy()
{
    QFETCH(int, shape);
    QFETCH(int, nodes);
    QFETCH(double, collapsedShare);
    QFETCH(double, siblingGap);
    QFETCH(double, subtreeGap);
    TreeLayoutOptions options;
    options.siblingGap = siblingGap;
    options.subtreeGap = subtreeGap;
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        std::mt19937 rng(seed * 7919u + static_cast<unsigned>(nodes));
        TreeLayoutInput input = randomTree(rng, nodes, static_cast<Shape>(shape));
        if (collapsedShare > 0.0)
            collapseSome(rng, input, collapsedShare);
        const std::vector<TreeLayoutBox> boxes = layoutTree(input, options);
        checkTidy(input, boxes, options);
        if (nodes <= 300)
            checkNoOverlap(input, boxes);
        if (QTest::currentTestFailed())
            return;
    }
}

void TestTreeLayout::jointHierarchiesOfTheShippedClips()
{
    // The same kind of tree the pose tree editor draws, named boxes: a
    // skeleton's joints, 7 px a character.
    for (const char* clip : test::kAllClips) {
        const Motion motion = test::loadClip(clip);
        const auto& joints = motion.skeleton().joints();
        std::vector<int> parent;
        std::vector<double> width;
        for (const Joint& joint : joints) {
            parent.push_back(joint.parent);
            width.push_back(16.0 + 7.0 * static_cast<double>(joint.name.size()));
        }
        QCOMPARE(std::count(parent.begin(), parent.end(), -1), 1);
        const TreeLayoutInput input = fromParents(parent, width, std::vector<double>(parent.size(), 28.0));
        const std::vector<TreeLayoutBox> boxes = layoutTree(input);
        checkTidy(input, boxes);
        checkNoOverlap(input, boxes);
        if (QTest::currentTestFailed())
            return;
        // The hierarchy reads top-down: every joint below its parent.
        for (size_t j = 0; j < joints.size(); ++j)
            if (parent[j] >= 0)
                QVERIFY2(boxes[j].y > boxes[static_cast<size_t>(parent[j])].y, clip);
    }
}

void TestTreeLayout::collapsingIsPruning()
{
    std::mt19937 rng(42);
    TreeLayoutInput input = randomTree(rng, 500, Shape::Recursive);
    collapseSome(rng, input, 0.08);
    input.collapsed[static_cast<size_t>(input.root)] = 0;
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    QVERIFY(std::count_if(boxes.begin(), boxes.end(), [](const auto& b) { return !b.visible; }) > 50);

    // The same tree with the collapsed nodes' children cut off: the nodes
    // left are where the collapsed layout put them.
    TreeLayoutInput pruned = input;
    pruned.collapsed.clear();
    for (size_t v = 0; v < input.parent.size(); ++v)
        if (input.collapsed[v])
            pruned.children[v].clear();
    const std::vector<TreeLayoutBox> prunedBoxes = layoutTree(pruned);
    for (size_t v = 0; v < boxes.size(); ++v) {
        QCOMPARE(boxes[v].visible, prunedBoxes[v].visible);
        if (!boxes[v].visible)
            continue;
        QCOMPARE(boxes[v].x, prunedBoxes[v].x);
        QCOMPARE(boxes[v].y, prunedBoxes[v].y);
    }
    // A hidden node sits centred on its collapsed ancestor's box.
    for (size_t v = 0; v < boxes.size(); ++v) {
        if (boxes[v].visible)
            continue;
        int anchor = input.parent[v];
        while (!boxes[static_cast<size_t>(anchor)].visible)
            anchor = input.parent[static_cast<size_t>(anchor)];
        const auto a = static_cast<size_t>(anchor);
        QVERIFY(input.collapsed[a]);
        QVERIFY(std::abs(boxes[v].x + input.width[v] / 2 - (boxes[a].x + input.width[a] / 2)) < kTolerance);
        QVERIFY(std::abs(boxes[v].y + input.height[v] / 2 - (boxes[a].y + input.height[a] / 2)) < kTolerance);
    }
}

void TestTreeLayout::numberingDoesNotMatter()
{
    std::mt19937 rng(7);
    for (Shape shape : {Shape::Recursive, Shape::Bushy, Shape::Deep}) {
        TreeLayoutInput input = randomTree(rng, 800, shape);
        collapseSome(rng, input, 0.03);
        std::vector<int> renamed(input.parent.size());
        std::iota(renamed.begin(), renamed.end(), 0);
        std::shuffle(renamed.begin(), renamed.end(), rng);
        TreeLayoutInput permuted;
        const size_t n = input.parent.size();
        permuted.parent.resize(n);
        permuted.children.resize(n);
        permuted.width.resize(n);
        permuted.height.resize(n);
        permuted.collapsed.resize(n);
        permuted.root = renamed[static_cast<size_t>(input.root)];
        for (size_t v = 0; v < n; ++v) {
            const auto to = static_cast<size_t>(renamed[v]);
            permuted.parent[to] = input.parent[v] < 0 ? -1 : renamed[static_cast<size_t>(input.parent[v])];
            for (int c : input.children[v])
                permuted.children[to].push_back(renamed[static_cast<size_t>(c)]);
            permuted.width[to] = input.width[v];
            permuted.height[to] = input.height[v];
            permuted.collapsed[to] = input.collapsed[v];
        }
        const std::vector<TreeLayoutBox> boxes = layoutTree(input), moved = layoutTree(permuted);
        for (size_t v = 0; v < n; ++v) {
            const TreeLayoutBox& b = moved[static_cast<size_t>(renamed[v])];
            QCOMPARE(b.visible, boxes[v].visible);
            QCOMPARE(b.x, boxes[v].x);
            QCOMPARE(b.y, boxes[v].y);
        }
    }
}

void TestTreeLayout::identicalSubtreesAreDrawnAlike()
{
    // One random subtree grafted under three different nodes of a random
    // tree: each copy keeps the same shape across wherever the neighbours
    // push it (down, its layers are as tall as their tallest boxes).
    std::mt19937 rng(11);
    const TreeLayoutInput host = randomTree(rng, 400, Shape::Recursive);
    const TreeLayoutInput graft = randomTree(rng, 40, Shape::Bushy);
    TreeLayoutInput input = host;
    const int hosts[] = {0, 57, 399};
    std::vector<int> copyRoots;
    for (int at : hosts) {
        const int offset = static_cast<int>(input.parent.size());
        copyRoots.push_back(offset + graft.root);
        for (size_t v = 0; v < graft.parent.size(); ++v) {
            input.parent.push_back(graft.parent[v] < 0 ? at : graft.parent[v] + offset);
            input.children.emplace_back();
            for (int c : graft.children[v])
                input.children.back().push_back(c + offset);
            input.width.push_back(graft.width[v]);
            input.height.push_back(graft.height[v]);
        }
        auto& siblings = input.children[static_cast<size_t>(at)];
        siblings.insert(siblings.begin() + static_cast<long>(siblings.size() / 2), offset + graft.root);
    }
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    checkTidy(input, boxes);
    const size_t first = static_cast<size_t>(copyRoots[0] - graft.root);
    for (size_t copy = 1; copy < copyRoots.size(); ++copy) {
        const size_t offset = static_cast<size_t>(copyRoots[copy] - graft.root);
        const double dx = boxes[offset].x - boxes[first].x;
        for (size_t v = 0; v < graft.parent.size(); ++v)
            QVERIFY(std::abs(boxes[offset + v].x - boxes[first + v].x - dx) < kTolerance);
    }
}

void TestTreeLayout::completeBinaryTreeIsAsWideAsItsLeaves()
{
    // 2^11 - 1 nodes: the leaves packed side by side, sibling pairs 24 apart,
    // cousins 40, is the whole drawing's width; a layout that spread
    // subtrees by more than their contours need would be wider.
    const int levels = 11, leaves = 1 << (levels - 1);
    std::vector<int> parent(static_cast<size_t>((1 << levels) - 1));
    for (size_t v = 0; v < parent.size(); ++v)
        parent[v] = v == 0 ? -1 : static_cast<int>((v - 1) / 2);
    const TreeLayoutInput input = uniformBoxes(parent, 50.0, 20.0);
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    checkTidy(input, boxes);
    const double width = drawingWidth(input, boxes);
    const double packed = leaves * 50.0 + (leaves / 2) * 24.0 + (leaves / 2 - 1) * 40.0;
    QVERIFY2(std::abs(width - packed) < kTolerance, qPrintable(QString("%1 vs %2").arg(width).arg(packed)));
    QVERIFY(std::abs(centreX(input, boxes, 0) - packed / 2.0) < kTolerance);
}

void TestTreeLayout::subtreesTuckUnderShallowNeighbours()
{
    // Root -> a leaf A, then B with six children. B's children reach under A
    // (A has nothing below it), so A and B sit a sibling gap apart, not
    // B's whole subtree's width away as bounding boxes would put them.
    std::vector<int> parent{-1, 0, 0, 2, 2, 2, 2, 2, 2};
    const TreeLayoutInput input = uniformBoxes(parent, 60.0, 20.0);
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    checkTidy(input, boxes);
    QCOMPARE(boxes[2].x - (boxes[1].x + 60.0), 24.0);
    QVERIFY(boxes[3].x < boxes[1].x);  // B's first child lies left of A
}

void TestTreeLayout::smallSubtreesBetweenAreSpacedEvenly()
{
    // Root -> A, three leaves, B; A and B six children each. The children
    // rows need A and B 600 + 40 apart, more than the four sibling steps of
    // 80 + 24 between them: B moves right and the leaves between share the
    // move (the paper's §4, "shift and change"), 160 from centre to centre,
    // rather than staying packed against A.
    std::vector<int> parent{-1, 0, 0, 0, 0, 0};
    for (int k = 0; k < 6; ++k)
        parent.push_back(1);
    for (int k = 0; k < 6; ++k)
        parent.push_back(5);
    const TreeLayoutInput input = uniformBoxes(parent, 80.0, 20.0);
    const std::vector<TreeLayoutBox> boxes = layoutTree(input);
    checkTidy(input, boxes);
    for (size_t v = 2; v <= 5; ++v)
        QCOMPARE(boxes[v].x - boxes[v - 1].x, 160.0);
}

void TestTreeLayout::longChainAndWideStarNeedNoStack()
{
    const int n = 100000;
    std::vector<int> chain(static_cast<size_t>(n)), star(static_cast<size_t>(n), 0);
    for (int v = 0; v < n; ++v)
        chain[static_cast<size_t>(v)] = v - 1;
    star[0] = -1;

    const TreeLayoutInput deep = uniformBoxes(chain, 80.0, 30.0);
    const std::vector<TreeLayoutBox> down = layoutTree(deep);
    QCOMPARE(down.back().y, (n - 1) * 90.0);
    QVERIFY(std::all_of(down.begin(), down.end(), [](const auto& b) { return b.visible && b.x == 0.0; }));

    const TreeLayoutInput wide = uniformBoxes(star, 80.0, 30.0);
    const std::vector<TreeLayoutBox> across = layoutTree(wide);
    checkTidy(wide, across);
    QCOMPARE(across.back().x, (n - 2) * 104.0);
    QCOMPARE(across[0].x, (n - 2) * 104.0 / 2.0);

    // A collapsed node half way down the chain hides the rest of it.
    TreeLayoutInput cut = deep;
    cut.collapsed.assign(static_cast<size_t>(n), 0);
    cut.collapsed[static_cast<size_t>(n / 2)] = 1;
    const std::vector<TreeLayoutBox> shortened = layoutTree(cut);
    QVERIFY(shortened[static_cast<size_t>(n / 2)].visible);
    QVERIFY(!shortened[static_cast<size_t>(n / 2 + 1)].visible);
    QCOMPARE(shortened.back().y, shortened[static_cast<size_t>(n / 2)].y);
}

void TestTreeLayout::badInputIsRejectedWithItsNode()
{
    const TreeLayoutInput good = uniformBoxes({-1, 0, 0, 1});
    QCOMPARE(layoutTree(good).size(), size_t(4));
    struct Spoilt {
        void (*spoil)(TreeLayoutInput&);
        const char* message;
    };
    const Spoilt cases[] = {
        {[](TreeLayoutInput& t) { t.width.pop_back(); }, "width has 3 entries for 4 nodes"},
        {[](TreeLayoutInput& t) { t.children[1].push_back(9); }, "node 1 has child 9"},
        {[](TreeLayoutInput& t) { t.children[2].push_back(3); },
         "node 3 is a child of node 2 but its parent entry is 1"},
        {[](TreeLayoutInput& t) { t.children[1].push_back(3); }, "node 3 is reached twice"},
        {[](TreeLayoutInput& t) { t.parent[3] = 2; }, "node 3 is a child of node 1 but its parent entry is 2"},
        {[](TreeLayoutInput& t) { t.children[3].push_back(0); }, "node 0 is reached twice"},
        {[](TreeLayoutInput& t) { t.root = 4; }, "the root 4 is not one of the 4 nodes"},
        {[](TreeLayoutInput& t) { t.width[2] = std::nan(""); }, "node 2 has a box of"},
    };
    for (const Spoilt& spoilt : cases) {
        TreeLayoutInput input = good;
        spoilt.spoil(input);
        const std::string text = exceptionText(input);
        QVERIFY2(text.find(spoilt.message) != std::string::npos, text.c_str());
    }
    TreeLayoutOptions negative;
    negative.levelGap = -1.0;
    QVERIFY(exceptionText(good, negative).find("levelGap") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestTreeLayout)
#include "test_treelayout.moc"
