#include <pcl_isomatch/cloud_smoothing.h>
#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/mesh_io.h>
#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/surface_loading.h>
#include <pcl_isomatch/surfel_sampling.h>

#include "io_support.h"
#include "pcd_reading.h"
#include "point_fields.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace
{
using Clock = std::chrono::steady_clock;

double
secondsSince (Clock::time_point start)
{
  return std::chrono::duration<double> (Clock::now () - start).count ();
}

std::string
surfaceError (const std::string &path, const std::string &reason)
{
  return "cannot read surface '" + path + "': " + reason;
}

// Copies x, y, z, the normals and the curvature when the blob has them, whatever their type.
bool
toPointNormal (const pcl::PCLPointCloud2 &blob, pcl::PointCloud<pcl::PointNormal> &cloud, bool &has_normals)
{
  std::vector<float> x, y, z, nx, ny, nz, curvature;
  if (!detail::readField (blob, "x", x) || !detail::readField (blob, "y", y) || !detail::readField (blob, "z", z))
    return false;
  has_normals = detail::readField (blob, "normal_x", nx) && detail::readField (blob, "normal_y", ny) &&
                detail::readField (blob, "normal_z", nz);
  const bool has_curvature = detail::readField (blob, "curvature", curvature);
  cloud.resize (x.size ());
  for (std::size_t i = 0; i < x.size (); ++i)
  {
    pcl::PointNormal &p = cloud[i];
    p.x = x[i];
    p.y = y[i];
    p.z = z[i];
    p.normal_x = has_normals ? nx[i] : 0.f;
    p.normal_y = has_normals ? ny[i] : 0.f;
    p.normal_z = has_normals ? nz[i] : 0.f;
    p.curvature = has_curvature ? curvature[i] : 0.f;
  }
  return true;
}

// Keeps the points for which keep (point) is true; returns how many were removed.
template <typename Predicate>
std::size_t
keepPoints (pcl::PointCloud<pcl::PointNormal> &cloud, Predicate keep)
{
  const std::size_t before = cloud.size ();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < before; ++i)
    if (keep (cloud[i]))
      cloud[kept++] = cloud[i];
  cloud.resize (kept);
  return before - kept;
}

// Refuses a surface whose points all coincide or whose size floats cannot measure.
bool
checkExtent (const std::string &path, const pcl::PointCloud<pcl::PointNormal> &cloud, std::string &error)
{
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d high = -low;
  for (const auto &p : cloud)
  {
    low = low.cwiseMin (p.getVector3fMap ().cast<double> ());
    high = high.cwiseMax (p.getVector3fMap ().cast<double> ());
  }
  const double extent = (high - low).norm ();
  if (cloud.size () == 1)
  {
    error = surfaceError (path, "it holds a single point; a surface needs many, give a denser cloud");
    return false;
  }
  if (extent == 0.0)
  {
    error = surfaceError (path, "all its " + std::to_string (cloud.size ()) +
                                    " points coincide, so it has no shape; give a surface with extent");
    return false;
  }
  if (extent < kSmallestSurfaceExtent || extent > kLargestSurfaceExtent)
  {
    char size[32];
    std::snprintf (size, sizeof (size), "%g", extent);
    error = surfaceError (path, std::string ("its bounding box diagonal is ") + size +
                                    " units, outside the 1e-15 to 1e15 that float distances measure; "
                                    "rescale it (signatures do not depend on scale)");
    return false;
  }
  return true;
}

bool
sampleMesh (const std::string &path, const SurfaceLoadingOptions &options, pcl::PointCloud<pcl::PointNormal> &cloud,
            std::string &error, SurfaceLoadingReport &report)
{
  auto start = Clock::now ();
  pcl::PolygonMesh::Ptr mesh (new pcl::PolygonMesh);
  if (!loadMesh (path, *mesh, error))
    return false;
  report.load_seconds = secondsSince (start);
  report.from_mesh = true;
  report.mesh_vertices = static_cast<std::size_t> (mesh->cloud.width) * mesh->cloud.height;
  report.mesh_faces = mesh->polygons.size ();

  start = Clock::now ();
  SurfelSampling sampling;
  sampling.setInputMesh (mesh);
  sampling.setNumberOfSamples (options.samples);
  sampling.setSeed (options.seed);
  bool sampled = false;
  {
    // loadMesh has validated the mesh: the only failure left is a mesh without area.
    const detail::QuietConsole quiet;
    sampled = sampling.compute (cloud);
  }
  if (!sampled)
  {
    error = "cannot sample mesh '" + path +
            "': its total area is zero (every face is degenerate); "
            "give a mesh with area";
    return false;
  }
  report.sampling_seconds = secondsSince (start);
  report.mesh_area = sampling.getSurfaceArea ();
  report.mesh = mesh;
  return true;
}

/** PCA normals of normal_k neighbours, oriented towards the origin as PCL does. */
void
estimateNormals (const SurfaceLoadingOptions &options, const pcl::PointCloud<pcl::PointNormal>::Ptr &points)
{
  pcl::NormalEstimationOMP<pcl::PointNormal, pcl::Normal> estimation;
  estimation.setNumberOfThreads (static_cast<unsigned> (options.threads));
  estimation.setInputCloud (points);
  estimation.setKSearch (options.normal_k);
  pcl::PointCloud<pcl::Normal> normals;
  {
    const detail::QuietConsole quiet;
    estimation.compute (normals);
  }
  if (normals.size () == points->size ())
    for (std::size_t i = 0; i < normals.size (); ++i)
    {
      (*points)[i].getNormalVector3fMap () = normals[i].getNormalVector3fMap ();
      (*points)[i].curvature = normals[i].curvature;
    }
}

bool
readCloud (const std::string &path, const SurfaceLoadingOptions &options, pcl::PointCloud<pcl::PointNormal> &cloud,
           std::string &error, SurfaceLoadingReport &report)
{
  const std::string extension = lowercaseExtension (path);
  auto start = Clock::now ();
  pcl::PCLPointCloud2 blob;
  std::string reason = "wrong content, corrupt or truncated";
  bool read = false;
  {
    const detail::QuietConsole quiet;
    if (extension == ".pcd")
      read = detail::readPcd (path, blob, reason);
    else
      read = pcl::PLYReader ().read (path, blob) >= 0;
  }
  if (!read)
  {
    error = surfaceError (path, "not a readable " + std::string (extension == ".pcd" ? "PCD" : "PLY") + " file (" +
                                    reason + "); export it again");
    return false;
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr points (new pcl::PointCloud<pcl::PointNormal>);
  bool has_normals = false;
  if (!toPointNormal (blob, *points, has_normals))
  {
    error = surfaceError (path, "its points have no numeric x, y, z fields; give a cloud of 3D points");
    return false;
  }
  report.load_seconds = secondsSince (start);

  const std::size_t total = points->size ();
  const std::size_t non_finite = keepPoints (*points, [] (const pcl::PointNormal &p) {
    return std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z);
  });
  if (non_finite > 0)
    PCL_WARN ("[pcl::isomatch::loadSurface] Removed %zu of %zu points of '%s' with NaN or "
              "infinite coordinates.\n",
              non_finite, total, path.c_str ());

  std::size_t bad_normals = 0;
  if (!has_normals && !points->empty ())
  {
    start = Clock::now ();
    pcl::PointCloud<pcl::PointNormal>::Ptr smoothed (new pcl::PointCloud<pcl::PointNormal>);
    const double radius = options.smoothing > 0.0
                              ? smoothCloud (*points, options.normal_k, options.smoothing, options.threads, *smoothed)
                              : 0.0;
    if (radius > 0.0 && smoothed->empty ())
    {
      error = surfaceError (path, "smoothing within " + std::to_string (radius) +
                                      " units leaves no point with 3 neighbours; raise -smoothing");
      return false;
    }
    if (radius > 0.0)
    {
      if (smoothed->size () < points->size ())
        PCL_WARN ("[pcl::isomatch::loadSurface] Smoothing removed %zu of %zu points of '%s' with fewer than 3 "
                  "neighbours within its radius.\n",
                  points->size () - smoothed->size (), total, path.c_str ());
      points = smoothed;
    }
    else // no smoothing asked, or too few distinct points to smooth: the points as they are
      estimateNormals (options, points);
    report.normals_seconds = secondsSince (start);
  }
  // PCA leaves NaN where the neighbourhood is degenerate (fewer than 3 points, all collinear) and
  // normals off unit length where coordinates span many orders of magnitude; file normals may
  // have any length.
  if (!points->empty ())
    bad_normals = keepPoints (*points, [] (pcl::PointNormal &p) {
      const float length = p.getNormalVector3fMap ().norm ();
      if (!(length > 0.f) || !std::isfinite (length))
        return false;
      p.getNormalVector3fMap () /= length;
      return true;
    });
  if (bad_normals > 0)
    PCL_WARN ("[pcl::isomatch::loadSurface] Removed %zu of %zu points of '%s' whose normal is "
              "zero, NaN or infinite.\n",
              bad_normals, total, path.c_str ());
  if (points->empty ())
  {
    error = surfaceError (path, "no point with finite coordinates and a valid normal remains (" +
                                    std::to_string (total) + " read); check the file");
    return false;
  }
  points->width = static_cast<std::uint32_t> (points->size ());
  points->height = 1;
  points->is_dense = true;
  cloud.swap (*points);
  return true;
}
} // namespace

bool
readsAsMesh (const std::string &path)
{
  const std::string extension = lowercaseExtension (path);
  if (extension == ".obj" || extension == ".off")
    return true;
  detail::PlyHeader header;
  std::string ignored;
  return extension == ".ply" && detail::readPlyHeader (path, "surface", header, ignored) && header.faces > 0;
}

bool
loadSurface (const std::string &path, const SurfaceLoadingOptions &options, pcl::PointCloud<pcl::PointNormal> &cloud,
             std::string &error, SurfaceLoadingReport *report)
{
  if (options.samples == 0)
  {
    error = surfaceError (path, "the number of samples is 0; ask for at least 1");
    return false;
  }
  if (options.normal_k < 3)
  {
    error = surfaceError (path, "normal estimation needs at least 3 neighbours, not " +
                                    std::to_string (options.normal_k) + "; raise normal_k");
    return false;
  }
  if (options.threads < 0)
  {
    error = surfaceError (path, "the thread count is negative; give 0 (automatic) or more");
    return false;
  }
  if (!(options.smoothing >= 0.0) || !std::isfinite (options.smoothing))
  {
    error = surfaceError (path, "the smoothing radius factor is negative or not finite; give 0 (none) or more");
    return false;
  }
  if (!detail::checkInputFile (path, "surface", error))
    return false;

  const std::string extension = lowercaseExtension (path);
  if (extension != ".obj" && extension != ".off" && extension != ".ply" && extension != ".pcd")
  {
    error = surfaceError (path, "unknown extension '" + extension +
                                    "'; give a mesh (.ply, .obj, .off) or a cloud (.pcd, .ply)");
    return false;
  }
  SurfaceLoadingReport done;
  pcl::PointCloud<pcl::PointNormal> loaded;
  try
  {
    detail::PlyHeader header;
    if (extension == ".ply" && !detail::readPlyHeader (path, "surface", header, error))
      return false;
    const bool is_mesh = extension == ".obj" || extension == ".off" || header.faces > 0;
    if (!(is_mesh ? sampleMesh (path, options, loaded, error, done) : readCloud (path, options, loaded, error, done)) ||
        !checkExtent (path, loaded, error))
      return false;
  }
  catch (const std::bad_alloc &)
  {
    error = surfaceError (path, "not enough memory to hold it; free memory or use a smaller file");
    return false;
  }
  catch (const std::exception &e)
  {
    // PCL's readers throw on some malformed files.
    error = surfaceError (path, std::string ("corrupt file (") + e.what () + "); export it again");
    return false;
  }
  cloud.swap (loaded);
  if (report != nullptr)
    *report = done;
  return true;
}
} // namespace isomatch
} // namespace pcl
