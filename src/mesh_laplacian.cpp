#include <pcl_isomatch/mesh_laplacian.h>

#include <pcl/conversions.h>
#include <pcl/point_types.h>

#include <cmath>

namespace pcl
{
namespace isomatch
{
bool
buildMeshLaplacian (const pcl::PolygonMesh &mesh, LaplaceBeltramiOperator &laplacian, std::string &error)
{
  laplacian = LaplaceBeltramiOperator ();
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  const Eigen::Matrix3Xd positions = vertices.getMatrixXfMap (3, 4, 0).cast<double> ();
  std::vector<LaplacianTriangle> triangles;
  triangles.reserve (mesh.polygons.size ());
  for (const pcl::Vertices &polygon : mesh.polygons)
  {
    if (polygon.vertices.size () < 3)
    {
      error = "a polygon has fewer than three corners";
      return false;
    }
    for (const auto corner : polygon.vertices)
      if (corner < 0 || static_cast<std::size_t> (corner) >= vertices.size ())
      {
        error = "a polygon names vertex " + std::to_string (corner) + " of " + std::to_string (vertices.size ());
        return false;
      }
      else if (!positions.col (corner).allFinite ())
      {
        error = "vertex " + std::to_string (corner) + " has a coordinate that is not finite";
        return false;
      }
    for (std::size_t k = 2; k < polygon.vertices.size (); ++k)
      triangles.push_back ({{static_cast<int> (polygon.vertices[0]), static_cast<int> (polygon.vertices[k - 1]),
                             static_cast<int> (polygon.vertices[k])},
                            1.0});
  }
  assembleCotangentLaplacian (positions, triangles, laplacian);
  if (laplacian.vertices.empty ())
  {
    error = "no triangle of the mesh has an area";
    return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
