#pragma once

#include <pcl_isomatch/impl/laplace_beltrami_feature.hpp>
#include <pcl_isomatch/laplace_beltrami_spectrum.h>
#include <pcl_isomatch/spectral_descriptors.h>

namespace pcl
{
namespace isomatch
{
template <typename PointInT, typename PointOutT>
void
LaplaceBeltramiSpectrum<PointInT, PointOutT>::computeFeature (PointCloudOut &output)
{
  constexpr int count = PointOutT::descriptorSize ();
  if (this->eigenpair_count_ < count + 1)
    return this->fail ("the spectrum needs " + std::to_string (count + 1) + " eigenpairs, not " +
                           std::to_string (this->eigenpair_count_),
                       output);
  if (!this->computeEigenpairs ())
    return output.clear ();
  const Eigen::VectorXd values = shapeDNA (*this->getEigenpairs (), count, scale_invariant_);
  if (values.size () != count)
    return this->fail ("the eigenpairs given hold fewer than " + std::to_string (count + 1) + " pairs", output);
  // A global descriptor: one point, whatever the indices (as pcl::ESFEstimation).
  output.resize (1);
  output.width = 1;
  output.height = 1;
  output.is_dense = true;
  for (int k = 0; k < count; ++k)
    output[0].histogram[k] = static_cast<float> (values (k));
}
} // namespace isomatch
} // namespace pcl
