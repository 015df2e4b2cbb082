#pragma once

#include <pcl_isomatch/laplace_beltrami_operator.h>

#include <pcl/PolygonMesh.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief The cotangent Laplace–Beltrami operator of a triangle mesh with lumped (barycentric)
  * mass (Pinkall & Polthier 1993; Meyer et al. 2003), as Reuter et al.'s ShapeDNA uses.
  *
  * Polygons of more than three corners are split into fans around their first corner. What a
  * real mesh brings is repaired as assembleCotangentLaplacian documents: degenerate triangles are
  * skipped, unused vertices and all but the largest connected part are left out (counted in
  * dropped_vertices), boundaries get Neumann conditions, non-manifold edges sum their triangles.
  * \param[in] mesh vertices with fields x, y, z and polygons of at least three corners
  * \param[out] laplacian the operator on the described vertices
  * \param[out] error one line when false is returned
  * \return false when a polygon has fewer than three corners or names a missing vertex, a used
  * vertex is not finite, or no triangle has an area
  */
bool
buildMeshLaplacian (const pcl::PolygonMesh &mesh, LaplaceBeltramiOperator &laplacian, std::string &error);
} // namespace isomatch
} // namespace pcl
