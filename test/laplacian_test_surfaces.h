#pragma once
// Closed-form surfaces whose Laplace–Beltrami spectra are known, as meshes and as clouds.

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace laplacian_test
{
inline pcl::PolygonMesh
makeMesh (const std::vector<Eigen::Vector3d> &vertices, const std::vector<std::array<int, 3>> &triangles)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto &v : vertices)
    cloud.push_back (
        pcl::PointXYZ (static_cast<float> (v.x ()), static_cast<float> (v.y ()), static_cast<float> (v.z ())));
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2 (cloud, mesh.cloud);
  for (const auto &t : triangles)
  {
    pcl::Vertices polygon;
    polygon.vertices = {static_cast<pcl::index_t> (t[0]), static_cast<pcl::index_t> (t[1]),
                        static_cast<pcl::index_t> (t[2])};
    mesh.polygons.push_back (polygon);
  }
  return mesh;
}

/** The unit sphere as an icosahedron subdivided \a levels times, vertices on the sphere. */
inline pcl::PolygonMesh
icosphere (int levels)
{
  const double g = (1.0 + std::sqrt (5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                    {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (auto &p : v)
    p.normalize ();
  std::vector<std::array<int, 3>> t = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> middle;
    auto midpoint = [&] (int a, int b) {
      const auto key = std::minmax (a, b);
      const auto found = middle.find (key);
      if (found != middle.end ())
        return found->second;
      v.push_back ((v[a] + v[b]).normalized ());
      return middle[key] = static_cast<int> (v.size ()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto &f : t)
    {
      const int ab = midpoint (f[0], f[1]), bc = midpoint (f[1], f[2]), ca = midpoint (f[2], f[0]);
      finer.push_back ({f[0], ab, ca});
      finer.push_back ({f[1], bc, ab});
      finer.push_back ({f[2], ca, bc});
      finer.push_back ({ab, bc, ca});
    }
    t.swap (finer);
  }
  return makeMesh (v, t);
}

/** An a × b rectangle in the plane z = 0 as a grid of nx × ny cells, each split in two. */
inline pcl::PolygonMesh
rectangleGrid (double a, double b, int nx, int ny)
{
  std::vector<Eigen::Vector3d> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      v.emplace_back (a * i / nx, b * j / ny, 0.0);
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      const int c = j * (nx + 1) + i;
      t.push_back ({c, c + 1, c + nx + 2});
      t.push_back ({c, c + nx + 2, c + nx + 1});
    }
  return makeMesh (v, t);
}

/** A w × h sheet (a 40 × 20 grid), flat or rolled about the y axis through \a angle radians (an
  * exact isometry), scaled by \a scale. */
inline pcl::PolygonMesh
rolledSheet (double w, double h, double angle, float scale = 1.f)
{
  pcl::PolygonMesh mesh = rectangleGrid (w, h, 40, 20);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  for (auto &v : vertices)
  {
    if (angle > 0.0)
    {
      const double radius = w / angle, x = v.x;
      v.x = static_cast<float> (radius * std::sin (x / radius));
      v.z = static_cast<float> (radius * (1.0 - std::cos (x / radius)));
    }
    v.getVector3fMap () *= scale;
  }
  pcl::toPCLPointCloud2 (vertices, mesh.cloud);
  return mesh;
}

/** \a n points of the unit sphere on a Fibonacci spiral, with their outward normals. */
inline pcl::PointCloud<pcl::PointNormal>
fibonacciSphere (int n)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  const double golden = M_PI * (3.0 - std::sqrt (5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt (1.0 - z * z), phi = golden * i;
    pcl::PointNormal p;
    p.x = p.normal_x = static_cast<float> (r * std::cos (phi));
    p.y = p.normal_y = static_cast<float> (r * std::sin (phi));
    p.z = p.normal_z = static_cast<float> (z);
    cloud.push_back (p);
  }
  return cloud;
}

/** An a × b rectangle sampled on a jittered nx × ny grid (seeded), normals +z. */
inline pcl::PointCloud<pcl::PointNormal>
jitteredRectangle (double a, double b, int nx, int ny, unsigned seed)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  unsigned state = seed * 2654435761u + 1u;
  auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
    {
      // Interior points move by up to a quarter cell; the border stays on the border.
      const double dx = (i > 0 && i < nx) ? (uniform () - 0.5) * 0.5 : 0.0;
      const double dy = (j > 0 && j < ny) ? (uniform () - 0.5) * 0.5 : 0.0;
      pcl::PointNormal p;
      p.x = static_cast<float> (a * (i + dx) / nx);
      p.y = static_cast<float> (b * (j + dy) / ny);
      p.z = 0.f;
      p.normal_x = p.normal_y = 0.f;
      p.normal_z = 1.f;
      cloud.push_back (p);
    }
  return cloud;
}

/** The Neumann eigenvalues π² (m² / a² + n² / b²) of an a × b rectangle, the zero one first. */
inline std::vector<double>
rectangleSpectrum (double a, double b, int count)
{
  std::vector<double> values;
  for (int m = 0; m < 40; ++m)
    for (int n = 0; n < 40; ++n)
      values.push_back (M_PI * M_PI * (m * m / (a * a) + n * n / (b * b)));
  std::sort (values.begin (), values.end ());
  values.resize (static_cast<std::size_t> (count));
  return values;
}

/** The unit sphere's eigenvalues l (l + 1), each 2l + 1 times, the zero one first. */
inline std::vector<double>
sphereSpectrum (int count)
{
  std::vector<double> values;
  for (int l = 0; static_cast<int> (values.size ()) < count; ++l)
    for (int m = 0; m < 2 * l + 1 && static_cast<int> (values.size ()) < count; ++m)
      values.push_back (l * (l + 1.0));
  return values;
}
} // namespace laplacian_test
