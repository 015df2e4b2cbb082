#pragma once

#include <pcl_isomatch/signature_matrix.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace pcl
{
namespace isomatch
{
/** \brief Global shape distributions: the baselines of the paper's Table 1.
  *
  * Each returns a 1×B descriptor (a RowMajorMatrixXf with one row) that sums to 1, so it is cached
  * and compared like a signature.
  */

/** \brief Osada et al. 2002 D2: the histogram of Euclidean distances between random surface
  * points, over [0, their maximum] (scale invariant).
  * \param[in] surface uniformly sampled surface points
  * \param[in] points how many random points (the paper uses 1000); all pairs are used
  * \param[in] bins histogram bins
  * \param[in] seed the random choice of points
  */
RowMajorMatrixXf
computeD2Histogram (const pcl::PointCloud<pcl::PointNormal> &surface, int points, int bins, unsigned seed);

/** \brief Osada's distribution with geodesic distances (G2): the histogram of the entries above
  * the diagonal of a GDM, over [0, their maximum].
  */
RowMajorMatrixXf
computeG2Histogram (const Eigen::MatrixXf &gdm, int bins);

/** \brief Hamza & Krim 2003: the histogram of μ2(q_i) = Σ_j g(q_i, q_j)² over the reference
  * points, μ2 divided by its maximum (scale invariant), over [0, 1].
  */
RowMajorMatrixXf
computeMu2Histogram (const Eigen::MatrixXf &gdm, int bins);

/** \brief Σ_k |a_k − b_k| between two 1×B histograms. */
double
l1Distance (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b);

/** \brief The Jensen–Shannon divergence (natural log) between two 1×B probability histograms,
  * as Hamza & Krim compare μ2 distributions.
  */
double
jensenShannonDivergence (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b);
} // namespace isomatch
} // namespace pcl
