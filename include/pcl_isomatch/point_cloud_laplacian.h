#pragma once

#include <pcl_isomatch/laplace_beltrami_operator.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Neighbours of each point whose tangent-plane Delaunay triangulation gives its triangles. */
constexpr int kDefaultLaplacianNeighbours = 30;

/** \brief The Laplace–Beltrami operator of a point cloud without faces, from local tangent-plane
  * Delaunay triangulations (Sharp & Crane, "A Laplacian for nonmanifold triangle meshes", SGP 2020,
  * §5.7, without their intrinsic mollification and flips).
  *
  * Each point's k nearest neighbours, less those more than 30° out of its tangent plane (on
  * another sheet of a thin part), are projected onto the plane normal to its normal; the
  * triangles of their Delaunay triangulation that touch the point (found as the faces of its
  * Voronoi cell, the convex hull of the neighbours' polar duals) are kept. The union of every
  * point's triangles, each listed by up to three corners and so weighted 1/3, is assembled with
  * the cotangent formula of the 3-D triangles and lumped mass (assembleCotangentLaplacian: the
  * largest connected part is described, isolated or coincident points are left out). Its
  * eigenvalues converge to the surface's as the sampling gets denser.
  * \param[in] cloud points with unit normals (the sign of a normal does not matter)
  * \param[in] neighbours k, at least 3 (kDefaultLaplacianNeighbours)
  * \param[out] laplacian the operator on the described points
  * \param[out] error one line when false is returned
  * \return false when k is below 3, the cloud has no more than k finite points, or no triangle
  * has an area
  */
bool
buildPointCloudLaplacian (const pcl::PointCloud<pcl::PointNormal> &cloud, int neighbours,
                          LaplaceBeltramiOperator &laplacian, std::string &error);
} // namespace isomatch
} // namespace pcl
