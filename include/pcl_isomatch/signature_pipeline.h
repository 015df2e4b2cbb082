#pragma once

#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/signature_parameters.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief A signature and what was learnt on the way. */
struct SignatureResult
{
  /** N×B: row i is the histogram of reference point i. */
  RowMajorMatrixXf signature;
  /** The cloud indices of the reference points, in the order of the rows. */
  std::vector<pcl::index_t> reference_indices;
  /** The N×N geodesic distances between the reference points, in the cloud's units (before
    * normaliseGDM). */
  Eigen::MatrixXf gdm;
  /** The number of eSIG vertices (the points after any thinning), of its edges, and of its
    * vertices outside its largest connected component. */
  std::size_t graph_vertices = 0, graph_edges = 0, dropped_vertices = 0;
  /** Wall-clock seconds of the three stages: the eSIG (with any thinning and its search
    * structure), the reference points with their GDM, and the normalisation with the
    * histograms. */
  double esig_seconds = 0, fps_seconds = 0, histogram_seconds = 0;
};

/** \brief Compute the GDM signature of an oriented point cloud: (thinning →) eSIG → reference
  * points and GDM → normalised row histograms.
  *
  * Points with NaN or infinite coordinates, points whose normal is zero or not finite, and every
  * copy of an earlier point's exact position are left out first (reference indices still name
  * points of \a surface). Refused, with one error line: fewer such points than N or than k + 1,
  * points that all coincide, a bounding box diagonal outside 1e-15 … 1e15 units (where squared
  * float distances underflow or overflow; the signature does not depend on scale), a largest
  * connected part of the graph smaller than N. Of a graph in several parts the largest is used,
  * with a PCL_WARN (result.dropped_vertices says how many points that left out).
  * \param[in] surface the surfels (positions and normals) of one shape
  * \param[in] parameters the settings; parameters.bins sets B at run time
  * \param[out] result the signature and its by-products
  * \param[out] error one line saying what went wrong and what to do, set when false is returned
  * \return true on success
  */
bool
computeSignature (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &surface, const SignatureParameters &parameters,
                  SignatureResult &result, std::string &error);

/** \brief The stages behind computeSignature, for any point and normal types: the one code path
  * shared by computeSignature and GDMHistogramSignature.
  * \param[in] cloud the points
  * \param[in] indices the points of the shape, or null for all
  * \param[in] normals one normal per point of \a cloud
  * \param[in] search the search structure for the eSIG, or null to create a k-d tree
  * \param[in] parameters the settings
  * \param[out] result the signature and its by-products
  * \param[out] error one line saying what went wrong, set when false is returned
  * \return true on success
  */
template <typename PointInT, typename PointNT>
bool
computeSignatureStages (const typename pcl::PointCloud<PointInT>::ConstPtr &cloud, const pcl::IndicesConstPtr &indices,
                        const typename pcl::PointCloud<PointNT>::ConstPtr &normals,
                        const typename pcl::search::Search<PointInT>::Ptr &search,
                        const SignatureParameters &parameters, SignatureResult &result, std::string &error);
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/signature_pipeline.hpp>
#endif
