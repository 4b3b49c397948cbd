#pragma once

// Where the pose tree editor draws each node's box: a tidy drawing of the
// tree, top-down, root at the top, one layer per depth.
//
// Our own tidy-tree layout rather than Graphviz's dot: the graph is always a
// tree with ordered children, and for a tree the Buchheim–Jünger–Leipert
// version of Walker's algorithm ("Improving Walker's Algorithm to Run in
// Linear Time", 2002) is exact and linear: a parent centred over its
// children, each subtree pushed as close to its left neighbours as their
// contours (not their bounding boxes) allow, and the shift spread over the
// smaller subtrees in between. dot's ranking by network simplex and its
// crossing minimisation solve problems a tree does not have (a tree's ranks
// are its depths, an ordered tree has no crossings) at super-linear cost,
// and libgraphviz is a heavy dependency tools/dev would have to install on
// every machine. The algorithm runs without recursion (explicit orders
// instead of the paper's recursive walks), so a chain of 100,000 nodes
// costs no stack.
//
// Boxes have their own sizes (names of different lengths). Between boxes of
// one layer: siblingGap between children of one parent, subtreeGap between
// neighbours of different parents. A layer's boxes share their top edge,
// which lies levelGap below the tallest box of the layer above. The layout
// is pure: it knows nothing of dragged nodes, the view decides which
// positions to apply.

#include <views/viewsexport.h>

#include <vector>

namespace kinema {

// Nodes are 0 .. n-1; every vector but `collapsed` holds n entries.
struct TreeLayoutInput {
    std::vector<int> parent;                 // -1 for the root
    std::vector<std::vector<int>> children;  // left to right as drawn
    std::vector<double> width, height;       // each node's box
    std::vector<char> collapsed;             // nonzero: its descendants are not drawn; may be empty (none)
    int root = -1;
};

struct TreeLayoutOptions {
    double siblingGap = 24;  // between the boxes of two children of one parent
    double subtreeGap = 40;  // between neighbouring boxes of different parents
    double levelGap = 60;    // from a layer's tallest box to the next layer's top
};

struct TreeLayoutBox {
    // The box's top-left corner. The drawing's bounding box starts at (0, 0):
    // the leftmost box's left edge is x = 0, the root's top y = 0.
    double x = 0.0, y = 0.0;
    // False for the descendants of a collapsed node, whose box is centred on
    // the box of that collapsed node (where an expanding view starts them
    // from), and for nodes not under the root, which stay at (0, 0).
    bool visible = false;
};

// One box per node, in node order. Throws std::invalid_argument naming the
// node when the input is not a tree under `root` (sizes differ, a child out
// of range, a child whose parent entry disagrees, a node reached twice) or a
// box size or gap is negative or not finite.
KINEMA_VIEWS_EXPORT std::vector<TreeLayoutBox> layoutTree(const TreeLayoutInput& input,
                                                          const TreeLayoutOptions& options = {});

}  // namespace kinema
