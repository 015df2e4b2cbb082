#pragma once

#include <pcl_isomatch/laplace_beltrami_feature.h>
#include <pcl_isomatch/point_types.h>
#include <pcl_isomatch/spectral_descriptors.h>

namespace pcl
{
namespace isomatch
{
/** \brief The heat kernel signature (Sun, Ovsjanikov & Guibas 2009) of each input point (of the
  * indices, if set; e.g. GeodesicFPS's reference points) at T = PointOutT::descriptorSize ()
  * diffusion times, from the Laplace–Beltrami eigenpairs of the whole input
  * (LaplaceBeltramiFeature; default 51 pairs).
  *
  * By default the pairs are those of the surface scaled to unit area (SpectralScale::UNIT_AREA),
  * the scale-invariant form, and the times are heatKernelTimes (); setTimes () chooses others, in
  * the same units. A point the operator left out (another connected part, a copy) gets NaN and
  * the output is not dense.
  */
template <typename PointInT, typename PointOutT = HeatKernelSignature<16>>
class HeatKernelSignatureEstimation : public LaplaceBeltramiFeature<PointInT, PointOutT>
{
public:
  using Ptr = shared_ptr<HeatKernelSignatureEstimation<PointInT, PointOutT>>;
  using ConstPtr = shared_ptr<const HeatKernelSignatureEstimation<PointInT, PointOutT>>;
  using PointCloudOut = typename LaplaceBeltramiFeature<PointInT, PointOutT>::PointCloudOut;

  HeatKernelSignatureEstimation () { this->feature_name_ = "HeatKernelSignatureEstimation"; }

  /** \brief Raw or unit-area eigenpairs (default SpectralScale::UNIT_AREA). */
  void
  setScale (SpectralScale scale)
  {
    scale_ = scale;
  }

  /** \brief Set the diffusion times, T of them; empty (the default) for heatKernelTimes (). */
  void
  setTimes (const Eigen::VectorXd &times)
  {
    times_ = times;
  }

protected:
  void
  computeFeature (PointCloudOut &output) override;

private:
  SpectralScale scale_ = SpectralScale::UNIT_AREA;
  Eigen::VectorXd times_;
};

/** \brief The wave kernel signature (Aubry, Schlickewei & Cremers 2011) of each input point (of
  * the indices, if set) at E = PointOutT::descriptorSize () log-energies (waveKernelSignature),
  * from the eigenpairs of the whole input (LaplaceBeltramiFeature; default 51 pairs), by default
  * of the surface scaled to unit area. Points the operator left out get NaN.
  */
template <typename PointInT, typename PointOutT = WaveKernelSignature<16>>
class WaveKernelSignatureEstimation : public LaplaceBeltramiFeature<PointInT, PointOutT>
{
public:
  using Ptr = shared_ptr<WaveKernelSignatureEstimation<PointInT, PointOutT>>;
  using ConstPtr = shared_ptr<const WaveKernelSignatureEstimation<PointInT, PointOutT>>;
  using PointCloudOut = typename LaplaceBeltramiFeature<PointInT, PointOutT>::PointCloudOut;

  WaveKernelSignatureEstimation () { this->feature_name_ = "WaveKernelSignatureEstimation"; }

  /** \brief Raw or unit-area eigenpairs (default SpectralScale::UNIT_AREA). */
  void
  setScale (SpectralScale scale)
  {
    scale_ = scale;
  }

protected:
  void
  computeFeature (PointCloudOut &output) override;

private:
  SpectralScale scale_ = SpectralScale::UNIT_AREA;
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/spectral_point_signature_estimation.hpp>
#endif
