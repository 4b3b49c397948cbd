#pragma once

#include "posefeatures.h"

#include <analysis/analysisexport.h>

#include <span>
#include <vector>

namespace kinema {

// Pose similarity of Timeline-based motion editing (eq. 1): the Pearson correlation of two
// poses' 17 feature values, taken across the features. 1 means the two feature
// profiles have the same shape, -1 the mirrored shape.
//
// Raw features of any two upright poses already share most of their shape
// (hands are always higher than feet, the pelvis height dominates ...), so on a
// walk nearly every pair correlates above 0.7. Normalization::Standardize
// therefore first rescales every feature to zero mean and unit deviation over
// the clip's frames: the correlation then compares how two poses deviate from
// the clip's average pose, which is what makes "similar" discriminate. `None`
// is eq. 1 on the raw values, as printed.
class KINEMA_ANALYSIS_EXPORT PoseSimilarity {
public:
    static constexpr double kDefaultThreshold = 0.7;

    enum class Normalization { None, Standardize };

    // Eq. 1 on two feature vectors. Always in [-1, 1], never NaN: a vector
    // without variance (all features equal) has no profile to correlate, so
    // two such vectors give 1 when they are equal and 0 otherwise, and one such
    // vector against any other gives 0. Non-finite values give 0.
    static double correlation(const PoseFeatureVector& a, const PoseFeatureVector& b);

    PoseSimilarity() = default;
    // `frameFeatures` is one feature vector per frame of a clip (PoseFeatures::compute).
    explicit PoseSimilarity(std::span<const PoseFeatureVector> frameFeatures,
                            Normalization normalization = Normalization::Standardize);

    int frameCount() const { return static_cast<int>(m_features.size()); }
    Normalization normalization() const { return m_normalization; }
    // The (normalised) features that similarity() correlates.
    const PoseFeatureVector& features(int frame) const { return m_features[frame]; }

    // Similarity of two frames of the clip; 0 for frames out of range.
    double similarity(int frameA, int frameB) const;

    // The key poses similar to the chosen one, as the paper's editing
    // propagation selects them: every key pose k with s(chosen, k) >= threshold
    // and s > 0 (the paper asks for a positive correlation even when a caller
    // passes a threshold <= 0). `keyFrames` are frame indices; `chosen` is an
    // index into `keyFrames`; the result holds indices into `keyFrames`,
    // ascending. The chosen key pose itself is left out unless `includeSelf`.
    // Out-of-range input gives an empty result.
    std::vector<int> similarKeyPoses(std::span<const int> keyFrames, int chosen, double threshold = kDefaultThreshold,
                                     bool includeSelf = false) const;
    // Same for any frame (not necessarily a key pose): the frame indices of the
    // key poses similar to `frame`, ascending; `frame` itself is left out
    // unless `includeSelf`.
    std::vector<int> similarKeyFrames(std::span<const int> keyFrames, int frame, double threshold = kDefaultThreshold,
                                      bool includeSelf = false) const;

private:
    std::vector<PoseFeatureVector> m_features;
    Normalization m_normalization = Normalization::Standardize;
};

}  // namespace kinema
