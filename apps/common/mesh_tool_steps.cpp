#include "mesh_tool_steps.h"

#include <pcl_isomatch/mesh_io.h>

#include <pcl/console/print.h>
#include <pcl/console/time.h>

namespace pcl
{
namespace isomatch
{
namespace
{
using namespace pcl::console;

template <typename PointT>
bool
saveLogged (const std::string &path, const pcl::PointCloud<PointT> &cloud)
{
  TicToc timer;
  timer.tic ();
  print_highlight ("Saving ");
  print_value ("%s ", path.c_str ());
  std::string error;
  if (!saveCloud (path, cloud, error))
  {
    print_info ("\n");
    print_error ("%s\n", error.c_str ());
    return false;
  }
  print_info ("[done, ");
  print_value ("%g", timer.toc ());
  print_info (" ms : ");
  print_value ("%zu", cloud.size ());
  print_info (" points]\n");
  return true;
}
} // namespace

bool
loadMeshLogged (const std::string &path, pcl::PolygonMesh &mesh)
{
  TicToc timer;
  timer.tic ();
  print_highlight ("Loading ");
  print_value ("%s ", path.c_str ());
  std::string error;
  if (!loadMesh (path, mesh, error))
  {
    print_info ("\n");
    print_error ("%s\n", error.c_str ());
    return false;
  }
  print_info ("[done, ");
  print_value ("%g", timer.toc ());
  print_info (" ms : ");
  print_value ("%u", mesh.cloud.width * mesh.cloud.height);
  print_info (" vertices, ");
  print_value ("%zu", mesh.polygons.size ());
  print_info (" triangles]\n");
  return true;
}

bool
saveCloudLogged (const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud)
{
  return saveLogged (path, cloud);
}

bool
saveCloudLogged (const std::string &path, const pcl::PointCloud<pcl::PointNormal> &cloud)
{
  return saveLogged (path, cloud);
}
} // namespace isomatch
} // namespace pcl
