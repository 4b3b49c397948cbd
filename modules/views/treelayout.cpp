#include "treelayout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinema {

namespace {

constexpr int kNone = -1;

[[noreturn]] void reject(const std::string& what)
{
    throw std::invalid_argument("tree layout: " + what);
}

std::string nodeName(int node)
{
    return "node " + std::to_string(node);
}

void checkLength(size_t length, size_t nodes, const char* field)
{
    if (length != nodes)
        reject(std::string(field) + " has " + std::to_string(length) + " entries for " + std::to_string(nodes) +
               " nodes");
}

void checkGap(double gap, const char* name)
{
    if (!std::isfinite(gap) || gap < 0.0)
        reject(std::string(name) + " is " + std::to_string(gap) + ", not a finite length >= 0");
}

void checkBox(const TreeLayoutInput& input, int node)
{
    const double w = input.width[static_cast<size_t>(node)], h = input.height[static_cast<size_t>(node)];
    if (!std::isfinite(w) || !std::isfinite(h) || w < 0.0 || h < 0.0)
        reject(nodeName(node) + " has a box of " + std::to_string(w) + " x " + std::to_string(h) +
               ", not finite sizes >= 0");
}

// What the walks keep of one node, together: the contour walk jumps between
// distant nodes, and one record is one cache line where a dozen arrays
// were a dozen.
struct WalkNode {
    // The paper's §3 names: prelim, mod, shift, change, thread, ancestor.
    double prelim = 0.0, mod = 0.0, shift = 0.0, change = 0.0;
    double centre = 0.0, modSum = 0.0;  // the second walk's
    int thread = kNone, ancestor = kNone;
    int parent = kNone;  // kNone for the root and hidden nodes
    int number = 0;      // the paper's number: index among its parent's children
    int depth = 0;
    int anchor = kNone;           // itself when shown, else its collapsed ancestor
    int defaultAncestor = kNone;  // as a parent, while its children are walked
    bool shown = false;
};

// The paper's walks over the visible nodes; v+/v- (inside/outside) of the
// contour walk are vip, vop, vim, vom, their mod sums sip, sop, sim, som.
class TidyWalk {
public:
    TidyWalk(const TreeLayoutInput& input, const TreeLayoutOptions& options)
        : m_input(input), m_options(options), m_nodes(input.parent.size())
    {
        for (size_t v = 0; v < m_nodes.size(); ++v)
            m_nodes[v].ancestor = static_cast<int>(v);
    }

    std::vector<TreeLayoutBox> run()
    {
        std::vector<TreeLayoutBox> boxes(m_nodes.size());
        if (m_nodes.empty())
            return boxes;
        collect();
        // Reversed, the preorder that visits children right to left is the
        // postorder that visits them left to right: the paper's FirstWalk
        // calls, each child's Apportion right after its own walk.
        for (auto it = m_order.rbegin(); it != m_order.rend(); ++it)
            if (node(*it).shown)
                firstWalk(*it);
        place(boxes);
        return boxes;
    }

private:
    WalkNode& node(int v) { return m_nodes[static_cast<size_t>(v)]; }
    const WalkNode& node(int v) const { return m_nodes[static_cast<size_t>(v)]; }
    bool isCollapsed(int v) const { return !m_input.collapsed.empty() && m_input.collapsed[static_cast<size_t>(v)]; }
    const std::vector<int>& shownChildren(int v) const
    {
        static const std::vector<int> none;
        return isCollapsed(v) ? none : m_input.children[static_cast<size_t>(v)];
    }
    double width(int v) const { return m_input.width[static_cast<size_t>(v)]; }
    double height(int v) const { return m_input.height[static_cast<size_t>(v)]; }

    // Every node under the root, each checked once, in preorder with children
    // right to left (a stack, so the root's subtree costs no recursion).
    void collect()
    {
        const int root = m_input.root;
        const size_t count = m_nodes.size();
        if (root < 0 || static_cast<size_t>(root) >= count)
            reject("the root " + std::to_string(root) + " is not one of the " + std::to_string(count) + " nodes");
        if (m_input.parent[static_cast<size_t>(root)] != kNone)
            reject("the root " + nodeName(root) + " has parent " +
                   std::to_string(m_input.parent[static_cast<size_t>(root)]));
        std::vector<char> reached(count, 0);
        std::vector<int> stack{root};
        reached[static_cast<size_t>(root)] = 1;
        node(root).shown = true;
        node(root).anchor = root;
        m_order.reserve(count);
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            m_order.push_back(v);
            checkBox(m_input, v);
            WalkNode& walked = node(v);
            const bool childrenShown = walked.shown && !isCollapsed(v);
            const std::vector<int>& children = m_input.children[static_cast<size_t>(v)];
            for (size_t k = 0; k < children.size(); ++k) {
                const int c = children[k];
                if (c < 0 || static_cast<size_t>(c) >= count)
                    reject(nodeName(v) + " has child " + std::to_string(c) + ", not one of the " +
                           std::to_string(count) + " nodes");
                const auto ci = static_cast<size_t>(c);
                if (reached[ci])
                    reject(nodeName(c) + " is reached twice from the root (listed twice as a child, or a cycle)");
                if (m_input.parent[ci] != v)
                    reject(nodeName(c) + " is a child of " + nodeName(v) + " but its parent entry is " +
                           std::to_string(m_input.parent[ci]));
                reached[ci] = 1;
                stack.push_back(c);
                WalkNode& child = node(c);
                if (childrenShown) {
                    child.shown = true;
                    child.parent = v;
                    child.number = static_cast<int>(k);
                    child.depth = walked.depth + 1;
                    child.anchor = c;
                } else {
                    child.anchor = walked.anchor;
                }
            }
            if (childrenShown && !children.empty())
                walked.defaultAncestor = children.front();
        }
    }

    int leftSibling(int v) const
    {
        const WalkNode& n = node(v);
        return n.parent == kNone || n.number == 0
                   ? kNone
                   : m_input.children[static_cast<size_t>(n.parent)][static_cast<size_t>(n.number - 1)];
    }
    int nextLeft(int v) const
    {
        const std::vector<int>& children = shownChildren(v);
        return children.empty() ? node(v).thread : children.front();
    }
    int nextRight(int v) const
    {
        const std::vector<int>& children = shownChildren(v);
        return children.empty() ? node(v).thread : children.back();
    }
    // Centre to centre of two neighbouring boxes in a layer.
    double separation(int left, int right, double gap) const { return (width(left) + width(right)) / 2.0 + gap; }

    void firstWalk(int v)
    {
        WalkNode& walked = node(v);
        const std::vector<int>& children = shownChildren(v);
        const int left = leftSibling(v);
        const double besideLeft = left == kNone ? 0.0 : node(left).prelim + separation(left, v, m_options.siblingGap);
        if (children.empty()) {
            walked.prelim = besideLeft;
        } else {
            executeShifts(v);
            const double midpoint = (node(children.front()).prelim + node(children.back()).prelim) / 2.0;
            if (left == kNone) {
                walked.prelim = midpoint;
            } else {
                walked.prelim = besideLeft;
                walked.mod = walked.prelim - midpoint;
            }
        }
        if (walked.parent != kNone) {
            WalkNode& parent = node(walked.parent);
            parent.defaultAncestor = apportion(v, parent.defaultAncestor);
        }
    }

    // Pushes v's subtree right until its left contour clears the right
    // contour of its left siblings' subtrees, level by level, and threads
    // the shorter contour onto the longer one.
    int apportion(int v, int defaultAncestor)
    {
        const int left = leftSibling(v);
        if (left == kNone)
            return defaultAncestor;
        int vip = v, vop = v;
        int vim = left;
        int vom = m_input.children[static_cast<size_t>(node(v).parent)].front();
        double sip = node(vip).mod, sop = node(vop).mod, sim = node(vim).mod, som = node(vom).mod;
        int nextVim = nextRight(vim), nextVip = nextLeft(vip);
        while (nextVim != kNone && nextVip != kNone) {
            vim = nextVim;
            vip = nextVip;
            vom = nextLeft(vom);
            vop = nextRight(vop);
            node(vop).ancestor = v;
            const double shift =
                (node(vim).prelim + sim) - (node(vip).prelim + sip) + separation(vim, vip, m_options.subtreeGap);
            if (shift > 0.0) {
                moveSubtree(greatestDistinctAncestor(vim, v, defaultAncestor), v, shift);
                sip += shift;
                sop += shift;
            }
            sim += node(vim).mod;
            sip += node(vip).mod;
            som += node(vom).mod;
            sop += node(vop).mod;
            nextVim = nextRight(vim);
            nextVip = nextLeft(vip);
        }
        if (nextVim != kNone && nextRight(vop) == kNone) {
            node(vop).thread = nextVim;
            node(vop).mod += sim - sop;
        }
        if (nextVip != kNone && nextLeft(vom) == kNone) {
            node(vom).thread = nextVip;
            node(vom).mod += sip - som;
            defaultAncestor = v;
        }
        return defaultAncestor;
    }

    int greatestDistinctAncestor(int vim, int v, int defaultAncestor) const
    {
        const int candidate = node(vim).ancestor;
        return node(candidate).parent == node(v).parent ? candidate : defaultAncestor;
    }

    // Moves the subtree of wp right by `shift` and records, for
    // executeShifts, that the subtrees between wm and wp move by an even
    // share of it.
    void moveSubtree(int wm, int wp, double shift)
    {
        WalkNode &minus = node(wm), &plus = node(wp);
        const double share = shift / (plus.number - minus.number);
        plus.change -= share;
        plus.shift += shift;
        minus.change += share;
        plus.prelim += shift;
        plus.mod += shift;
    }

    void executeShifts(int v)
    {
        double shift = 0.0, change = 0.0;
        const std::vector<int>& children = shownChildren(v);
        for (auto it = children.rbegin(); it != children.rend(); ++it) {
            WalkNode& w = node(*it);
            w.prelim += shift;
            w.mod += shift;
            change += w.change;
            shift += w.shift + change;
        }
    }

    // The paper's SecondWalk (x = prelim plus the ancestors' mods), then
    // layers and the shift to the origin.
    void place(std::vector<TreeLayoutBox>& boxes)
    {
        std::vector<double> layerHeight;
        double minLeft = 0.0;
        bool first = true;
        for (int v : m_order) {
            WalkNode& walked = node(v);
            if (!walked.shown)
                continue;
            walked.centre = walked.prelim + walked.modSum;
            for (int c : shownChildren(v))
                node(c).modSum = walked.modSum + walked.mod;
            const double left = walked.centre - width(v) / 2.0;
            minLeft = first ? left : std::min(minLeft, left);
            first = false;
            const auto depth = static_cast<size_t>(walked.depth);
            if (layerHeight.size() <= depth)
                layerHeight.resize(depth + 1, 0.0);
            layerHeight[depth] = std::max(layerHeight[depth], height(v));
        }
        std::vector<double> layerTop(layerHeight.size(), 0.0);
        for (size_t d = 1; d < layerTop.size(); ++d)
            layerTop[d] = layerTop[d - 1] + layerHeight[d - 1] + m_options.levelGap;
        // Preorder: a collapsed node's box is placed before its descendants.
        for (int v : m_order) {
            const WalkNode& walked = node(v);
            TreeLayoutBox& box = boxes[static_cast<size_t>(v)];
            if (walked.shown) {
                box.x = walked.centre - width(v) / 2.0 - minLeft;
                box.y = layerTop[static_cast<size_t>(walked.depth)];
                box.visible = true;
            } else {
                const TreeLayoutBox& at = boxes[static_cast<size_t>(walked.anchor)];
                box.x = at.x + (width(walked.anchor) - width(v)) / 2.0;
                box.y = at.y + (height(walked.anchor) - height(v)) / 2.0;
            }
        }
    }

    const TreeLayoutInput& m_input;
    const TreeLayoutOptions& m_options;
    std::vector<WalkNode> m_nodes;
    std::vector<int> m_order;  // preorder, children right to left
};

}  // namespace

std::vector<TreeLayoutBox> layoutTree(const TreeLayoutInput& input, const TreeLayoutOptions& options)
{
    const size_t count = input.parent.size();
    checkLength(input.children.size(), count, "children");
    checkLength(input.width.size(), count, "width");
    checkLength(input.height.size(), count, "height");
    if (!input.collapsed.empty())
        checkLength(input.collapsed.size(), count, "collapsed");
    checkGap(options.siblingGap, "siblingGap");
    checkGap(options.subtreeGap, "subtreeGap");
    checkGap(options.levelGap, "levelGap");
    return TidyWalk(input, options).run();
}

}  // namespace kinema
