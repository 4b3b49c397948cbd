#pragma once

#include "rbfgeometry.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kinema::rbf {

// The saddle point system of eq. 1 over the distinct targets of a Geometry,
//     K = [Phi P; P^T 0],  Phi_ij = |u_i - u_j|,  P_i = polynomial(u_i),
// factored once and followed through later changes by bordering.
//
// Base factorisation: P = Q [R; 0] by q Householder reflections, so w = Q y
// with y = [y1; y2] turns the side conditions into R^T y1 = g and leaves
//     (Q2^T Phi Q2) y2 = Q2^T f - Q2^T Phi Q1 y1.
// Q2 spans the vectors orthogonal to the polynomials, constants included, on
// which |r| is strictly negative definite for distinct points, so
// M = -Q2^T Phi Q2 has a Cholesky factor: n^3/3 flops instead of the 2n^3/3
// of an LU of K, and a breakdown names a numerical (not structural) problem.
//
// Changes after the factorisation are border unknowns [K0 W; W^T D] beside
// the base system K0, solved through the Schur complement S = D - W^T K0^-1 W
// (small, LU): a solve costs one base solve plus O(n b) per column. Two kinds:
//  - a point: the weight of a target added later, or of a base target that
//    moved or took another value; its column is its distances to the base
//    points (as factored) and its polynomial terms;
//  - a release: the column e_r, which frees base equation r (its multiplier
//    absorbs whatever row r asks) and holds base weight r at zero. A base
//    target that changed is a release of its old equation plus a point for
//    its new one: moving one target is a rank-2 change of K, two unknowns,
//    two base solves (O(n^2)) and O(n m) for the values, instead of O(n^3).
// Entries of a released row or column never matter, so a point's column
// depends on its own position only, and each Schur entry on its pair only:
// the system is a function of the base and the list of changed points, and
// a point that returns to its base position and value drops its unknowns,
// giving back the coefficients it had before bit for bit. The caller
// refactors from scratch once the border passes 10% of the base (then S's LU
// and the O(n b m) border terms in every value update stop being small next
// to a fresh factorisation).
//
// Unknowns are ordered as Geometry::basisRow: one weight per distinct target
// (base then added ones), then the q polynomial coefficients.
class System {
public:
    // Factors the base system over every point of `geometry`. Returns "" or
    // the reason ("cancelled", or "not definite": points too close to
    // separate numerically).
    std::string factor(std::shared_ptr<const Geometry> geometry, const std::function<bool(double)>& progress,
                       double progressShare);
    // Coefficients ((N + q) x m) for values (N x m) at the distinct targets;
    // they become the base's values, so only moved points stay bordered.
    std::string solveValues(const Eigen::MatrixXd& values, Eigen::MatrixXd& coefficients,
                            const std::function<bool(double)>& progress = {}, double progressStart = 0.0);
    // `geometry` holds the current points plus `added` new ones at the end
    // (same normalisation and span), with their values (added x m). O(n^2 k).
    std::string extend(std::shared_ptr<const Geometry> geometry, const Eigen::MatrixXd& addedValues,
                       Eigen::MatrixXd& coefficients);
    // `geometry` holds the same points (normalisation and span too), some of
    // them elsewhere; `values` (N x m) every point's value now. Each point
    // whose place or value differs from what the system has is bordered
    // again (or drops its border, back where and as it was factored).
    // "not definite" when the changed system is numerically singular; the
    // system is then in an unspecified state (the caller works on a copy).
    std::string update(std::shared_ptr<const Geometry> geometry, const Eigen::MatrixXd& values,
                       Eigen::MatrixXd& coefficients);

    int baseCount() const { return m_base ? m_base->n : 0; }
    // Border unknowns: one per added point, two per changed base point.
    int borderCount() const { return static_cast<int>(m_unknowns.size()); }
    // Border unknowns `update` would need for `geometry` and `values`.
    int borderCountFor(const Geometry& geometry, const Eigen::MatrixXd& values) const;
    const std::shared_ptr<const Geometry>& geometry() const { return m_geometry; }

    // K^{-1} rhs for a general right-hand side in the same ordering.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;
    // How far a solution x ((N + q) entries) for values f (N) is from
    // solving the system, from the points themselves, O(N^2): the largest
    // |f(u_i) - f_i| over the points (the interpolation error at the
    // targets), and the side conditions' largest |sum_i w_i P_k(u_i)|
    // relative to sum_i |w_i P_k(u_i)|.
    struct Residual {
        double targets = 0.0, sideConditions = 0.0;
    };
    Residual residual(const Eigen::VectorXd& x, const Eigen::VectorXd& f) const;

private:
    struct Base {
        int n = 0, q = 0;
        Eigen::HouseholderQR<Eigen::MatrixXd> qr;  // of P, n x q
        Eigen::MatrixXd b11, b12;                  // Q1^T Phi Q1, Q1^T Phi Q2
        // Q^T Phi Q, whose trailing (n-q) square holds the Cholesky factor L
        // of M (lower triangle) once factored; the rest is left as is.
        Eigen::MatrixXd transformed;
        std::shared_ptr<const Geometry> geometry;  // the points as factored
    };
    struct Unknown {
        int point = 0;         // the geometry's point; for a release, the base point it frees
        bool release = false;  // else the weight of `point`
    };
    // K0^{-1} [f; g] (rows n then q); columns processed in chunks for progress.
    Eigen::MatrixXd solveBase(const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                              const std::function<bool(double)>& progress = {}, double progressStart = 0.0,
                              double progressShare = 0.0) const;
    // The base-ordered column of K for the normalised position u.
    void pointColumn(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> column) const;
    // Unknown `a`'s column of W and row of the border's right-hand side.
    void setColumn(int a, const Eigen::Ref<const Eigen::VectorXd>& solved);
    void setRhs(int a, const Eigen::MatrixXd& values);
    // Recomputes the Schur entries of the unknowns from `first` on and those
    // in `changed`, with every other unknown, then the LU and coefficients.
    std::string finish(int first, const std::vector<int>& changed, Eigen::MatrixXd& coefficients);
    void removeUnknowns(const std::vector<char>& drop);
    bool atBase(int point, const Geometry& geometry, const Eigen::MatrixXd& values) const;
    void assemble(const Eigen::MatrixXd& baseSolution, const Eigen::MatrixXd& borderSolution,
                  Eigen::MatrixXd& coefficients) const;

    std::shared_ptr<const Geometry> m_geometry;  // the points now
    std::shared_ptr<const Base> m_base;          // immutable, shared by copies
    // K0^{-1} [V; 0] for the base values V (n x m): shared by copies, so a
    // copy made to try a change costs only the border.
    std::shared_ptr<const Eigen::MatrixXd> m_baseSolution, m_baseValues;
    std::vector<Unknown> m_unknowns;
    std::vector<int> m_unknownOf;  // per point, its weight's unknown or -1 (a base weight)
    Eigen::MatrixXd m_border;        // W, (n + q) x b
    Eigen::MatrixXd m_borderSolved;  // G = K0^{-1} W
    Eigen::MatrixXd m_schur;         // S = D - W^T G
    Eigen::PartialPivLU<Eigen::MatrixXd> m_schurLu;
    Eigen::MatrixXd m_borderValues;  // per unknown its value (zeros for a release), b x m
    Eigen::MatrixXd m_borderRhs;     // the same less W^T K0^{-1} [V; 0]
};

}  // namespace kinema::rbf
