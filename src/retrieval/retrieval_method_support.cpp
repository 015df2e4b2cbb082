#include "retrieval_method_support.h"

#include <pcl_isomatch/surface_area.h>

#include <omp.h>

#include <cmath>

namespace pcl
{
namespace isomatch
{
namespace detail
{
bool
sharedSignature (const ShapeSurface &surface, const SignatureParameters &parameters, SignatureResult &result,
                 std::string &error)
{
  if (!surface.computed)
    return computeSignature (surface.points, parameters, result, error);
  const std::string key = describeSignatureParameters (parameters);
  const auto found = surface.computed->find (key);
  if (found != surface.computed->end ())
  {
    result = found->second;
    return true;
  }
  if (!computeSignature (surface.points, parameters, result, error))
    return false;
  surface.computed->emplace (key, result);
  return true;
}

SignatureParameters
gdmOnly (SignatureParameters parameters, int reference_points)
{
  parameters.reference_points = reference_points;
  parameters.histogram_source = HistogramSource::REFERENCE_POINTS;
  parameters.histogram_range = HistogramRange::MAXIMUM;
  parameters.local_bins = 0;
  parameters.centrality_classes = 0;
  parameters.spectrum_values = 0;
  parameters.threads = 1;
  return parameters;
}

bool
describeArea (const ShapeSurface &surface, double &area, std::string &error)
{
  area = surface.mesh_area > 0.0 ? surface.mesh_area : estimateSurfaceArea (*surface.points, kDefaultAreaNeighbour);
  if (area > 0.0 && std::isfinite (area))
    return true;
  error = "its surface area is zero or cannot be estimated (fewer than " + std::to_string (kDefaultAreaNeighbour + 1) +
          " distinct points)";
  return false;
}

std::string
describeAreaSource ()
{
  return "area=mesh,else_estimate_k=" + std::to_string (kDefaultAreaNeighbour);
}

std::vector<RowMajorMatrixXf>
descriptorRows (const std::vector<ShapeDescriptor> &descriptors)
{
  std::vector<RowMajorMatrixXf> rows;
  rows.reserve (descriptors.size ());
  for (const ShapeDescriptor &descriptor : descriptors)
    rows.push_back (descriptor.rows);
  return rows;
}

namespace
{
/** An error naming \a method when \a descriptors' rows differ in size from \a first's. */
bool
sameSizes (const std::vector<ShapeDescriptor> &descriptors, const RowMajorMatrixXf &first, const std::string &method,
           std::string &error)
{
  for (const auto &d : descriptors)
    if (d.rows.size () != first.size ())
    {
      error = method + " descriptors differ in size; delete the cache folder and run again";
      return false;
    }
  return true;
}
} // namespace

bool
DescriptorDistanceMethod::dissimilarityMatrix (const std::vector<ShapeDescriptor> &descriptors, int threads,
                                               Eigen::MatrixXd &dissimilarity, std::string &error) const
{
  const auto count = static_cast<Eigen::Index> (descriptors.size ());
  if (count > 0 && !sameSizes (descriptors, descriptors.front ().rows, getName (), error))
    return false;
  dissimilarity = Eigen::MatrixXd::Zero (count, count);
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_num_procs()) schedule(dynamic, 1)
  for (Eigen::Index i = 0; i < count; ++i)
    for (Eigen::Index j = i + 1; j < count; ++j)
      dissimilarity (i, j) =
          distance_ (descriptors[static_cast<std::size_t> (i)].rows, descriptors[static_cast<std::size_t> (j)].rows);
  dissimilarity.triangularView<Eigen::StrictlyLower> () = dissimilarity.transpose ();
  return true;
}

bool
DescriptorDistanceMethod::queryDissimilarityMatrix (const std::vector<ShapeDescriptor> &queries,
                                                    const std::vector<ShapeDescriptor> &gallery, int threads,
                                                    Eigen::MatrixXd &dissimilarity, std::string &error) const
{
  if (!gallery.empty () && (!sameSizes (gallery, gallery.front ().rows, getName (), error) ||
                            !sameSizes (queries, gallery.front ().rows, getName (), error)))
    return false;
  const auto query_count = static_cast<Eigen::Index> (queries.size ());
  const auto gallery_count = static_cast<Eigen::Index> (gallery.size ());
  dissimilarity = Eigen::MatrixXd::Zero (query_count, gallery_count);
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_num_procs()) schedule(dynamic, 1)
  for (Eigen::Index i = 0; i < query_count; ++i)
    for (Eigen::Index j = 0; j < gallery_count; ++j)
      dissimilarity (i, j) =
          distance_ (queries[static_cast<std::size_t> (i)].rows, gallery[static_cast<std::size_t> (j)].rows);
  return true;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
