#pragma once

#include <pcl_isomatch/laplace_beltrami_feature.h>
#include <pcl_isomatch/point_types.h>

namespace pcl
{
namespace isomatch
{
/** \brief ShapeDNA (Reuter, Wolter & Peinecke 2006) as a pcl::Feature: one output point holding
  * the K = PointOutT::descriptorSize () smallest non-zero Laplace–Beltrami eigenvalues of the
  * input surface (a mesh with setInputPolygons (), else a cloud; see LaplaceBeltramiFeature).
  *
  * By default each eigenvalue is multiplied by the surface area, so the spectrum does not change
  * when the surface is scaled; setScaleInvariant (false) keeps the eigenvalues as they are, which
  * tells shapes of one class at different sizes apart. Compare two spectra with
  * shapeDNADistance ().
  */
template <typename PointInT, typename PointOutT = ShapeDNASpectrum<50>>
class LaplaceBeltramiSpectrum : public LaplaceBeltramiFeature<PointInT, PointOutT>
{
public:
  using Ptr = shared_ptr<LaplaceBeltramiSpectrum<PointInT, PointOutT>>;
  using ConstPtr = shared_ptr<const LaplaceBeltramiSpectrum<PointInT, PointOutT>>;
  using PointCloudOut = typename LaplaceBeltramiFeature<PointInT, PointOutT>::PointCloudOut;

  LaplaceBeltramiSpectrum ()
  {
    this->feature_name_ = "LaplaceBeltramiSpectrum";
    this->eigenpair_count_ = PointOutT::descriptorSize () + 1;
  }

  /** \brief Multiply the eigenvalues by the area (default true). */
  void
  setScaleInvariant (bool scale_invariant)
  {
    scale_invariant_ = scale_invariant;
  }

  /** \brief Whether the eigenvalues are multiplied by the area. */
  bool
  getScaleInvariant () const
  {
    return scale_invariant_;
  }

protected:
  void
  computeFeature (PointCloudOut &output) override;

private:
  bool scale_invariant_ = true;
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/laplace_beltrami_spectrum.hpp>
#endif
