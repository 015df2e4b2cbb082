#include <pcl_isomatch/surfel_sampling.h>

#include "point_fields.h"

#include <pcl/console/print.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace
{
// A double in [0, 1) from the top 53 bits of one draw: the same on every platform.
double
uniformUnit (std::mt19937_64 &generator)
{
  return static_cast<double> (generator () >> 11) * 0x1.0p-53;
}
} // namespace

bool
SurfelSampling::compute (pcl::PointCloud<pcl::PointNormal> &output)
{
  output.clear ();
  surface_area_ = 0;
  if (!mesh_)
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] No input mesh; call setInputMesh first!\n", getClassName ().c_str ());
    return false;
  }
  if (samples_ == 0)
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] The number of samples is 0; set at least 1!\n", getClassName ().c_str ());
    return false;
  }
  std::vector<float> x, y, z;
  if (!detail::readField (mesh_->cloud, "x", x) || !detail::readField (mesh_->cloud, "y", y) ||
      !detail::readField (mesh_->cloud, "z", z))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] The mesh vertices have no numeric x, y, z fields!\n",
               getClassName ().c_str ());
    return false;
  }
  const std::size_t vertex_count = x.size ();

  // Triangles (polygons as fans) with the running sum of their areas, in double so that the
  // search below stays exact enough for meshes with millions of faces.
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<double> cumulative_area;
  triangles.reserve (mesh_->polygons.size ());
  cumulative_area.reserve (mesh_->polygons.size ());
  const auto position = [&] (std::size_t v) { return Eigen::Vector3d (x[v], y[v], z[v]); };
  double total_area = 0;
  std::size_t skipped_polygons = 0, non_finite_triangles = 0;
  for (std::size_t f = 0; f < mesh_->polygons.size (); ++f)
  {
    const auto &corners = mesh_->polygons[f].vertices;
    if (corners.size () < 3)
    {
      ++skipped_polygons;
      continue;
    }
    for (const auto index : corners)
    {
      const long long value = static_cast<long long> (index);
      if (value < 0 || static_cast<std::size_t> (value) >= vertex_count)
      {
        PCL_ERROR ("[pcl::isomatch::%s::compute] Face %zu refers to vertex %lld, but the mesh has "
                   "%zu vertices!\n",
                   getClassName ().c_str (), f, value, vertex_count);
        return false;
      }
    }
    for (std::size_t c = 1; c + 1 < corners.size (); ++c)
    {
      const std::array<std::size_t, 3> triangle = {static_cast<std::size_t> (corners[0]),
                                                   static_cast<std::size_t> (corners[c]),
                                                   static_cast<std::size_t> (corners[c + 1])};
      const Eigen::Vector3d a = position (triangle[0]);
      double area = 0.5 * (position (triangle[1]) - a).cross (position (triangle[2]) - a).norm ();
      if (!std::isfinite (area))
      {
        ++non_finite_triangles;
        area = 0;
      }
      total_area += area;
      triangles.push_back (triangle);
      cumulative_area.push_back (total_area);
    }
  }
  if (skipped_polygons > 0)
    PCL_WARN ("[pcl::isomatch::%s::compute] Skipped %zu faces with fewer than 3 vertices.\n", getClassName ().c_str (),
              skipped_polygons);
  if (non_finite_triangles > 0)
    PCL_WARN ("[pcl::isomatch::%s::compute] Skipped %zu triangles with NaN or infinite vertices.\n",
              getClassName ().c_str (), non_finite_triangles);
  if (!(total_area > 0) || !std::isfinite (total_area))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] The mesh has no area to sample (%zu triangles, all "
               "degenerate)!\n",
               getClassName ().c_str (), triangles.size ());
    return false;
  }
  // Rounding can put a draw at the very end of the range; it then belongs to the last triangle
  // with area, never to a zero-area one.
  std::size_t last_with_area = triangles.size () - 1;
  while (last_with_area > 0 && cumulative_area[last_with_area] == cumulative_area[last_with_area - 1])
    --last_with_area;

  std::mt19937_64 generator (seed_);
  output.resize (samples_);
  for (auto &point : output)
  {
    const double draw = uniformUnit (generator) * total_area;
    std::size_t t = static_cast<std::size_t> (
        std::upper_bound (cumulative_area.begin (), cumulative_area.end (), draw) - cumulative_area.begin ());
    if (t > last_with_area)
      t = last_with_area;
    const Eigen::Vector3d a = position (triangles[t][0]);
    const Eigen::Vector3d b = position (triangles[t][1]);
    const Eigen::Vector3d c = position (triangles[t][2]);
    // With s = sqrt(r1), (1 - s, s (1 - r2), s r2) is uniform over the triangle.
    const double s = std::sqrt (uniformUnit (generator));
    const double r2 = uniformUnit (generator);
    const Eigen::Vector3d p = (1 - s) * a + (s * (1 - r2)) * b + (s * r2) * c;
    const Eigen::Vector3d n = (b - a).cross (c - a).normalized ();
    point.x = static_cast<float> (p.x ());
    point.y = static_cast<float> (p.y ());
    point.z = static_cast<float> (p.z ());
    point.normal_x = static_cast<float> (n.x ());
    point.normal_y = static_cast<float> (n.y ());
    point.normal_z = static_cast<float> (n.z ());
    point.curvature = 0.f;
  }
  output.header = mesh_->header;
  output.width = static_cast<std::uint32_t> (samples_);
  output.height = 1;
  output.is_dense = true;
  surface_area_ = total_area;
  return true;
}
} // namespace isomatch
} // namespace pcl
