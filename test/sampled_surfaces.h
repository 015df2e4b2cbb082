#pragma once

// Uniform random samples of surfaces whose geodesic distances have closed forms, with exact
// normals. Seeded std::mt19937 with our own conversion to floats, so every platform draws the
// same points.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sampled_surfaces
{
constexpr float kPi = static_cast<float> (M_PI);

/** \brief A float uniform in [0, 1) from the top 24 bits of one draw. */
inline float
uniform (std::mt19937 &generator)
{
  return static_cast<float> (generator () >> 8) * (1.f / 16777216.f);
}

inline pcl::PointNormal
surfel (float x, float y, float z, float nx, float ny, float nz)
{
  pcl::PointNormal p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.normal_x = nx;
  p.normal_y = ny;
  p.normal_z = nz;
  return p;
}

/** \brief The unit square [0, 1]² in the plane z = 0, normals +z. */
inline pcl::PointCloud<pcl::PointNormal>::Ptr
samplePlane (int points, unsigned seed)
{
  std::mt19937 generator (seed);
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  for (int i = 0; i < points; ++i)
  {
    const float x = uniform (generator);
    const float y = uniform (generator);
    cloud->push_back (surfel (x, y, 0.f, 0.f, 0.f, 1.f));
  }
  return cloud;
}

/** \brief The open cylinder of radius \a radius around the z axis, 0 ≤ z < 1, outward normals. */
inline pcl::PointCloud<pcl::PointNormal>::Ptr
sampleCylinder (int points, float radius, unsigned seed)
{
  std::mt19937 generator (seed);
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  for (int i = 0; i < points; ++i)
  {
    const float angle = 2.f * kPi * uniform (generator);
    const float z = uniform (generator);
    cloud->push_back (
        surfel (radius * std::cos (angle), radius * std::sin (angle), z, std::cos (angle), std::sin (angle), 0.f));
  }
  return cloud;
}

/** \brief The unit sphere (Archimedes: z and the azimuth uniform), outward normals. */
inline pcl::PointCloud<pcl::PointNormal>::Ptr
sampleSphere (int points, unsigned seed)
{
  std::mt19937 generator (seed);
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  for (int i = 0; i < points; ++i)
  {
    const float z = 2.f * uniform (generator) - 1.f;
    const float angle = 2.f * kPi * uniform (generator);
    const float s = std::sqrt (std::max (0.f, 1.f - z * z));
    const float x = s * std::cos (angle), y = s * std::sin (angle);
    cloud->push_back (surfel (x, y, z, x, y, z));
  }
  return cloud;
}

/** \brief Geodesic distance on the cylinder of sampleCylinder: the unrolled Euclidean distance. */
inline double
cylinderGeodesic (const pcl::PointNormal &p, const pcl::PointNormal &q, float radius)
{
  double angle = std::abs (std::atan2 (p.y, p.x) - std::atan2 (q.y, q.x));
  angle = std::min (angle, 2.0 * M_PI - angle);
  return std::hypot (radius * angle, static_cast<double> (p.z) - q.z);
}

/** \brief Geodesic distance on the unit sphere: the great-circle angle. */
inline double
sphereGeodesic (const pcl::PointNormal &p, const pcl::PointNormal &q)
{
  const double dot =
      static_cast<double> (p.x) * q.x + static_cast<double> (p.y) * q.y + static_cast<double> (p.z) * q.z;
  return std::acos (std::clamp (dot, -1.0, 1.0));
}
} // namespace sampled_surfaces
