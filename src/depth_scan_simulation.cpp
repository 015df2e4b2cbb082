#include "point_fields.h"

#include <pcl_isomatch/depth_scan_simulation.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace pcl
{
namespace isomatch
{
namespace
{
using Triangle = std::array<std::size_t, 3>;

// Bounds that keep a scan in memory: a 4096 × 4096 image, and 100 million pixels over all views
// (a depth buffer of 8 bytes per pixel, a cloud of 16 bytes per point).
constexpr long long kMaxPixels = 4096LL * 4096LL;
constexpr long long kMaxScannedPixels = 100000000LL;

// A pinhole camera at `position` looking at `target`: rows of `rotation` are its x (image right),
// y (image down) and z (optical axis) in the mesh's frame.
struct Camera
{
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  double focal, centre_x, centre_y;
};

Camera
cameraLookingAt (const Eigen::Vector3d &position, const Eigen::Vector3d &target, int width, int height,
                 double field_of_view)
{
  const Eigen::Vector3d forward = (target - position).normalized ();
  // Any up that is not the optical axis: the roll of the view does not matter to its points.
  const Eigen::Vector3d up = std::abs (forward.z ()) < 0.9 ? Eigen::Vector3d::UnitZ () : Eigen::Vector3d::UnitX ();
  const Eigen::Vector3d right = forward.cross (up).normalized ();
  const Eigen::Vector3d down = forward.cross (right);
  Camera camera;
  camera.position = position;
  camera.rotation.row (0) = right;
  camera.rotation.row (1) = down;
  camera.rotation.row (2) = forward;
  camera.focal = 0.5 * width / std::tan (0.5 * field_of_view);
  camera.centre_x = 0.5 * width;
  camera.centre_y = 0.5 * height;
  return camera;
}

// The depth along the optical axis of the nearest triangle behind every pixel centre, +inf where
// none is. Depth is interpolated linearly in 1 / z, which is what is linear across the image.
std::vector<double>
renderDepth (const std::vector<Eigen::Vector3d> &vertices, const std::vector<Triangle> &triangles, const Camera &camera,
             int width, int height)
{
  std::vector<double> depth (static_cast<std::size_t> (width) * height, std::numeric_limits<double>::infinity ());
  std::vector<Eigen::Vector3d> projected (vertices.size ()); // pixel x, pixel y, depth
  for (std::size_t v = 0; v < vertices.size (); ++v)
  {
    const Eigen::Vector3d p = camera.rotation * (vertices[v] - camera.position);
    projected[v] = {camera.focal * p.x () / p.z () + camera.centre_x, camera.focal * p.y () / p.z () + camera.centre_y,
                    p.z ()};
  }
  for (const Triangle &t : triangles)
  {
    const Eigen::Vector3d &a = projected[t[0]], &b = projected[t[1]], &c = projected[t[2]];
    // The camera is outside the bounding sphere, so a vertex behind it is a bug, not a view.
    if (!(a.z () > 0.0 && b.z () > 0.0 && c.z () > 0.0))
      continue;
    const double area = (b.x () - a.x ()) * (c.y () - a.y ()) - (b.y () - a.y ()) * (c.x () - a.x ());
    if (!(std::abs (area) > 0.0))
      continue; // seen edge-on: no pixel centre lies strictly inside
    // The pixels whose centres may lie inside, clamped in double: a narrow field of view puts
    // vertices far outside the image, beyond what an int holds.
    const auto first = [] (double low, int size) {
      return static_cast<int> (std::clamp (std::floor (low - 0.5), 0.0, static_cast<double> (size)));
    };
    const auto last = [] (double high, int size) {
      return static_cast<int> (std::clamp (std::ceil (high - 0.5), -1.0, size - 1.0));
    };
    const int x0 = first (std::min ({a.x (), b.x (), c.x ()}), width);
    const int x1 = last (std::max ({a.x (), b.x (), c.x ()}), width);
    const int y0 = first (std::min ({a.y (), b.y (), c.y ()}), height);
    const int y1 = last (std::max ({a.y (), b.y (), c.y ()}), height);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric weights from the signed areas of the sub-triangles; all of one sign inside.
        const double wa = ((b.x () - px) * (c.y () - py) - (b.y () - py) * (c.x () - px)) / area;
        const double wb = ((c.x () - px) * (a.y () - py) - (c.y () - py) * (a.x () - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0)
          continue;
        const double z = 1.0 / (wa / a.z () + wb / b.z () + wc / c.z ());
        double &nearest = depth[static_cast<std::size_t> (y) * width + x];
        nearest = std::min (nearest, z);
      }
  }
  return depth;
}

// Uniform on the unit sphere: a normalised Gaussian vector.
Eigen::Vector3d
randomDirection (std::mt19937_64 &generator)
{
  std::normal_distribution<double> normal;
  Eigen::Vector3d direction;
  do
    direction = {normal (generator), normal (generator), normal (generator)};
  while (!(direction.norm () > 1e-12));
  return direction.normalized ();
}
} // namespace

bool
DepthScanSimulation::compute (pcl::PointCloud<pcl::PointXYZ> &output, std::string &error)
{
  cameras_.clear ();
  output.clear ();
  if (!mesh_)
  {
    error = "no mesh to scan; call setInputMesh first";
    return false;
  }
  const long long pixels = static_cast<long long> (width_) * height_;
  if (width_ < 1 || height_ < 1 || pixels > kMaxPixels)
  {
    error = "the image size " + std::to_string (width_) + "×" + std::to_string (height_) +
            " must be at least 1×1 and at most " + std::to_string (kMaxPixels) + " pixels";
    return false;
  }
  if (!(field_of_view_ > 0.0 && field_of_view_ < M_PI))
  {
    error = "the field of view must be between 0 and 180 degrees, exclusive";
    return false;
  }
  if (!(camera_distance_ > 1.0) || !std::isfinite (camera_distance_))
  {
    error = "the camera distance must be above 1 bounding-sphere radius, so that the camera is outside the mesh";
    return false;
  }
  const long long views = directions_.empty () ? views_ : static_cast<long long> (directions_.size ());
  if (views < 1 || views * pixels > kMaxScannedPixels)
  {
    error = "the number of views must be at least 1, and views × pixels at most " + std::to_string (kMaxScannedPixels) +
            " (" + std::to_string (views) + " views of " + std::to_string (pixels) + ")";
    return false;
  }
  for (const Eigen::Vector3d &direction : directions_)
    if (!(direction.norm () > 0.0) || !direction.allFinite ())
    {
      error = "a view direction must be a finite non-zero vector";
      return false;
    }
  if (!(noise_sigma_ >= 0.0 && noise_quantisation_ >= 0.0) || !std::isfinite (noise_sigma_) ||
      !std::isfinite (noise_quantisation_))
  {
    error = "the noise's standard deviation and quantisation must be finite and at least 0";
    return false;
  }
  std::vector<float> x, y, z;
  if (!detail::readField (mesh_->cloud, "x", x) || !detail::readField (mesh_->cloud, "y", y) ||
      !detail::readField (mesh_->cloud, "z", z))
  {
    error = "the mesh vertices have no numeric x, y, z fields";
    return false;
  }
  std::vector<Eigen::Vector3d> vertices (x.size ());
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ()), high = -low;
  for (std::size_t v = 0; v < x.size (); ++v)
  {
    vertices[v] = {x[v], y[v], z[v]};
    if (!vertices[v].allFinite ())
    {
      error = "vertex " + std::to_string (v) + " of the mesh has a NaN or infinite coordinate";
      return false;
    }
    low = low.cwiseMin (vertices[v]);
    high = high.cwiseMax (vertices[v]);
  }
  std::vector<Triangle> triangles;
  for (std::size_t f = 0; f < mesh_->polygons.size (); ++f)
  {
    const auto &corners = mesh_->polygons[f].vertices;
    for (const auto corner : corners)
      if (corner < 0 || static_cast<std::size_t> (corner) >= vertices.size ())
      {
        error = "face " + std::to_string (f) + " refers to vertex " + std::to_string (corner) + ", but the mesh has " +
                std::to_string (vertices.size ()) + " vertices";
        return false;
      }
    for (std::size_t c = 1; c + 1 < corners.size (); ++c)
      triangles.push_back ({static_cast<std::size_t> (corners[0]), static_cast<std::size_t> (corners[c]),
                            static_cast<std::size_t> (corners[c + 1])});
  }
  if (triangles.empty ())
  {
    error = "the mesh has no triangles to scan";
    return false;
  }
  const Eigen::Vector3d centre = 0.5 * (low + high);
  const double diagonal = (high - low).norm ();
  double radius = 0.0;
  for (const Eigen::Vector3d &v : vertices)
    radius = std::max (radius, (v - centre).norm ());
  if (!(radius > 0.0))
  {
    error = "the mesh has no extent: all its vertices coincide";
    return false;
  }

  std::mt19937_64 generator (seed_);
  std::vector<Eigen::Vector3d> directions = directions_;
  for (int view = 0; directions_.empty () && view < views_; ++view)
    directions.push_back (randomDirection (generator));
  const double centre_depth = camera_distance_ * radius;
  // Disparity is what the sensor measures: its noise and its steps are constant in 1 / z.
  const double inverse_sigma = noise_sigma_ * diagonal / (centre_depth * centre_depth);
  const double inverse_step = noise_quantisation_ * diagonal / (centre_depth * centre_depth);
  std::normal_distribution<double> noise (0.0, 1.0);
  for (const Eigen::Vector3d &direction : directions)
  {
    const Camera camera =
        cameraLookingAt (centre + centre_depth * direction.normalized (), centre, width_, height_, field_of_view_);
    cameras_.push_back (camera.position);
    const std::vector<double> depth = renderDepth (vertices, triangles, camera, width_, height_);
    for (int py = 0; py < height_; ++py)
      for (int px = 0; px < width_; ++px)
      {
        const double d = depth[static_cast<std::size_t> (py) * width_ + px];
        if (!std::isfinite (d))
          continue;
        double inverse = 1.0 / d + inverse_sigma * noise (generator);
        // A step too small to count in is no quantisation at all.
        if (const double steps = inverse / inverse_step; inverse_step > 0.0 && std::isfinite (steps))
          inverse = std::round (steps) * inverse_step;
        if (!(inverse > 0.0))
          continue; // noise beyond infinity: the sensor reports no depth there
        const double measured = 1.0 / inverse;
        const Eigen::Vector3d ray ((px + 0.5 - camera.centre_x) / camera.focal,
                                   (py + 0.5 - camera.centre_y) / camera.focal, 1.0);
        const Eigen::Vector3d point = camera.position + camera.rotation.transpose () * (measured * ray);
        output.push_back (pcl::PointXYZ (static_cast<float> (point.x ()), static_cast<float> (point.y ()),
                                         static_cast<float> (point.z ())));
      }
  }
  if (output.empty ())
  {
    error = "no view sees any of the mesh: its triangles are degenerate or seen edge-on, or the noise puts every "
            "depth beyond the sensor's range";
    return false;
  }
  output.width = static_cast<std::uint32_t> (output.size ());
  output.height = 1;
  output.is_dense = true;
  return true;
}
} // namespace isomatch
} // namespace pcl
