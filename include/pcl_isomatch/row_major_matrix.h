#pragma once

#include <Eigen/Core>

namespace pcl
{
namespace isomatch
{
/** \brief The library's one dense matrix: float and row-major, so that each row is contiguous — a
  * signature's histogram, a reference point's distances, a row of matching costs, of a metric
  * space or of a depth image's pixels.
  */
using RowMajorMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
} // namespace isomatch
} // namespace pcl
