#pragma once

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief How loadSurface turns a file into an oriented point cloud. */
struct SurfaceLoadingOptions
{
  /** \brief Points drawn from a mesh by SurfelSampling. */
  std::size_t samples = 30000;
  /** \brief Seed of SurfelSampling. */
  unsigned seed = 0;
  /** \brief Neighbours used to estimate the normals of a cloud that has none (at least 3). */
  int normal_k = 16;
  /** \brief Smoothing of a cloud that has no normals, as sensors give them (smoothCloud): the
    * moving-least-squares radius in distances to the normal_k-th neighbour; 0 (the default)
    * estimates normals from the points as they are. Noisy scans want it (docs/SCANS.md); on
    * clean samples it rounds off detail. */
  double smoothing = 0.0;
  /** \brief Threads of the normal estimation; 0 lets OpenMP choose. */
  int threads = 0;
};

/** \brief What loadSurface did, for logs and benchmarks. */
struct SurfaceLoadingReport
{
  /** \brief True when the file was a mesh and was sampled, false when it was a cloud. */
  bool from_mesh = false;
  /** \brief Vertices and triangles of the mesh (after fan triangulation); 0 for a cloud. */
  std::size_t mesh_vertices = 0, mesh_faces = 0;
  /** \brief The mesh's own area (SurfelSampling::getSurfaceArea); 0 for a cloud. */
  double mesh_area = 0;
  /** \brief The mesh that was read, for what uses its faces (its Laplacian); null for a cloud. */
  pcl::PolygonMesh::ConstPtr mesh;
  /** \brief Seconds spent reading the file, sampling the mesh and estimating normals. */
  double load_seconds = 0, sampling_seconds = 0, normals_seconds = 0;
};

/** \brief Turn a mesh or cloud file into the oriented point cloud every pcl_isomatch stage takes.
  *
  * By extension (case-insensitive): .obj and .off are meshes, read by loadMesh and sampled by
  * SurfelSampling; a .ply is a mesh when its header declares faces and a cloud otherwise; .pcd is
  * a cloud. A cloud with normal_x, normal_y, normal_z fields (PLY nx, ny, nz) keeps its normals,
  * scaled to unit length, and its curvature field if it has one; a cloud without normals gets
  * them from pcl::NormalEstimationOMP with options.normal_k neighbours, oriented towards the
  * origin as PCL does, or, with options.smoothing, its points are smoothed and take the fitted
  * surface's normals (smoothCloud). Points with NaN or infinite coordinates, and points whose normal is zero or
  * not finite, are removed with a PCL_WARN saying how many. A surface whose points all coincide,
  * or whose bounding box diagonal is outside 1e-15 … 1e15 units (where squared float distances
  * underflow or overflow), is refused: the signature would describe coincident points.
  *
  * \param[in] path the mesh or cloud file
  * \param[in] options sampling and normal estimation settings
  * \param[out] cloud the oriented points, dense
  * \param[out] error one line (what, which file, what to do), set when false is returned
  * \param[out] report if not null, filled on success with what was done and how long each
  * stage took
  * \return true on success; false when the file cannot be read, no valid point remains or the
  * points span no measurable extent
  */
bool
loadSurface (const std::string &path, const SurfaceLoadingOptions &options, pcl::PointCloud<pcl::PointNormal> &cloud,
             std::string &error, SurfaceLoadingReport *report = nullptr);
/** \brief True when loadSurface reads \a path as a mesh (and samples it): an .obj or .off file,
  * or a .ply whose header declares faces; false for a cloud or a file that cannot be read. */
bool
readsAsMesh (const std::string &path);
} // namespace isomatch
} // namespace pcl
