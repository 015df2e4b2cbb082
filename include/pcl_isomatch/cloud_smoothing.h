#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace isomatch
{
/** \brief Smooth a cloud without normals, as a depth camera or scanner gives it, and orient it:
  * every point is projected onto a quadratic fitted to its neighbours within a radius, and takes
  * the fit's normal, oriented towards the origin as pcl::NormalEstimation orients it, and its
  * curvature (pcl::MovingLeastSquares, polynomial order 2).
  *
  * Sensor noise makes the points rough: normals from a few neighbours turn at random, and the
  * surface area estimated from the points grows, so the size cue and the graph's edges follow
  * the noise rather than the surface. The radius follows the cloud's own density: \a radius_factor
  * times the median, over the points, of the distance to their \a neighbours-th nearest neighbour.
  * Points with fewer than 3 neighbours within it are dropped (they have no surface to lie on).
  * The output keeps the input's order, so it does not depend on \a threads.
  * \param[in] points the cloud; only x, y, z are read
  * \param[in] neighbours which neighbour's distance sets the scale, ≥ 3
  * \param[in] radius_factor the fitting radius in those distances, > 0
  * \param[in] threads threads of the fitting, 0 for all cores
  * \param[out] smoothed the projected points with their normals and curvature
  * \return the fitting radius used; 0, leaving \a smoothed empty, when \a neighbours < 3,
  * \a radius_factor ≤ 0, \a points holds at most \a neighbours points, or the median distance is 0
  * (most points coincide). \a smoothed may also come out empty with a radius: when no point has
  * 3 neighbours within it
  */
double
smoothCloud (const pcl::PointCloud<pcl::PointNormal> &points, int neighbours, double radius_factor, int threads,
             pcl::PointCloud<pcl::PointNormal> &smoothed);
} // namespace isomatch
} // namespace pcl
