#pragma once

#include <synthesis/synthesisexport.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kinema {

// Scattered data interpolation from a 2D or 3D control space to R^m, the pose
// trees paper's eq. 1:
//     f(c) = sum_i w_i |c - c_i| + a(c),   a(c) = a_0 + A c  (linear),
// with the w_i and a found by enforcing f(c_i) = v_i at every target and
// sum_i w_i = 0, sum_i w_i c_i = 0 (the side conditions that make the
// system square and the polynomial part unique).
//
// Exact at every target; evaluation costs O(targets x value size).
// Targets may be added to a solved interpolator (addTargets), moved or given
// new values (moveTarget, updateTargets): the solution is updated through a
// bordered system over the kept factorisation, not solved again.
//
// The solution is linear in the values, so f(c) = sum_i beta_i(c) v_i with
// cardinal functions beta_i that depend only on the positions; a node whose
// targets change over time (a parent fed by its children) uses
// cardinalWeights() to re-blend those targets without solving again.
class KINEMA_SYNTHESIS_EXPORT RbfInterpolator {
public:
    RbfInterpolator();
    ~RbfInterpolator();
    RbfInterpolator(const RbfInterpolator&);
    RbfInterpolator& operator=(const RbfInterpolator&);
    RbfInterpolator(RbfInterpolator&&) noexcept;
    RbfInterpolator& operator=(RbfInterpolator&&) noexcept;

    // `positions` is dims x n (dims 2 or 3), `values` n x m (one row per
    // target). Returns an empty string on success; otherwise the reason,
    // naming the targets involved (coincident targets with different values,
    // non-finite entries, wrong sizes, ...), and the interpolator is left
    // unsolved. Degenerate layouts that admit a unique interpolant (one
    // target, collinear targets in 2D, coplanar in 3D) are solved with the
    // polynomial reduced to the targets' affine span. Coincident targets
    // (closer than 1e-9 of the layout's extent) with values equal to 1e-9
    // relative are merged into one point; with different values they are
    // refused, naming both indices. `progress` gets the
    // fraction done; returning false cancels (the result is then "cancelled").
    std::string solve(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values,
                      const std::function<bool(double)>& progress = {});
    // Appends targets (dims x k positions, k x m values) to a solved
    // interpolator and updates the solution. Same refusals as solve(); a
    // refusal leaves the previous solution untouched.
    std::string addTargets(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values);
    // Replaces the values of every target, keeping the positions (and so the
    // factorisation): O(n^2 m), no new factorisation.
    std::string setValues(const Eigen::MatrixXd& values);
    // Moves target i to `position` (dimensions() entries), keeping its value.
    std::string moveTarget(int target, const Eigen::Ref<const Eigen::VectorXd>& position);
    // Gives targets[k] the position positions.col(k) and the value row
    // values.row(k) (either may be what it was), all at once.
    //
    // Changing a target changes one row and column of the system (a rank-2
    // update): its old equation is released and its new one bordered onto
    // the kept factorisation, two solves with it (O(n^2)) the first time a
    // target changes and one after (a drag), plus O(n b m) for the values,
    // b the changed targets so far, instead of a fresh O(n^3) solve. A
    // target back where, and as, the factorisation has it drops its border,
    // so moving a target back gives the coefficients it had before, bit for
    // bit, and a drag that ends at a place gives the bits a single move
    // there gives.
    //
    // The result is a fresh solve's to rounding (within 1e-9 on the tests'
    // layouts). Each update is checked: the backward error of its solution,
    // on a fixed mix of the value columns (O(n^2)), must stay within a few
    // hundred times a fresh solve's; past that the change is ill-conditioned
    // for the kept factorisation (a target next to another) and a fresh
    // solve gives the result, the kept factorisation staying for the next
    // change. A change of structure (a target merged with a coincident one,
    // or moved onto one, or off the targets' line or plane) or changed
    // targets past 10% of the factorisation solve afresh and keep that
    // factorisation from then on.
    //
    // Same refusals as solve(), naming the targets; a refusal, or a listed
    // target out of range or listed twice, leaves the solution untouched.
    std::string updateTargets(const std::vector<int>& targets, const Eigen::MatrixXd& positions,
                              const Eigen::MatrixXd& values);
    void clear();

    bool isSolved() const;
    int dimensions() const;  // 0 before solve
    int targetCount() const;
    int valueSize() const;                     // m
    const Eigen::MatrixXd& positions() const;  // dims x n
    const Eigen::MatrixXd& values() const;     // n x m

    // f(c). `c` has dimensions() entries; `out` valueSize(). Unsolved: zeros.
    void evaluate(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) const;
    Eigen::VectorXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& c) const;

    // For a fixed set of target indices, the cardinal functions beta_i(c):
    // f(c) with those targets' values replaced by v'_i equals
    // evaluate(c) + sum_i beta_i(c) (v'_i - v_i). Preparing costs O(n^2 k),
    // each weights() call O(n k). A target merged with others at one place
    // gets 1/multiplicity of that point's weight; an index out of range gets
    // zero weights.
    class Cardinal {
    public:
        Eigen::VectorXd weights(const Eigen::Ref<const Eigen::VectorXd>& c) const;
        const std::vector<int>& targets() const { return m_targets; }

    private:
        friend class RbfInterpolator;
        std::vector<int> m_targets;
        Eigen::MatrixXd m_columns;  // (n + polynomial terms) x k
        std::shared_ptr<const void> m_owner;
    };
    Cardinal cardinalWeights(std::vector<int> targets) const;

    // The solution in single precision, for searches that evaluate thousands
    // of cursors and only compare what they give (the particle swarm of the
    // pose trees seed, §3.1): a batch of cursors is one matrix product with
    // twice the lanes and half the memory traffic of double, split over the
    // cores. The weights of nearby targets cancel, so it agrees with
    // evaluate() only to about 1e-4 of the values' magnitude (measured on
    // scattered targets with random values; smooth pose data does better):
    // enough to rank cursors, so a search re-evaluates its answer with
    // evaluate(). Independent of the interpolator once made (it keeps its
    // own copy).
    class SinglePrecision {
    public:
        int valueSize() const { return static_cast<int>(m_coefficients.rows()); }
        // f at each column of `points` (dimensions() x B) into the columns of
        // `out` (resized to valueSize() x B). A non-finite column, or any
        // column of an unsolved interpolator's copy, gives zeros. The result
        // does not depend on the number of cores.
        void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::MatrixXf& out) const;

    private:
        friend class RbfInterpolator;
        // m x (N + polynomial terms): transposed, so the product's left
        // side is packed from contiguous columns.
        Eigen::MatrixXf m_coefficients;
        std::shared_ptr<const void> m_geometry;
    };
    SinglePrecision singlePrecision() const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

// On x86_64 the solve and evaluation kernels also exist built for x86-64-v3
// (AVX2, FMA; see modules/synthesis/CMakeLists.txt) and are used when the
// processor runs them. Everything works either way; on an older processor
// the large solves take about twice as long, and synthesisCpuMessage()
// (empty when supported) says so, for the CLI and the app to log at startup.
KINEMA_SYNTHESIS_EXPORT bool synthesisCpuSupported();
KINEMA_SYNTHESIS_EXPORT std::string synthesisCpuMessage();

}  // namespace kinema
