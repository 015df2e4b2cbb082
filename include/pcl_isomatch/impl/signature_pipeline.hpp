#pragma once

#include <pcl_isomatch/gdm_histograms.h>
#include <pcl_isomatch/impl/esig_estimation.hpp>
#include <pcl_isomatch/impl/poisson_disk_thinning.hpp>
#include <pcl_isomatch/signature_pipeline.h>

#include <pcl/common/point_tests.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief Seconds since \a start. */
inline double
secondsSince (std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
}

/** \brief The user-facing reason why the settings cannot work on \a points points, or "". */
inline std::string
checkParameters (const SignatureParameters &parameters, std::size_t points)
{
  if (const ParameterProblem problem = parameters.validate ())
  {
    const SignatureParameterField *field = findSignatureParameterField (problem.field);
    return "the setting " + problem.field + " = " + field->value (parameters) + " must be " + problem.requirement;
  }
  if (static_cast<std::size_t> (parameters.k) >= points)
    return "k = " + std::to_string (parameters.k) + " must be below the number of points (" + std::to_string (points) +
           ")";
  return {};
}

/** \brief Choose the points the eSIG is built on: those of \a indices (null: all) with finite
  * coordinates and a finite, non-zero normal, and of points at exactly the same position only
  * the first, which keeps its normal. Without this, a point without a usable normal would join
  * no neighbour yet shrink its neighbours' spheres, coincident points would be joined at
  * distance 0 (a pile of them making the sphere search quadratic), and FPS could pick two
  * reference points at one place.
  * \param[in] cloud the points
  * \param[in] indices the points of the shape, or null for all
  * \param[in] normals one normal per point of \a cloud
  * \param[in] parameters the settings (k and N need that many usable points)
  * \param[out] usable the chosen points in their input order; null when that is all of them
  * \return the user-facing reason why the points cannot give a signature, or ""
  */
template <typename PointInT, typename PointNT>
std::string
selectUsablePoints (const pcl::PointCloud<PointInT> &cloud, const pcl::IndicesConstPtr &indices,
                    const pcl::PointCloud<PointNT> &normals, const SignatureParameters &parameters,
                    pcl::IndicesConstPtr &usable)
{
  const std::size_t points = indices ? indices->size () : cloud.size ();
  const auto indexAt = [&] (std::size_t i) { return indices ? (*indices)[i] : static_cast<pcl::index_t> (i); };
  // The usable points' positions, copied out so that the sort below moves small records
  // instead of reaching into the cloud for every comparison.
  struct PositionKey
  {
    float x, y, z;
    std::size_t point;
  };
  std::vector<PositionKey> keys;
  keys.reserve (points);
  for (std::size_t i = 0; i < points; ++i)
  {
    const PointInT &p = cloud[indexAt (i)];
    const float normal_length = normals[indexAt (i)].getNormalVector3fMap ().norm ();
    if (pcl::isFinite (p) && std::isfinite (normal_length) && normal_length > 0.f)
      keys.push_back ({p.x, p.y, p.z, i});
  }
  if (keys.empty ())
    return "none of the surface's " + std::to_string (points) +
           " points has finite coordinates and a finite, non-zero normal; remove the NaN and infinite points";
  // Sorted by position, then by input order: the first of each run of equal positions stays.
  const auto samePosition = [] (const PositionKey &a, const PositionKey &b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  };
  std::sort (keys.begin (), keys.end (), [] (const PositionKey &a, const PositionKey &b) {
    return std::tie (a.x, a.y, a.z, a.point) < std::tie (b.x, b.y, b.z, b.point);
  });
  std::vector<bool> keep (points, false);
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d high = -low;
  std::size_t kept = 0;
  for (std::size_t o = 0; o < keys.size (); ++o)
  {
    if (o > 0 && samePosition (keys[o], keys[o - 1]))
      continue;
    keep[keys[o].point] = true;
    ++kept;
    const Eigen::Vector3d p = Eigen::Vector3f (keys[o].x, keys[o].y, keys[o].z).cast<double> ();
    low = low.cwiseMin (p);
    high = high.cwiseMax (p);
  }
  if (kept == 1)
    return "all " + std::to_string (keys.size ()) +
           " usable points of the surface coincide, so it has no shape; give a surface with extent";
  const double extent = (high - low).norm ();
  if (extent < kSmallestSurfaceExtent || extent > kLargestSurfaceExtent)
  {
    char size[32];
    std::snprintf (size, sizeof (size), "%g", extent);
    return std::string ("the surface's bounding box diagonal is ") + size +
           " units, outside the 1e-15 to 1e15 that float distances measure; rescale it (signatures do not "
           "depend on scale)";
  }
  const std::string how_many = "the surface has only " + std::to_string (kept) +
                               " distinct points with finite coordinates and normals" +
                               (kept < points ? " (of " + std::to_string (points) + ")" : std::string ());
  if (kept < static_cast<std::size_t> (parameters.reference_points))
    return how_many + ", fewer than the " + std::to_string (parameters.reference_points) +
           " reference points; ask for fewer reference points or sample the surface more densely";
  if (kept <= static_cast<std::size_t> (parameters.k))
    return how_many + ", not more than k = " + std::to_string (parameters.k) +
           "; lower k or sample the surface more densely";
  if (kept == points)
  {
    usable.reset ();
    return {};
  }
  const auto chosen = std::make_shared<pcl::Indices> ();
  chosen->reserve (kept);
  for (std::size_t i = 0; i < points; ++i)
    if (keep[i])
      chosen->push_back (indexAt (i));
  usable = chosen;
  return {};
}

/** \brief The row histograms of the settings: the paper's (GDM rows over [0, max] of the
  * normalised GDM) or a variant. Every range is a multiple of a distance of the shape itself, so
  * the histograms do not change with its scale.
  * \return false with \a error (one line) when the distances cannot be counted */
inline bool
histograms (const Eigen::MatrixXf &gdm, const RowMajorMatrixXf *surface_distances,
            const SignatureParameters &parameters, unsigned int threads, RowMajorMatrixXf &rows, std::string &error)
{
  if (!surface_distances && parameters.histogram_range == HistogramRange::MAXIMUM)
    return computeGDMHistograms (normaliseGDM (gdm), parameters.bins, rows, error);
  const float mean = meanOffDiagonal (gdm);
  float range = kMeanRangeFactor * mean;
  if (parameters.histogram_range == HistogramRange::MAXIMUM)
    range = surface_distances->unaryExpr ([] (float d) { return std::isfinite (d) ? d : 0.f; }).maxCoeff ();
  // Coincident reference points (all distances 0) put every entry in the first bin.
  if (!(range > 0.f))
    range = 1.f;
  if (!surface_distances)
    return computeGDMHistograms (gdm, parameters.bins, range, rows, error);
  const float local_range = mean > 0.f ? kLocalRangeFactor * mean : 1.f;
  // The global histograms, followed by the local ones when one pass counts both (without
  // centrality classes).
  const bool one_pass = parameters.centrality_classes <= 1 && parameters.local_bins > 0;
  RowMajorMatrixXf counted;
  const bool ok =
      one_pass ? computeSurfaceAndLocalDistanceHistograms (*surface_distances, parameters.bins, range,
                                                           parameters.local_bins, local_range, threads, counted, error)
      : parameters.centrality_classes > 1
          ? computeCentralityDistanceHistograms (*surface_distances, parameters.bins, range,
                                                 parameters.centrality_classes, counted, error)
          : computeSurfaceDistanceHistograms (*surface_distances, parameters.bins, range, false, threads, counted,
                                              error);
  if (!ok)
    return false;
  RowMajorMatrixXf local (counted.rows (), 0);
  if (parameters.local_bins > 0 && !one_pass &&
      !computeSurfaceDistanceHistograms (*surface_distances, parameters.local_bins, local_range, true, threads, local,
                                         error))
    return false;
  Eigen::RowVectorXf spectrum (0);
  if (parameters.spectrum_values > 0 && !normalisedGDMSpectrum (gdm, parameters.spectrum_values, spectrum, error))
    return false;
  if (local.cols () == 0 && spectrum.size () == 0)
  {
    rows = std::move (counted);
    return true;
  }
  rows.resize (counted.rows (), counted.cols () + local.cols () + spectrum.size ());
  rows.leftCols (counted.cols ()) = counted;
  rows.middleCols (counted.cols (), local.cols ()) = local;
  rows.rightCols (spectrum.size ()) = spectrum.replicate (counted.rows (), 1);
  return true;
}
} // namespace detail

template <typename PointInT, typename PointNT>
bool
computeSignatureStages (const typename pcl::PointCloud<PointInT>::ConstPtr &cloud, const pcl::IndicesConstPtr &indices,
                        const typename pcl::PointCloud<PointNT>::ConstPtr &normals,
                        const typename pcl::search::Search<PointInT>::Ptr &search,
                        const SignatureParameters &parameters, SignatureResult &result, std::string &error)
{
  using Clock = std::chrono::steady_clock;
  const std::size_t points = !cloud ? 0 : indices ? indices->size () : cloud->size ();
  if (points == 0)
  {
    error = "the surface has no points; give a non-empty cloud";
    return false;
  }
  if (!normals || normals->size () != cloud->size ())
  {
    error = "the surface has " + std::to_string (cloud->size ()) + " points but " +
            std::to_string (normals ? normals->size () : 0) + " normals; give one normal per point";
    return false;
  }
  error = detail::checkParameters (parameters, points);
  if (!error.empty ())
    return false;
  const auto threads = static_cast<unsigned int> (parameters.threads);

  SignatureResult stages;
  auto start = Clock::now ();
  pcl::IndicesConstPtr usable;
  error = detail::selectUsablePoints (*cloud, indices, *normals, parameters, usable);
  if (!error.empty ())
    return false;
  pcl::IndicesConstPtr graph_indices = usable ? usable : indices;
  const std::size_t usable_points = usable ? usable->size () : points;
  if (parameters.max_graph_points != 0 && usable_points > parameters.max_graph_points)
  {
    PoissonDiskThinning<PointInT> thinning;
    thinning.setInputCloud (cloud);
    if (graph_indices)
      thinning.setIndices (graph_indices);
    thinning.setMaxPoints (parameters.max_graph_points);
    const auto kept = std::make_shared<pcl::Indices> ();
    thinning.filter (*kept);
    graph_indices = kept;
  }
  const std::size_t graph_points = graph_indices ? graph_indices->size () : points;

  ESIGEstimation<PointInT, PointNT> esig;
  esig.setInputCloud (cloud);
  if (graph_indices)
    esig.setIndices (graph_indices);
  esig.setInputNormals (normals);
  if (search)
    esig.setSearchMethod (search);
  esig.setKSearch (parameters.k);
  esig.setMaxNormalAngle (parameters.max_normal_angle);
  esig.setNumberOfThreads (threads);
  const auto graph = std::make_shared<GeodesicGraph> ();
  if (!esig.compute (*graph))
  {
    // The points and parameters passed the checks above, so this is a bug, reported by the eSIG.
    error = "the surface graph (eSIG) could not be built; see the error above";
    return false;
  }
  stages.graph_vertices = graph_points;
  stages.graph_edges = graph->getNumberOfEdges ();
  stages.esig_seconds = detail::secondsSince (start);

  start = Clock::now ();
  // Checked here rather than left to GeodesicFPS, whose own PCL_ERROR would make two messages.
  std::vector<GeodesicGraph::Index> labels;
  std::vector<std::size_t> sizes;
  graph->connectedComponents (labels, sizes);
  const std::size_t largest = *std::max_element (sizes.begin (), sizes.end ());
  if (largest < static_cast<std::size_t> (parameters.reference_points))
  {
    error = "the largest connected part of the surface graph has " + std::to_string (largest) + " of the " +
            std::to_string (graph_points) + " points, fewer than the " + std::to_string (parameters.reference_points) +
            " reference points; ask for fewer reference points or sample the surface more densely";
    return false;
  }
  GeodesicFPS sampler;
  sampler.setInputGraph (graph);
  sampler.setNumberOfReferencePoints (parameters.reference_points);
  sampler.setSamplingMethod (parameters.sampling);
  sampler.setSeed (parameters.seed);
  sampler.setNumberOfThreads (threads);
  const bool surface_histograms = parameters.histogram_source == HistogramSource::SURFACE;
  RowMajorMatrixXf surface_distances;
  const bool sampled = surface_histograms ? sampler.compute (stages.reference_indices, stages.gdm, surface_distances)
                                          : sampler.compute (stages.reference_indices, stages.gdm);
  stages.dropped_vertices = sampler.getNumberOfDroppedVertices ();
  if (!sampled)
  {
    error = "the reference points could not be sampled on the surface graph; see the error above";
    return false;
  }
  // Distinct points can still lie closer than float distances measure.
  if (!(stages.gdm.maxCoeff () > 0.f))
  {
    error = "the " + std::to_string (parameters.reference_points) +
            " reference points are all at geodesic distance 0 from each other, so the surface has no measurable "
            "extent; give a surface whose points do not (nearly) coincide";
    return false;
  }
  if (graph_indices)
    for (pcl::index_t &reference : stages.reference_indices)
      reference = (*graph_indices)[reference];
  stages.fps_seconds = detail::secondsSince (start);

  start = Clock::now ();
  std::string histogram_error;
  if (!detail::histograms (stages.gdm, surface_histograms ? &surface_distances : nullptr, parameters, threads,
                           stages.signature, histogram_error))
  {
    error = "the histograms could not be computed from the geodesic distances (" + histogram_error +
            "); check the surface for degenerate or duplicated points";
    return false;
  }
  stages.histogram_seconds = detail::secondsSince (start);
  result = std::move (stages);
  return true;
}
} // namespace isomatch
} // namespace pcl
