#include "poseencoding.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

namespace kinema {

namespace {

// Blends of sign-aligned unit quaternions stay far from zero; a vector this
// short comes from a caller's zeros (or an extrapolation far outside the
// targets) and carries no direction to normalise.
constexpr double kMinimumQuaternionNorm = 1e-12;

}  // namespace

PoseEncoding::PoseEncoding(const Skeleton& skeleton, const Pose& reference, JointMask mask)
    : m_reference(reference), m_mask(std::move(mask))
{
    const int joints = skeleton.jointCount();
    if (m_mask.empty())
        m_mask = JointMask::all(joints);
    // The reference fills whatever the caller left out, so encode and decode
    // never index past it.
    m_reference.rotations.resize(joints, Eigen::Quaterniond::Identity());
    m_reference.translations.resize(skeleton.translatedJointCount(), Eigen::Vector3d::Zero());
    for (auto& q : m_reference.rotations) {
        const double norm = q.norm();
        q = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q.coeffs() / norm)
                                                                   : Eigen::Quaterniond::Identity();
    }
    for (int j = 0; j < joints; ++j) {
        if (!m_mask.contains(j))
            continue;
        m_joints.push_back(j);
        const int slot = skeleton.joint(j).translationSlot;
        if (slot >= 0 && slot < static_cast<int>(m_reference.translations.size()))
            m_translationSlots.push_back(slot);
    }
    m_size = 4 * static_cast<int>(m_joints.size()) + 3 * static_cast<int>(m_translationSlots.size());
}

void PoseEncoding::encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out) const
{
    encodeAligned(pose, out, nullptr);
}

void PoseEncoding::encode(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out,
                          const Eigen::Ref<const Eigen::VectorXd>& alignWith) const
{
    if (alignWith.size() != m_size) {
        encodeAligned(pose, out, nullptr);
        return;
    }
    const Eigen::VectorXd copy = alignWith;  // `out` may be `alignWith`
    encodeAligned(pose, out, &copy);
}

void PoseEncoding::encodeAligned(const Pose& pose, Eigen::Ref<Eigen::VectorXd> out,
                                 const Eigen::VectorXd* alignWith) const
{
    if (out.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Quaterniond& ref = m_reference.rotations[j];
        Eigen::Vector4d q = j < static_cast<int>(pose.rotations.size()) ? pose.rotations[j].coeffs() : ref.coeffs();
        const Eigen::Vector4d side = alignWith ? Eigen::Vector4d(alignWith->segment<4>(k)) : ref.coeffs();
        if (q.dot(side) < 0.0)
            q = -q;
        out.segment<4>(k) = q;
        k += 4;
    }
    for (int slot : m_translationSlots) {
        out.segment<3>(k) = slot < static_cast<int>(pose.translations.size()) ? pose.translations[slot]
                                                                              : m_reference.translations[slot];
        k += 3;
    }
}

Eigen::VectorXd PoseEncoding::encode(const Pose& pose) const
{
    Eigen::VectorXd out(m_size);
    encode(pose, out);
    return out;
}

namespace {

constexpr int Dims = 3;  // 2D layouts have zeros in the third
// Points per leaf of the k-d tree: enough to amortise a node's box test,
// few enough that a leaf's scan stays short.
constexpr int kLeafSize = 8;

// The one formula every comparison of the tree uses, summed in axis order,
// so that what is compared is the same double wherever it is computed.
double squaredDistance(const double* a, const double* b)
{
    double d = 0.0;
    for (int k = 0; k < Dims; ++k)
        d += (a[k] - b[k]) * (a[k] - b[k]);
    return d;
}

// A link between two targets, ordered by squared length, then by the lower
// index, then by the higher: a total order, so the minimum spanning tree is
// unique whatever the ties and every correct algorithm finds the same one.
// (Where the lengths alone decide, that is the tree Prim's gives.)
struct Link {
    double d = std::numeric_limits<double>::infinity();
    int lo = -1, hi = -1;
    bool operator<(const Link& o) const
    {
        return d < o.d || (d == o.d && (lo < o.lo || (lo == o.lo && hi < o.hi)));
    }
};

Link link(double d, int i, int j)
{
    return Link{d, std::min(i, j), std::max(i, j)};
}

// A k-d tree over the finite points, median splits along the widest side of
// each node's bounding box. Nodes are stored parent before children.
struct KdTree {
    struct Node {
        std::array<double, Dims> lo, hi;
        int begin = 0, end = 0;  // positions in `at`
        int left = -1, right = -1;
    };
    std::vector<Node> nodes;
    std::vector<int> point;   // per position, the point
    std::vector<double> at;   // per position, its coordinates

    KdTree(const std::vector<double>& coordinates, std::vector<int> points) : point(std::move(points))
    {
        if (point.empty())
            return;
        nodes.reserve(2 * (point.size() / kLeafSize + 1));
        build(coordinates, 0, static_cast<int>(point.size()));
        at.resize(Dims * point.size());
        for (size_t p = 0; p < point.size(); ++p)
            std::copy_n(&coordinates[Dims * static_cast<size_t>(point[p])], Dims, &at[Dims * p]);
    }

    int build(const std::vector<double>& c, int begin, int end)
    {
        const int id = static_cast<int>(nodes.size());
        nodes.emplace_back();
        Node box;
        box.begin = begin;
        box.end = end;
        box.lo.fill(std::numeric_limits<double>::infinity());
        box.hi.fill(-std::numeric_limits<double>::infinity());
        for (int p = begin; p < end; ++p)
            for (int k = 0; k < Dims; ++k) {
                box.lo[k] = std::min(box.lo[k], c[Dims * static_cast<size_t>(point[p]) + k]);
                box.hi[k] = std::max(box.hi[k], c[Dims * static_cast<size_t>(point[p]) + k]);
            }
        if (end - begin > kLeafSize) {
            int axis = 0;
            for (int k = 1; k < Dims; ++k)
                if (box.hi[k] - box.lo[k] > box.hi[axis] - box.lo[axis])
                    axis = k;
            const int middle = begin + (end - begin) / 2;
            // Ties in the coordinate go by point index, so the split is
            // the same on every standard library.
            std::nth_element(point.begin() + begin, point.begin() + middle, point.begin() + end, [&](int a, int b) {
                const double ca = c[Dims * static_cast<size_t>(a) + axis], cb = c[Dims * static_cast<size_t>(b) + axis];
                return ca < cb || (ca == cb && a < b);
            });
            box.left = build(c, begin, middle);
            box.right = build(c, middle, end);
        }
        nodes[static_cast<size_t>(id)] = box;
        return id;
    }

    // A lower bound of squaredDistance(q, p) for every p in the node: the
    // same operations on the gaps to the box, and rounding is monotone.
    double boxDistance(const double* q, const Node& n) const
    {
        double d = 0.0;
        for (int k = 0; k < Dims; ++k) {
            const double gap = q[k] < n.lo[k] ? n.lo[k] - q[k] : (q[k] > n.hi[k] ? q[k] - n.hi[k] : 0.0);
            d += gap * gap;
        }
        return d;
    }
};

// Borůvka's algorithm on the k-d tree (as in March, Ram and Gray, "Fast
// Euclidean minimum spanning tree: algorithm, analysis, and applications",
// §3, with a single tree): each round finds every component's shortest link
// to another component, by a nearest-neighbour search per point that skips
// nodes wholly inside its own component and nodes farther than the best link
// its component has so far, and joins along those links. At most log2(n)
// rounds; in practice each costs about a nearest-neighbour search per point.
//
// The rounds' searches run in pieces on the runtime. A component's bound is
// shared between pieces and only prunes links strictly longer than one
// already found, so it decides how much is searched, never what is found:
// the result is the same on any number of threads.
std::vector<Link> spanningLinks(const std::vector<double>& coordinates, int n)
{
    std::vector<int> finite;
    for (int i = 0; i < n; ++i)
        if (std::all_of(&coordinates[Dims * static_cast<size_t>(i)], &coordinates[Dims * static_cast<size_t>(i)] + Dims,
                        [](double x) { return std::isfinite(x); }))
            finite.push_back(i);
    const KdTree tree(coordinates, std::move(finite));
    const int count = static_cast<int>(tree.point.size());

    std::vector<int> root(static_cast<size_t>(n));
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](int i) {
        while (root[static_cast<size_t>(i)] != i) {
            root[static_cast<size_t>(i)] = root[static_cast<size_t>(root[static_cast<size_t>(i)])];
            i = root[static_cast<size_t>(i)];
        }
        return i;
    };
    std::vector<int> component(static_cast<size_t>(n));
    std::iota(component.begin(), component.end(), 0);
    std::vector<int> label(tree.nodes.size());
    std::vector<Link> found(static_cast<size_t>(count)), best(static_cast<size_t>(n));
    std::vector<std::atomic<double>> bound(static_cast<size_t>(n));
    std::vector<Link> links;

    const long grain = runtime::grainFor(count, 400.0);
    for (bool joined = count > 1; joined;) {
        // A node's component when all its points share one, else -1;
        // children come after their parent, so backwards is bottom up.
        for (size_t id = tree.nodes.size(); id-- > 0;) {
            const KdTree::Node& node = tree.nodes[id];
            if (node.left < 0) {
                int c = component[static_cast<size_t>(tree.point[static_cast<size_t>(node.begin)])];
                for (int p = node.begin + 1; p < node.end && c >= 0; ++p)
                    if (component[static_cast<size_t>(tree.point[static_cast<size_t>(p)])] != c)
                        c = -1;
                label[id] = c;
            } else {
                const int a = label[static_cast<size_t>(node.left)], b = label[static_cast<size_t>(node.right)];
                label[id] = a == b ? a : -1;
            }
        }
        for (auto& b : bound)
            b.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);

        runtime::parallelFor(count, grain, [&](long first, long last) {
            std::vector<std::pair<int, double>> stack;
            for (long p = first; p < last; ++p) {
                const int i = tree.point[static_cast<size_t>(p)];
                const int c = component[static_cast<size_t>(i)];
                const double* q = &tree.at[Dims * static_cast<size_t>(p)];
                std::atomic<double>& shared = bound[static_cast<size_t>(c)];
                Link mine;
                stack.assign(1, {0, 0.0});
                while (!stack.empty()) {
                    const auto [id, boxDistance] = stack.back();
                    stack.pop_back();
                    const double limit = std::min(mine.d, shared.load(std::memory_order_relaxed));
                    if (label[static_cast<size_t>(id)] == c || boxDistance > limit)
                        continue;
                    const KdTree::Node& node = tree.nodes[static_cast<size_t>(id)];
                    if (node.left < 0) {
                        for (int r = node.begin; r < node.end; ++r) {
                            const int j = tree.point[static_cast<size_t>(r)];
                            if (component[static_cast<size_t>(j)] == c)
                                continue;
                            const double d = squaredDistance(q, &tree.at[Dims * static_cast<size_t>(r)]);
                            // Strictly longer links cannot win; an infinite
                            // (overflowing) or NaN distance never links.
                            if (!(d <= std::min(mine.d, limit)) || !(d < std::numeric_limits<double>::infinity()))
                                continue;
                            const Link candidate = link(d, i, j);
                            if (candidate < mine)
                                mine = candidate;
                        }
                        continue;
                    }
                    const double dl = tree.boxDistance(q, tree.nodes[static_cast<size_t>(node.left)]);
                    const double dr = tree.boxDistance(q, tree.nodes[static_cast<size_t>(node.right)]);
                    // The nearer child on top, searched first.
                    if (dl <= dr) {
                        stack.emplace_back(node.right, dr);
                        stack.emplace_back(node.left, dl);
                    } else {
                        stack.emplace_back(node.left, dl);
                        stack.emplace_back(node.right, dr);
                    }
                }
                found[static_cast<size_t>(p)] = mine;
                double current = shared.load(std::memory_order_relaxed);
                while (mine.d < current && !shared.compare_exchange_weak(current, mine.d, std::memory_order_relaxed)) {
                }
            }
        });

        // Each component's shortest link, then the joins, in a fixed order.
        for (int p = 0; p < count; ++p) {
            const Link& l = found[static_cast<size_t>(p)];
            Link& b = best[static_cast<size_t>(component[static_cast<size_t>(tree.point[static_cast<size_t>(p)])])];
            if (l.lo >= 0 && l < b)
                b = l;
        }
        joined = false;
        for (int p = 0; p < count; ++p) {
            const int c = component[static_cast<size_t>(tree.point[static_cast<size_t>(p)])];
            Link& l = best[static_cast<size_t>(c)];
            if (l.lo < 0)
                continue;
            const int a = find(l.lo), b = find(l.hi);
            if (a != b) {
                root[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
                links.push_back(l);
                joined = true;
            }
            l = Link{};
        }
        for (int p = 0; p < count; ++p) {
            const int i = tree.point[static_cast<size_t>(p)];
            component[static_cast<size_t>(i)] = find(i);
        }
    }
    return links;
}

}  // namespace

std::vector<int> PoseEncoding::alignmentParents(const Eigen::MatrixXd& positions, std::vector<int>* order)
{
    const auto n = static_cast<int>(positions.cols());
    std::vector<int> parent(static_cast<size_t>(n), -1);
    if (order)
        order->clear();
    if (n == 0)
        return parent;
    // Control spaces are 2D or 3D; a third coordinate of zeros links a 2D
    // layout the same way.
    std::vector<double> at(Dims * static_cast<size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < std::min<Eigen::Index>(Dims, positions.rows()); ++k)
            at[Dims * static_cast<size_t>(i) + static_cast<size_t>(k)] = positions(k, i);
    const std::vector<Link> links = spanningLinks(at, n);

    // The tree hangs from target 0 (from the lowest index of each part the
    // links do not join: only non-finite or overflowing positions make
    // parts). Neighbours in index order, so the order is fixed too.
    std::vector<int> start(static_cast<size_t>(n) + 1, 0), neighbour(2 * links.size());
    for (const Link& l : links) {
        ++start[static_cast<size_t>(l.lo) + 1];
        ++start[static_cast<size_t>(l.hi) + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const Link& l : links) {
        neighbour[static_cast<size_t>(fill[static_cast<size_t>(l.lo)]++)] = l.hi;
        neighbour[static_cast<size_t>(fill[static_cast<size_t>(l.hi)]++)] = l.lo;
    }
    for (int i = 0; i < n; ++i)
        std::sort(neighbour.begin() + start[static_cast<size_t>(i)], neighbour.begin() + start[static_cast<size_t>(i) + 1]);
    std::vector<char> seen(static_cast<size_t>(n), 0);
    std::vector<int> queue;
    queue.reserve(static_cast<size_t>(n));
    for (int r = 0; r < n; ++r) {
        if (seen[static_cast<size_t>(r)])
            continue;
        seen[static_cast<size_t>(r)] = 1;
        size_t next = queue.size();
        queue.push_back(r);
        for (; next < queue.size(); ++next) {
            const int i = queue[next];
            for (int e = start[static_cast<size_t>(i)]; e < start[static_cast<size_t>(i) + 1]; ++e) {
                const int j = neighbour[static_cast<size_t>(e)];
                if (!seen[static_cast<size_t>(j)]) {
                    seen[static_cast<size_t>(j)] = 1;
                    parent[static_cast<size_t>(j)] = i;
                    queue.push_back(j);
                }
            }
        }
    }
    if (order)
        *order = std::move(queue);
    return parent;
}

Eigen::MatrixXd PoseEncoding::encodeTargets(std::span<const Pose> poses, const Eigen::MatrixXd& positions) const
{
    const auto n = static_cast<Eigen::Index>(poses.size());
    Eigen::MatrixXd rows(n, m_size);
    Eigen::VectorXd side(m_size), encoded(m_size);
    // Without one position per pose there are no neighbours: the reference.
    if (positions.cols() != n) {
        for (Eigen::Index i = 0; i < n; ++i) {
            encodeAligned(poses[static_cast<size_t>(i)], encoded, nullptr);
            rows.row(i) = encoded.transpose();
        }
        return rows;
    }
    std::vector<int> order;
    const std::vector<int> parent = alignmentParents(positions, &order);
    for (int i : order) {
        const int p = parent[static_cast<size_t>(i)];
        if (p >= 0) {
            side = rows.row(p).transpose();
            encodeAligned(poses[static_cast<size_t>(i)], encoded, &side);
        } else {
            encodeAligned(poses[static_cast<size_t>(i)], encoded, nullptr);
        }
        rows.row(i) = encoded.transpose();
    }
    return rows;
}

void PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector, Pose& pose) const
{
    if (pose.rotations.size() != m_reference.rotations.size())
        pose.rotations = m_reference.rotations;
    if (pose.translations.size() != m_reference.translations.size())
        pose.translations = m_reference.translations;
    if (vector.size() != m_size)
        return;
    int k = 0;
    for (int j : m_joints) {
        const Eigen::Vector4d q = vector.segment<4>(k);
        const double norm = q.norm();
        // No direction to normalise (or non-finite input): the reference
        // rotation rather than a NaN quaternion.
        pose.rotations[j] = (std::isfinite(norm) && norm > kMinimumQuaternionNorm) ? Eigen::Quaterniond(q / norm)
                                                                                   : m_reference.rotations[j];
        k += 4;
    }
    for (int slot : m_translationSlots) {
        const Eigen::Vector3d t = vector.segment<3>(k);
        pose.translations[slot] = t.allFinite() ? t : m_reference.translations[slot];
        k += 3;
    }
}

Pose PoseEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& vector) const
{
    Pose pose = m_reference;
    decode(vector, pose);
    return pose;
}

}  // namespace kinema
