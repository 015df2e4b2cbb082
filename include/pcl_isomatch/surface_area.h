#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace isomatch
{
/** \brief The neighbour whose distance sets each point's share of a cloud's estimated area, in
  * every method that estimates one. */
constexpr int kDefaultAreaNeighbour = 8;

/** \brief Estimate the area of the surface a point cloud samples, from its points alone.
  *
  * Each point stands for the disc reaching to its k-th nearest other point divided by k:
  * A ≈ Σᵢ π rₖ(i)² / k. For points spread over the surface as a Poisson process (surfels sampled
  * uniformly by area, as SurfelSampling draws them) π rₖ² times the density follows a Gamma (k)
  * law of mean k, so the estimate is unbiased; it adapts to uneven density. The area is an
  * isometry invariant: bending a shape does not change it, scaling it does.
  *
  * Only neighbours whose normal faces the same side (positive dot product) count: a hand held
  * against a thigh puts points of another sheet of the surface close by, which would shrink the
  * discs and make the estimate depend on the pose (on TOSCA-76, `-methods area` ranks the shapes
  * of a class markedly closer together with this test than without). Among the 4k
  * nearest points, the k-th facing the same side sets the disc, or the farthest of them when
  * fewer do. Normals must therefore be oriented consistently, as sampled meshes' are.
  * \param[in] cloud the points; non-finite ones are left out
  * \param[in] k the neighbour whose distance sets each disc, at least 1
  * \return the area in squared units of the cloud, 0 with fewer than k + 1 finite points
  */
double
estimateSurfaceArea (const pcl::PointCloud<pcl::PointNormal> &cloud, int k = kDefaultAreaNeighbour);

/** \brief |ln (√A₁ / √A₂)|: how many e-folds of length two surfaces of areas A₁, A₂ differ by,
  * the size term of the methods that keep size. */
double
logSizeDifference (double area_1, double area_2);
} // namespace isomatch
} // namespace pcl
