#pragma once

// Private to the synthesis module: the small linear algebra the projections,
// LAMP and view selection share.

#include <Eigen/Core>

#include <string>

namespace kinema::intern {

// An eigenvector's sign is arbitrary; fixing it makes layouts reproducible
// (the same data gives the same picture, not its mirror): the entry of
// largest magnitude, the first one on a tie, is made positive.
void fixSign(Eigen::Ref<Eigen::VectorXd> axis);

// The `dims` principal axes of the columns of `data` (rows x dims, by
// decreasing variance, signs fixed) and their variances. Axes beyond the
// data's rank are still orthonormal (the eigen solver's, signs fixed); when
// dims exceeds the row count the extra columns are zero.
struct PrincipalAxes {
    Eigen::VectorXd mean;
    Eigen::MatrixXd axes;       // rows x dims
    Eigen::VectorXd variances;  // dims
};
PrincipalAxes principalAxes(const Eigen::MatrixXd& data, int dims);

// Throws std::invalid_argument("<what>: <entry> is not finite") on the first
// NaN or infinity, naming its row and column.
void requireFinite(const Eigen::MatrixXd& m, const char* what);

}  // namespace kinema::intern
