#pragma once
// The steps the tools that turn a mesh into a cloud share: loading the mesh and saving the
// cloud, each with its timed log line, or its one error line.
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Load \a path, logging "Loading PATH [done, T ms : V vertices, F triangles]".
  * \return false after printing the reason as one error line */
bool
loadMeshLogged (const std::string &path, pcl::PolygonMesh &mesh);

/** \brief Save \a cloud to \a path (saveCloud), logging "Saving PATH [done, T ms : N points]".
  * \return false after printing the reason as one error line */
bool
saveCloudLogged (const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud);

/** \copydoc saveCloudLogged(const std::string &, const pcl::PointCloud<pcl::PointXYZ> &) */
bool
saveCloudLogged (const std::string &path, const pcl::PointCloud<pcl::PointNormal> &cloud);
} // namespace isomatch
} // namespace pcl
