#pragma once

#include <pcl_isomatch/impl/laplace_beltrami_feature.hpp>
#include <pcl_isomatch/spectral_point_signature_estimation.h>

namespace pcl
{
namespace isomatch
{
namespace detail
{
// The rows that exist, in the order of the indices.
inline std::vector<int>
presentRows (const std::vector<int> &rows_of_indices)
{
  std::vector<int> rows;
  for (const int row : rows_of_indices)
    if (row >= 0)
      rows.push_back (row);
  return rows;
}
} // namespace detail

template <typename PointInT, typename PointOutT>
void
HeatKernelSignatureEstimation<PointInT, PointOutT>::computeFeature (PointCloudOut &output)
{
  constexpr int count = PointOutT::descriptorSize ();
  if (times_.size () != 0 && times_.size () != count)
    return this->fail (std::to_string (times_.size ()) + " times given for a signature of " + std::to_string (count),
                       output);
  if (!this->computeEigenpairs ())
    return output.clear ();
  const LaplacianEigenpairs &eigenpairs = *this->getEigenpairs ();
  const Eigen::VectorXd times = times_.size () != 0 ? times_ : heatKernelTimes (eigenpairs, count, scale_);
  const std::vector<int> rows = this->rowsOfIndices ();
  this->writePerPoint (heatKernelSignature (eigenpairs, detail::presentRows (rows), times, scale_), rows, output);
}

template <typename PointInT, typename PointOutT>
void
WaveKernelSignatureEstimation<PointInT, PointOutT>::computeFeature (PointCloudOut &output)
{
  if (!this->computeEigenpairs ())
    return output.clear ();
  const LaplacianEigenpairs &eigenpairs = *this->getEigenpairs ();
  if (eigenpairs.values.size () < 3)
    return this->fail ("the wave kernel needs at least 3 eigenpairs", output);
  const std::vector<int> rows = this->rowsOfIndices ();
  this->writePerPoint (
      waveKernelSignature (eigenpairs, detail::presentRows (rows), PointOutT::descriptorSize (), scale_), rows, output);
}
} // namespace isomatch
} // namespace pcl
