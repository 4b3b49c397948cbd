#pragma once

#include <analysis/posedistance.h>
#include <motion/forwardkinematics.h>
#include <motion/motion.h>
#include <synthesis/synthesisexport.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

namespace kinema {

enum class PoseMetric : unsigned char { Positional, Rotational };  // spatial-keyframes eq. 1 / eq. 2
enum class ProjectionMethod : unsigned char { Pca, Mds, Force, Lamp };
KINEMA_SYNTHESIS_EXPORT std::string_view
projectionMethodName(ProjectionMethod method);  // "pca", "mds", "force", "lamp"
KINEMA_SYNTHESIS_EXPORT std::optional<ProjectionMethod> projectionMethodFromName(std::string_view name);

// Frames of a clip as vectors whose squared Euclidean distance is the chosen
// pose distance exactly: eq. 1 (weighted world positions, root-aligned and
// scale-free as PoseDistance's PoseSpace says) or eq. 2 (per joint the
// entries of q q^T, for which ||qq^T - pp^T||^2 / 2 = 1 - <q,p>^2, plus the
// weighted root position). Columns are frames: features x frames.
//
// This short form uses PoseDistance's default weights, the clip's own
// estimateGround() and featureSpace() below. Frames [first, first + count)
// are clamped to the clip (count < 0: to the end); an empty range gives
// features x 0.
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd poseFeatureMatrix(const Motion& motion, PoseMetric metric, int first = 0,
                                                          int count = -1);
// The default space: root-aligned and scale-free. Layouts and clusters are
// about the shape of a pose: the same step taken two metres further along
// the walk, or facing the other way, should land on the same spot (eq. 1 in
// world space spreads a walk cycle along its path instead), and dividing by
// the skeleton's height makes distances fractions of height, so clips in
// centimetres and CMU units share tolerances and mix in one space.
KINEMA_SYNTHESIS_EXPORT PoseSpace featureSpace();
// Full form. Eq. 1: rows are sqrt(w_i) times each point's position in
// `space` (3 x pointCount rows), so ||f_a - f_b||^2 equals
// distance.positional(m, a, ground, m, b, ground, space). Eq. 2: per joint
// sqrt(w_j / 2) times the 10 independent entries of q q^T (q the normalised
// local rotation, the root's without its heading when rootAligned), the
// off-diagonal ones times sqrt(2), then sqrt(w_0) times the root position
// (10 x jointCount + 3 rows, w_0 scaled as PoseDistance::rotational does),
// so ||f_a - f_b||^2 equals distance.rotational(m, a, ground, m, b, ground,
// space). Both identities hold to rounding (tests/synthesis/test_projection).
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd poseFeatureMatrix(const Motion& motion, PoseMetric metric,
                                                          const PoseDistance& distance, const Ground& ground,
                                                          PoseSpace space, int first = 0, int count = -1);

// Projections to `dims` dimensions (columns of the result are points; dims x n).
// Malformed input (wrong sizes, non-finite entries, a non-square or negative
// distance matrix, dims < 1) throws std::invalid_argument saying what is wrong.
// PCA of the columns of `data`; classical MDS of a distance matrix; the
// force scheme (Tejada et al. 2003) on a distance matrix; LAMP (Joia et al.
// 2011): every column of `data` mapped by the orthogonal affine map fitted to
// the control points nearest it, so the controls land exactly where given.
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd pcaProject(const Eigen::MatrixXd& data, int dims);
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd classicalMds(const Eigen::MatrixXd& distances, int dims);
struct ForceSchemeOptions {
    int iterations = 50;
    double step = 0.125;  // fraction of the residual moved per pair
    uint64_t seed = 1;
};
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd forceScheme(const Eigen::MatrixXd& distances, int dims = 2,
                                                    const ForceSchemeOptions& options = {});
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd lamp(const Eigen::MatrixXd& data, const Eigen::MatrixXd& controlData,
                                             const Eigen::MatrixXd& controlPositions);
// Pairwise Euclidean distances of the columns.
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd distanceMatrix(const Eigen::MatrixXd& data);

}  // namespace kinema
