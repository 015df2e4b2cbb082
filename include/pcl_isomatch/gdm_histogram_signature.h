#pragma once

#include <pcl_isomatch/point_types.h>
#include <pcl_isomatch/signature_pipeline.h>

#include <pcl/features/feature.h>

#include <Eigen/Core>

#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The isometry-invariant GDM signature of a point set surface as a pcl::Feature
  * (Ruggeri & Saupe 2008, "Isometry-invariant matching of point set surfaces", §3–§5).
  *
  * The input cloud (restricted to the indices, if any) with its normals is one shape, thinned to
  * at most getMaxGraphPoints () points when larger. Its eSIG approximates geodesics; N reference
  * points are chosen on it (farthest point or uniform sampling); and each becomes one row of
  * signatureColumns () values: the histogram of its geodesic distances, then any local bins and
  * spectrum values (SignatureParameters). The output is N points (width N, height 1), in the
  * order of selection. The signature is invariant to rigid motions, uniform scaling and, up to
  * the eSIG's accuracy, isometric bending.
  *
  * The settings are SignatureParameters, with its defaults: the Feature computes exactly what
  * computeSignature () and the apps (`pcl_isomatch_signature -method gdm`) compute for the same
  * settings, and the default point type holds the default rows. PointOutT must hold exactly
  * signatureColumns () values; compute () refuses another with a PCL_ERROR rather than cut or
  * pad rows. setParameters (paperSignatureParameters ()) with PointOutT = GDMHistogram<16> is
  * the paper's method exactly.
  *
  * A global descriptor: setKSearch () sets the eSIG's k, a search structure given with
  * setSearchMethod () serves the eSIG's neighbour queries (without one, the eSIG's own grid
  * gives the same graph), and a radius must not be set. A search surface other than the input
  * is not supported.
  */
template <typename PointInT, typename PointNT, typename PointOutT = GDMHistogram<kDefaultSignatureColumns>>
class GDMHistogramSignature : public pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>
{
public:
  using Ptr = shared_ptr<GDMHistogramSignature<PointInT, PointNT, PointOutT>>;
  using ConstPtr = shared_ptr<const GDMHistogramSignature<PointInT, PointNT, PointOutT>>;
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;

  GDMHistogramSignature ()
  {
    feature_name_ = "GDMHistogramSignature";
    k_ = parameters_.k;
    search_radius_ = 0;
  }

  /** \brief Set every setting at once, e.g. paperSignatureParameters (); k also becomes the
      * Feature's setKSearch ().
      * \param[in] parameters the settings, checked by compute () (SignatureParameters::validate)
      */
  void
  setParameters (const SignatureParameters &parameters)
  {
    parameters_ = parameters;
    k_ = parameters.k;
  }

  /** \brief The settings compute () uses, with k from setKSearch (). */
  SignatureParameters
  getParameters () const
  {
    SignatureParameters parameters = parameters_;
    parameters.k = k_;
    return parameters;
  }

  /** \brief Set the number N of reference points, and of output histograms.
      * \param[in] n at least 2 (default GeodesicFPS::kDefaultReferencePoints)
      */
  void
  setNumberOfReferencePoints (int n)
  {
    parameters_.reference_points = n;
  }

  /** \brief The number N of reference points. */
  int
  getNumberOfReferencePoints () const
  {
    return parameters_.reference_points;
  }

  /** \brief Choose farthest point (the paper's FPS) or uniform (US) sampling.
      * \param[in] method the sampling method (default SamplingMethod::FARTHEST_POINT)
      */
  void
  setSamplingMethod (SamplingMethod method)
  {
    parameters_.sampling = method;
  }

  /** \brief The sampling method. */
  SamplingMethod
  getSamplingMethod () const
  {
    return parameters_.sampling;
  }

  /** \brief Set the largest unsigned angle between the normals of two eSIG neighbours.
      * \param[in] radians in (0, π]; π/2 or more disables the test (default kSignatureMaxNormalAngle, 30°)
      */
  void
  setMaxNormalAngle (float radians)
  {
    parameters_.max_normal_angle = radians;
  }

  /** \brief The largest unsigned angle between the normals of two eSIG neighbours. */
  float
  getMaxNormalAngle () const
  {
    return parameters_.max_normal_angle;
  }

  /** \brief Set the seed of uniform sampling; farthest point sampling ignores it.
      * \param[in] seed the seed (default 0)
      */
  void
  setSeed (unsigned seed)
  {
    parameters_.seed = seed;
  }

  /** \brief The seed of uniform sampling. */
  unsigned
  getSeed () const
  {
    return parameters_.seed;
  }

  /** \brief Set the number of threads; the output is the same for any number.
      * \param[in] nr_threads the number of threads, 0 for one per processor (default)
      */
  void
  setNumberOfThreads (unsigned int nr_threads = 0)
  {
    parameters_.threads = static_cast<int> (nr_threads);
  }

  /** \brief Set M: a shape of more points is first thinned to at most M evenly spread ones
      * (PoissonDiskThinning), on which the geodesics are computed.
      * \param[in] max_points 0 never thins; else at least N and above k (default
      * kDefaultMaxGraphPoints)
      */
  void
  setMaxGraphPoints (std::size_t max_points)
  {
    parameters_.max_graph_points = max_points;
  }

  /** \brief The largest number of points the geodesics are computed on, 0 for no limit. */
  std::size_t
  getMaxGraphPoints () const
  {
    return parameters_.max_graph_points;
  }

  /** \brief Choose what the histograms count: the paper's GDM rows or the distances to every
      * surface point.
      * \param[in] source the source (default HistogramSource::SURFACE)
      */
  void
  setHistogramSource (HistogramSource source)
  {
    parameters_.histogram_source = source;
  }

  /** \brief What the histograms count. */
  HistogramSource
  getHistogramSource () const
  {
    return parameters_.histogram_source;
  }

  /** \brief Choose where the histograms' bins end: the paper's maximum or a multiple of the
      * mean distance.
      * \param[in] range the range (default HistogramRange::MEAN)
      */
  void
  setHistogramRange (HistogramRange range)
  {
    parameters_.histogram_range = range;
  }

  /** \brief Where the histograms' bins end. */
  HistogramRange
  getHistogramRange () const
  {
    return parameters_.histogram_range;
  }

  /** \brief The cloud indices of the reference points of the last compute (), in row order. */
  const std::vector<pcl::index_t> &
  getReferenceIndices () const
  {
    return last_.reference_indices;
  }

  /** \brief The N×N geodesic distances between the reference points of the last compute (),
      * in the cloud's units (before normalisation).
      */
  const Eigen::MatrixXf &
  getGeodesicDistanceMatrix () const
  {
    return last_.gdm;
  }

  /** \brief Compute the signature: N rows, or an empty cloud (after a PCL_ERROR).
      * \param[out] output the signature, one point per reference point
      */
  void
  compute (PointCloudOut &output);

protected:
  using pcl::Feature<PointInT, PointOutT>::feature_name_;
  using pcl::Feature<PointInT, PointOutT>::getClassName;
  using pcl::Feature<PointInT, PointOutT>::indices_;
  using pcl::Feature<PointInT, PointOutT>::fake_indices_;
  using pcl::Feature<PointInT, PointOutT>::k_;
  using pcl::Feature<PointInT, PointOutT>::search_radius_;
  using pcl::Feature<PointInT, PointOutT>::input_;
  using pcl::Feature<PointInT, PointOutT>::surface_;
  using pcl::Feature<PointInT, PointOutT>::tree_;
  using pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>::normals_;

  /** \brief Run the stages on the input and fill \a output with the histograms. */
  void
  computeFeature (PointCloudOut &output) override;

private:
  SignatureParameters parameters_;
  SignatureResult last_;
  /** Whether the search structure was given by the user, not made by initCompute (which is
      * the one remembered). */
  bool user_search_ = false;
  typename pcl::Feature<PointInT, PointOutT>::KdTreePtr made_search_;
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/gdm_histogram_signature.hpp>
#endif
