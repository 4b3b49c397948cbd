#include "keylayout.h"

#include <analysis/keyposeextractor.h>
#include <synthesis/projection.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace kinema::intern {

namespace {

// The paper's layouts: the key poses projected as they are (Spatial
// keyframes with mocap, §III.B).
Eigen::MatrixXd projectKeys(const Eigen::MatrixXd& keyData, ProjectionMethod method)
{
    const int k = static_cast<int>(keyData.cols());
    switch (method) {
    case ProjectionMethod::Pca:
        return pcaProject(keyData, 2);
    case ProjectionMethod::Mds:
        return classicalMds(distanceMatrix(keyData), 2);
    case ProjectionMethod::Force:
        return forceScheme(distanceMatrix(keyData), 2);
    case ProjectionMethod::Lamp: {
        // LAMP needs control points already placed: about sqrt(k) of the keys,
        // spread over the clip, by the force scheme (as Joia et al. seed it);
        // the other keys follow them.
        const int controls = std::clamp(static_cast<int>(std::lround(std::sqrt(double(k)))), std::min(k, 3), k);
        const std::vector<int> picked = KeyPoseExtractor::evenlySpaced(k, controls);
        Eigen::MatrixXd controlData(keyData.rows(), static_cast<Eigen::Index>(picked.size()));
        for (size_t i = 0; i < picked.size(); ++i)
            controlData.col(static_cast<Eigen::Index>(i)) = keyData.col(picked[i]);
        const Eigen::MatrixXd controlPositions = forceScheme(distanceMatrix(controlData), 2);
        return lamp(keyData, controlData, controlPositions);
    }
    }
    return {};
}

// Arc length of the spiral r = a phi from phi = 0 to phi.
double spiralArc(double a, double phi)
{
    return 0.5 * a * (phi * std::sqrt(1.0 + phi * phi) + std::asinh(phi));
}

// The angle at which the spiral r = a phi has run `arc` further than at
// `from`: Newton's method on the convex, increasing arc length (the first
// step lands past the root, the rest approach it from above).
double spiralAngleAfter(double a, double from, double arc)
{
    const double target = spiralArc(a, from) + arc;
    double phi = from + arc / (a * std::sqrt(1.0 + from * from));
    for (int iteration = 0; iteration < 100; ++iteration) {
        const double step = (spiralArc(a, phi) - target) / (a * std::sqrt(1.0 + phi * phi));
        phi = std::max(from, phi - step);
        if (std::abs(step) <= 1e-13 * phi)
            break;
    }
    return phi;
}

}  // namespace

Eigen::MatrixXd spiralLayout(const Eigen::MatrixXd& keyData)
{
    const int k = static_cast<int>(keyData.cols());
    Eigen::MatrixXd layout = Eigen::MatrixXd::Zero(2, k);
    if (k < 2)
        return layout;
    // Twice the farthest key from the mean bounds the key set's diameter
    // without the k x k distances (10% of a long clip is thousands of keys).
    const Eigen::VectorXd mean = keyData.rowwise().mean();
    const double diameter = 2.0 * (keyData.colwise() - mean).colwise().norm().maxCoeff();
    if (!(diameter > 0.0) || !std::isfinite(diameter))
        return layout;  // one pose throughout: one spot
    const Eigen::RowVectorXd across = pcaProject(keyData, 1).row(0);
    const double low = across.minCoeff(), high = across.maxCoeff();
    const double band = high - low;  // at most the diameter: a projection never stretches
    const double middle = 0.5 * (low + high);
    // Turns a band plus a diameter apart: a key's offset keeps it within half
    // a band of its turn, so keys on neighbouring turns stay a diameter
    // apart, at least as far as any two poses. The first turn has the radius
    // of that spacing, so no offset reaches past the centre and the curve
    // bends gently where the clip starts.
    const double spacing = band + diameter;
    const double a = spacing / (2.0 * std::numbers::pi);
    double phi = 2.0 * std::numbers::pi;
    for (int i = 0; i < k; ++i) {
        if (i > 0)
            phi = spiralAngleAfter(a, phi, (keyData.col(i) - keyData.col(i - 1)).norm());
        const double radius = a * phi + (across[i] - middle);
        layout.col(i) = Eigen::Vector2d(radius * std::cos(phi), radius * std::sin(phi));
    }
    return layout;
}

Eigen::MatrixXd placeKeyPoses(const Eigen::MatrixXd& keyData, std::span<const int> keyFrames,
                              const SpatialKeyframeOptions& options)
{
    const int k = static_cast<int>(keyData.cols());
    if (k == 1)
        return Eigen::MatrixXd::Zero(2, 1);
    switch (options.layout) {
    case SpatialKeyframeOptions::Layout::Spiral:
        return spiralLayout(keyData);
    case SpatialKeyframeOptions::Layout::Projection:
        return projectKeys(keyData, options.projection);
    case SpatialKeyframeOptions::Layout::TimeLine: {
        Eigen::MatrixXd layout = Eigen::MatrixXd::Zero(2, k);
        for (int i = 0; i < k; ++i)
            layout(0, i) = keyFrames[static_cast<size_t>(i)];
        return layout;
    }
    }
    return {};
}

}  // namespace kinema::intern
