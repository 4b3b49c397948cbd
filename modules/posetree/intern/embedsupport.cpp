#include "embedsupport.h"

#include <motion/forwardkinematics.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace kinema::intern {

namespace {

bool samePose(const Pose& a, const Pose& b)
{
    // Frames of a clip that holds still are usually the same text in the
    // file; a hair's breadth more covers a round trip through other tools.
    constexpr double kTolerance = 1e-12;
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if ((a.rotations[j].coeffs() - b.rotations[j].coeffs()).cwiseAbs().maxCoeff() > kTolerance)
            return false;
    for (size_t j = 0; j < a.translations.size(); ++j)
        if ((a.translations[j] - b.translations[j]).cwiseAbs().maxCoeff() > kTolerance)
            return false;
    return true;
}

// A uniform grid of cell `size` over the targets placed so far, so each
// frame looks only at its neighbouring cells: linear in the frame count.
class TargetGrid {
public:
    TargetGrid(int dims, double size) : m_dims(dims), m_size(size) {}

    void insert(const Eigen::VectorXd& p, int target) { m_cells[key(cell(p))].push_back(target); }

    template <typename Visit> void forNear(const Eigen::VectorXd& p, Visit&& visit) const
    {
        const Eigen::Vector3i c = cell(p);
        const int zRange = m_dims == 3 ? 1 : 0;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -zRange; dz <= zRange; ++dz) {
                    const auto it = m_cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == m_cells.end())
                        continue;
                    for (int target : it->second)
                        visit(target);
                }
    }

private:
    Eigen::Vector3i cell(const Eigen::VectorXd& p) const
    {
        Eigen::Vector3i c = Eigen::Vector3i::Zero();
        for (int d = 0; d < m_dims; ++d)
            c[d] = static_cast<int>(std::floor(p[d] / m_size));
        return c;
    }
    static uint64_t key(const Eigen::Vector3i& c)
    {
        return (static_cast<uint64_t>(static_cast<uint32_t>(c[0])) * 0x9E3779B97F4A7C15ull) ^
               (static_cast<uint64_t>(static_cast<uint32_t>(c[1])) * 0xC2B2AE3D27D4EB4Full) ^
               (static_cast<uint64_t>(static_cast<uint32_t>(c[2])) * 0x165667B19E3779F9ull);
    }

    int m_dims;
    double m_size;
    std::unordered_map<uint64_t, std::vector<int>> m_cells;
};

// The a-th direction of a low-discrepancy sequence (golden angle in 2D, a
// Fibonacci sphere in 3D): nudges of successive attempts point different ways.
Eigen::VectorXd nudgeDirection(int dims, int attempt)
{
    constexpr double kGoldenAngle = 2.399963229728653;
    const double angle = kGoldenAngle * attempt;
    Eigen::VectorXd d(dims);
    if (dims == 2) {
        d << std::cos(angle), std::sin(angle);
    } else {
        const double z = 1.0 - 2.0 * ((attempt % 64) + 0.5) / 64.0;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        d << r * std::cos(angle), r * std::sin(angle), z;
    }
    return d;
}

}  // namespace

double layoutExtent(const Eigen::MatrixXd& positions)
{
    if (positions.cols() == 0)
        return 1.0;
    const double extent = (positions.rowwise().maxCoeff() - positions.rowwise().minCoeff()).maxCoeff();
    return std::isfinite(extent) && extent > 0.0 ? extent : 1.0;
}

Placement separateTargets(const Eigen::MatrixXd& positions, std::span<const Pose> poses)
{
    const int dims = static_cast<int>(positions.rows());
    const int n = static_cast<int>(positions.cols());
    const double delta = kSeparation * layoutExtent(positions);
    Placement placement;
    placement.positions = positions;
    // The grid numbers its cells with ints, so it sees each point relative to
    // the first and clamped to 2^30 cells (positions near 1e308 would
    // overflow them). Moving all points alike and clamping move no two points
    // apart, so no neighbour within delta is missed; a NaN counts as 0. The
    // cells are never smaller than the smallest normal double: a delta that
    // underflowed to 0 crowds nothing.
    const double cellSize = std::max(delta, 0x1p-1022);
    const double reach = std::ldexp(cellSize, 30);
    const Eigen::VectorXd origin = n > 0 ? Eigen::VectorXd(positions.col(0)) : Eigen::VectorXd::Zero(dims);
    auto onGrid = [&](const Eigen::VectorXd& p) {
        Eigen::VectorXd q = p - origin;
        for (double& v : q)
            v = std::isnan(v) ? 0.0 : std::clamp(v, -reach, reach);
        return q;
    };
    TargetGrid grid(dims, cellSize);
    std::vector<int> targetColumn;  // per target, its column in placement.positions
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd p = positions.col(i);
        int same = -1;
        bool crowded = false;
        grid.forNear(onGrid(p), [&](int t) {
            const int column = targetColumn[t];
            if ((placement.positions.col(column) - p).norm() >= delta)
                return;
            if (same < 0 && samePose(poses[placement.targetFrames[t]], poses[i]))
                same = t;
            crowded = true;
        });
        if (same >= 0) {
            placement.positions.col(i) = placement.positions.col(targetColumn[same]);
            continue;
        }
        // A different pose where another target stands: step off it, a
        // little further each attempt, until no target is within delta.
        for (int attempt = 1; crowded && attempt < 10000; ++attempt) {
            const Eigen::VectorXd candidate =
                positions.col(i) + delta * (1.0 + 0.25 * attempt) * nudgeDirection(dims, attempt);
            crowded = false;
            grid.forNear(onGrid(candidate), [&](int t) {
                if ((placement.positions.col(targetColumn[t]) - candidate).norm() < delta)
                    crowded = true;
            });
            p = candidate;
        }
        placement.positions.col(i) = p;
        grid.insert(onGrid(p), static_cast<int>(placement.targetFrames.size()));
        placement.targetFrames.push_back(i);
        targetColumn.push_back(i);
    }
    return placement;
}

Eigen::Vector3d toVector3(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int d = 0; d < std::min<int>(3, static_cast<int>(v.size())); ++d)
        out[d] = v[d];
    return out;
}

std::vector<Eigen::Vector3d> rootRelativePositions(const Skeleton& skeleton, const Pose& pose)
{
    std::vector<Eigen::Vector3d> positions = forwardKinematics(skeleton, pose);
    if (positions.empty())
        return positions;
    const Eigen::Vector3d root = positions.front();
    for (auto& p : positions)
        p -= root;
    return positions;
}

double meanPointDistance(const Skeleton& skeleton, std::span<const Eigen::Vector3d> a,
                         std::span<const Eigen::Vector3d> b)
{
    const size_t n = std::min(a.size(), b.size());
    if (n == 0)
        return 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i)
        sum += (a[i] - b[i]).norm();
    const double height = skeleton.height();
    const double perUnit = height > 0.0 ? 100.0 / height : 1.0;
    return sum / static_cast<double>(n) * perUnit;
}

std::string clipStem(const std::string& path)
{
    const size_t slash = path.find_last_of("/\\");
    std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = name.find_last_of('.');
    if (dot != std::string::npos && dot > 0)
        name.resize(dot);
    return name.empty() ? std::string("clip") : name;
}

int upAxis(const Motion& motion)
{
    return estimateGround(motion).upAxis;
}

void keepHorizontalRoot(const Skeleton& skeleton, int up, const Pose& from, Pose& to)
{
    if (skeleton.jointCount() == 0)
        return;
    const int slot = skeleton.joint(0).translationSlot;
    if (slot < 0 || slot >= static_cast<int>(from.translations.size()) ||
        slot >= static_cast<int>(to.translations.size()))
        return;
    for (int axis = 0; axis < 3; ++axis)
        if (axis != up)
            to.translations[slot][axis] = from.translations[slot][axis];
}

}  // namespace kinema::intern
