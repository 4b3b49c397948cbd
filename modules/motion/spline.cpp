#include "spline.h"

namespace kinema {

template class CubicSpline<double>;
template class CubicSpline<Eigen::Vector3d>;
template class CubicSpline<Eigen::VectorXd>;

}  // namespace kinema
