#pragma once

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Read a triangle mesh from a .ply, .obj or .off file (extension compared case-insensitively).
  *
  * .ply goes through pcl::io::loadPLYFile. .obj and .off are read by this library: PCL 1.13's
  * OBJReader writes past its buffer on files with more `vn` than `v` lines or with tab-separated
  * `v` lines, and crashes on a `v` line with fewer than three numbers. From .obj only `v` and `f`
  * lines are used (`f 1/2/3` and negative, relative indices are understood). .off accepts the
  * header keyword with the optional ST/C/N prefixes, the counts on the keyword line or the next
  * (also glued, "OFF8 6 0"), '#' comments and extra columns such as colours; each vertex and
  * each face is one line.
  *
  * The mesh is validated: it must have faces, every face at least three vertices, every index
  * must name an existing vertex and every vertex a face uses must have finite coordinates.
  * Polygons with more than three vertices are split into a fan of triangles around their first
  * vertex (exact for convex polygons). Zero-area faces and vertices no face uses are kept.
  * PCL's own console messages are silenced during the read.
  *
  * \param[in] path the mesh file
  * \param[out] mesh the vertices (fields x, y, z and whatever else the file holds) and triangles
  * \param[out] error one line (what, which file, what to do), set when false is returned
  * \return true on success
  */
bool
loadMesh (const std::string &path, pcl::PolygonMesh &mesh, std::string &error);

/** \brief Write an oriented point cloud as a binary .pcd or a binary .ply (chosen by extension).
  *
  * The file is written through writeFileAtomically: on failure no file is left at \a path.
  * \param[in] path the destination, ending in .pcd or .ply
  * \param[in] cloud the points to write; must not be empty
  * \param[out] error one line (what, which file, what to do), set when false is returned
  * \return true on success
  */
bool
saveCloud (const std::string &path, const pcl::PointCloud<pcl::PointNormal> &cloud, std::string &error);

/** \brief Write positions only (x y z, as a scanner gives them), like the oriented overload. */
bool
saveCloud (const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud, std::string &error);
} // namespace isomatch
} // namespace pcl
