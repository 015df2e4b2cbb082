#pragma once
// What several retrieval methods share; internal to the library, not installed.

#include <pcl_isomatch/retrieval/retrieval_methods.h>

#include <functional>
#include <string>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief The signature of \a surface under \a parameters: taken from surface.computed when an
  * earlier method left it there, else computed (and left there for the next). */
bool
sharedSignature (const ShapeSurface &surface, const SignatureParameters &parameters, SignatureResult &result,
                 std::string &error);

/** \brief The settings of methods that use only the GDM of the reference points: the same graph
  * and points as our method, without the histograms of distances to the whole surface (which
  * would cost a full distance row per reference point) or their extras. */
SignatureParameters
gdmOnly (SignatureParameters parameters, int reference_points);

/** \brief A surface's size as an isometry invariant, for the methods that compare sizes: a
  * mesh's own area, else the estimate from the points (estimateSurfaceArea). */
bool
describeArea (const ShapeSurface &surface, double &area, std::string &error);

/** \brief Where describeArea takes the area from, for the descriptor cache's key. */
std::string
describeAreaSource ();

/** \brief The rows of each descriptor, for the functions that compare signatures. */
std::vector<RowMajorMatrixXf>
descriptorRows (const std::vector<ShapeDescriptor> &descriptors);

/** \brief One descriptor per shape, its rows compared pair by pair by a symmetric distance. */
class DescriptorDistanceMethod : public RetrievalMethod
{
public:
  using Distance = std::function<double (const RowMajorMatrixXf &, const RowMajorMatrixXf &)>;
  DescriptorDistanceMethod (Distance distance) : distance_ (std::move (distance)) {}

  bool
  dissimilarityMatrix (const std::vector<ShapeDescriptor> &descriptors, int threads, Eigen::MatrixXd &dissimilarity,
                       std::string &error) const override;

  bool
  queryDissimilarityMatrix (const std::vector<ShapeDescriptor> &queries, const std::vector<ShapeDescriptor> &gallery,
                            int threads, Eigen::MatrixXd &dissimilarity, std::string &error) const override;

private:
  Distance distance_;
};
} // namespace detail
} // namespace isomatch
} // namespace pcl
