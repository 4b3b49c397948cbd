#include "posesimilarity.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kFlat = 1e-24;

bool allFinite(const PoseFeatureVector& v)
{
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

double PoseSimilarity::correlation(const PoseFeatureVector& a, const PoseFeatureVector& b)
{
    if (!allFinite(a) || !allFinite(b))
        return 0.0;
    // Scaled to a largest magnitude of 1 first (r does not change), so that
    // squared deviations can neither overflow nor underflow.
    const auto largest = [](const PoseFeatureVector& v) {
        double m = 0.0;
        for (double x : v)
            m = std::max(m, std::abs(x));
        return m;
    };
    const double scaleA = largest(a), scaleB = largest(b);
    const double invA = scaleA > 0.0 ? 1.0 / scaleA : 0.0;
    const double invB = scaleB > 0.0 ? 1.0 / scaleB : 0.0;
    double meanA = 0.0, meanB = 0.0;
    for (int i = 0; i < kPoseFeatureCount; ++i) {
        meanA += a[i] * invA;
        meanB += b[i] * invB;
    }
    meanA /= kPoseFeatureCount;
    meanB /= kPoseFeatureCount;
    double sab = 0.0, saa = 0.0, sbb = 0.0;
    for (int i = 0; i < kPoseFeatureCount; ++i) {
        const double da = a[i] * invA - meanA;
        const double db = b[i] * invB - meanB;
        sab += da * db;
        saa += da * da;
        sbb += db * db;
    }
    // After the scaling a vector with a profile has saa of order 1; what is
    // left at this level is rounding noise of equal values.
    const bool flatA = saa <= kFlat;
    const bool flatB = sbb <= kFlat;
    if (flatA && flatB)
        return a == b ? 1.0 : 0.0;
    if (flatA || flatB)
        return 0.0;
    const double s = sab / std::sqrt(saa * sbb);
    if (!std::isfinite(s))
        return 0.0;
    return std::clamp(s, -1.0, 1.0);
}

PoseSimilarity::PoseSimilarity(std::span<const PoseFeatureVector> frameFeatures, Normalization normalization)
    : m_features(frameFeatures.begin(), frameFeatures.end())
    , m_normalization(normalization)
{
    if (normalization != Normalization::Standardize || m_features.empty())
        return;
    for (int k = 0; k < kPoseFeatureCount; ++k) {
        // Non-finite samples are ignored for the statistics and become 0 (the mean).
        double sum = 0.0, count = 0.0;
        for (const auto& f : m_features)
            if (std::isfinite(f[k])) {
                sum += f[k];
                count += 1.0;
            }
        const double mean = count > 0.0 ? sum / count : 0.0;
        double ss = 0.0;
        for (const auto& f : m_features)
            if (std::isfinite(f[k]))
                ss += (f[k] - mean) * (f[k] - mean);
        const double sd = count > 0.0 ? std::sqrt(ss / count) : 0.0;
        // A constant feature (a missing role gives a zero column) carries no
        // information about the pose: it becomes 0 everywhere instead of 0/0.
        const bool constant = !(sd > 1e-12 * (std::abs(mean) + 1.0));
        for (auto& f : m_features)
            f[k] = (constant || !std::isfinite(f[k])) ? 0.0 : (f[k] - mean) / sd;
    }
}

double PoseSimilarity::similarity(int frameA, int frameB) const
{
    if (frameA < 0 || frameB < 0 || frameA >= frameCount() || frameB >= frameCount())
        return 0.0;
    return correlation(m_features[frameA], m_features[frameB]);
}

std::vector<int> PoseSimilarity::similarKeyPoses(std::span<const int> keyFrames, int chosen, double threshold,
                                                 bool includeSelf) const
{
    std::vector<int> out;
    if (chosen < 0 || chosen >= static_cast<int>(keyFrames.size()))
        return out;
    const int frame = keyFrames[chosen];
    if (frame < 0 || frame >= frameCount())
        return out;
    for (int k = 0; k < static_cast<int>(keyFrames.size()); ++k) {
        if (k == chosen) {
            if (includeSelf)
                out.push_back(k);
            continue;
        }
        const double s = similarity(frame, keyFrames[k]);
        if (s > 0.0 && s >= threshold)
            out.push_back(k);
    }
    return out;
}

std::vector<int> PoseSimilarity::similarKeyFrames(std::span<const int> keyFrames, int frame, double threshold,
                                                  bool includeSelf) const
{
    std::vector<int> out;
    if (frame < 0 || frame >= frameCount())
        return out;
    for (int keyFrame : keyFrames) {
        if (keyFrame == frame && !includeSelf)
            continue;
        const double s = similarity(frame, keyFrame);
        if (keyFrame == frame || (s > 0.0 && s >= threshold))
            out.push_back(keyFrame);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace kinema
