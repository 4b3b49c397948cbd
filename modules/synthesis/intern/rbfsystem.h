#pragma once

#include "rbfgeometry.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>

#include <functional>
#include <memory>
#include <string>

namespace kinema::rbf {

// The saddle point system of eq. 1 over the distinct targets of a Geometry,
//     K = [Phi P; P^T 0],  Phi_ij = |u_i - u_j|,  P_i = polynomial(u_i),
// factored once and extended by bordering when targets are added.
//
// Base factorisation: P = Q [R; 0] by q Householder reflections, so w = Q y
// with y = [y1; y2] turns the side conditions into R^T y1 = g and leaves
//     (Q2^T Phi Q2) y2 = Q2^T f - Q2^T Phi Q1 y1.
// Q2 spans the vectors orthogonal to the polynomials, constants included, on
// which |r| is strictly negative definite for distinct points, so
// M = -Q2^T Phi Q2 has a Cholesky factor: n^3/3 flops instead of the 2n^3/3
// of an LU of K, and a breakdown names a numerical (not structural) problem.
//
// Borders: targets added later form [K0 B; B^T C]; with G = K0^{-1} B and the
// Schur complement S = C - B^T G (small, LU), a solve costs one base solve
// plus O(n k) per column, and an addition of k targets O(n^2 k) instead of
// O(n^3). The caller refactors from scratch once the border passes 10% of the
// base (then S's LU and the O(n k m) border terms in every value update stop
// being small next to a fresh factorisation).
//
// Unknowns are ordered as Geometry::basisRow: one weight per distinct target
// (base then border), then the q polynomial coefficients.
class System {
public:
    // Factors the base system over every point of `geometry`. Returns "" or
    // the reason ("cancelled", or the pair of targets, by index into
    // geometry.points, that are too close to separate numerically).
    std::string factor(std::shared_ptr<const Geometry> geometry, const std::function<bool(double)>& progress,
                       double progressShare);
    // `geometry` holds the current points plus `added` new ones at the end
    // (same normalisation and span). Extends the border.
    std::string extend(std::shared_ptr<const Geometry> geometry, int added);

    int baseCount() const { return m_base ? m_base->n : 0; }
    int borderCount() const { return static_cast<int>(m_border.cols()); }
    const std::shared_ptr<const Geometry>& geometry() const { return m_geometry; }

    // Coefficients ((N + q) x m) for values (N x m) at the distinct targets;
    // keeps the base part so that extend() + borderValues() is cheap.
    std::string solveValues(const Eigen::MatrixXd& values, Eigen::MatrixXd& coefficients,
                            const std::function<bool(double)>& progress = {}, double progressStart = 0.0);
    // After extend(): the coefficients for the previous values plus the new
    // targets' values (added x m), O(N k m), no base solve.
    void borderValues(const Eigen::MatrixXd& borderValues, Eigen::MatrixXd& coefficients);
    // K^{-1} rhs for a general right-hand side in the same ordering.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

private:
    struct Base {
        int n = 0, q = 0;
        Eigen::HouseholderQR<Eigen::MatrixXd> qr;  // of P, n x q
        Eigen::MatrixXd b11, b12;                  // Q1^T Phi Q1, Q1^T Phi Q2
        // Q^T Phi Q, whose trailing (n-q) square holds the Cholesky factor L
        // of M (lower triangle) once factored; the rest is left as is.
        Eigen::MatrixXd transformed;
    };
    // K0^{-1} [f; g] (rows n then q); columns processed in chunks for progress.
    Eigen::MatrixXd solveBase(const Eigen::Ref<const Eigen::MatrixXd>& rhs,
                              const std::function<bool(double)>& progress = {}, double progressStart = 0.0,
                              double progressShare = 0.0) const;
    // The base-ordered column of K for point `point` of the geometry.
    Eigen::MatrixXd borderColumns(int first, int count) const;
    void assemble(const Eigen::MatrixXd& baseSolution, const Eigen::MatrixXd& borderSolution,
                  Eigen::MatrixXd& coefficients) const;

    std::shared_ptr<const Geometry> m_geometry;
    std::shared_ptr<const Base> m_base;  // immutable, shared by copies
    Eigen::MatrixXd m_border;            // B, (n + q) x k
    Eigen::MatrixXd m_borderSolved;      // G = K0^{-1} B
    Eigen::MatrixXd m_schur;             // S = C - B^T G
    Eigen::PartialPivLU<Eigen::MatrixXd> m_schurLu;
    Eigen::MatrixXd m_baseSolution;   // K0^{-1} [V_base; 0] of the last values
    Eigen::MatrixXd m_borderTargets;  // the border targets' values
};

}  // namespace kinema::rbf
