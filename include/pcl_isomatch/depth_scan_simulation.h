#pragma once
// What a depth camera sees of a mesh: one or more views rendered and back-projected to x y z.
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Simulate the scan of a mesh by a depth camera: the points it sees from one or a few
  * viewpoints, in the mesh's units and frame, x y z only, with a sensor's noise.
  *
  * Each view is a pinhole camera on a sphere around the mesh's bounding sphere (centre c,
  * radius R), at getCameraDistance () × R from c and looking at c. A z-buffer rasteriser of the
  * triangles (polygons split into fans) finds the nearest surface behind every pixel centre;
  * that depth z along the optical axis, with noise, is back-projected to a point. Views are
  * merged into one cloud, as a scanner's registered views are. No normals: like a real scan,
  * the cloud gets them estimated.
  *
  * The noise is that of a structured-light or stereo sensor, which measures disparity, the
  * inverse of depth: Gaussian noise added to 1 / z, so that the depth's standard deviation is,
  * to first order, σ(z) = s · D · (z / z₀)², and a quantisation of 1 / z in steps that make the
  * depth step q · D · (z / z₀)², where D is the mesh's bounding-box diagonal and
  * z₀ = getCameraDistance () × R the depth of c. Both fractions are of the shape's size, so the
  * same settings degrade every shape alike.
  *
  * Viewpoints are drawn uniformly on the sphere from getSeed (), unless given with
  * setViewDirections (); the same settings give the same cloud.
  */
class DepthScanSimulation
{
public:
  /** \brief Set the mesh to scan: vertices with numeric x, y, z fields and polygons. */
  void
  setInputMesh (const pcl::PolygonMesh::ConstPtr &mesh)
  {
    mesh_ = mesh;
  }

  /** \brief Set the image size in pixels.
    * \param[in] width, height at least 1 each, at most 4096 × 4096 pixels (default 640 × 480, VGA
    * as consumer depth cameras)
    */
  void
  setImageSize (int width, int height)
  {
    width_ = width;
    height_ = height;
  }

  /** \brief The image width in pixels. */
  int
  getImageWidth () const
  {
    return width_;
  }

  /** \brief The image height in pixels. */
  int
  getImageHeight () const
  {
    return height_;
  }

  /** \brief Set the horizontal field of view; pixels are square.
    * \param[in] radians in (0, π) (default 58°, a consumer depth camera's)
    */
  void
  setFieldOfView (double radians)
  {
    field_of_view_ = radians;
  }

  /** \brief The horizontal field of view in radians. */
  double
  getFieldOfView () const
  {
    return field_of_view_;
  }

  /** \brief Set how far the cameras are from the centre, in bounding-sphere radii.
    * \param[in] radii above 1, so the camera is outside the mesh (default 3: the whole shape
    * fits the default field of view)
    */
  void
  setCameraDistance (double radii)
  {
    camera_distance_ = radii;
  }

  /** \brief The cameras' distance from the centre, in bounding-sphere radii. */
  double
  getCameraDistance () const
  {
    return camera_distance_;
  }

  /** \brief Set the number of views merged into the scan, at seeded viewpoints.
    * \param[in] views at least 1, and views × pixels at most 100 million (default 1)
    */
  void
  setNumberOfViews (int views)
  {
    views_ = views;
  }

  /** \brief The number of views. */
  int
  getNumberOfViews () const
  {
    return views_;
  }

  /** \brief Set the seed of the viewpoints and the noise (default 0). */
  void
  setSeed (unsigned seed)
  {
    seed_ = seed;
  }

  /** \brief The seed of the viewpoints and the noise. */
  unsigned
  getSeed () const
  {
    return seed_;
  }

  /** \brief Set the sensor noise at the depth of the centre, as fractions of the bounding-box
    * diagonal (see the class description); 0 and 0 give exact depths.
    * \param[in] sigma the standard deviation s of the depth noise, at least 0 (default 0.003)
    * \param[in] quantisation the depth step q, at least 0 (default 0.001)
    */
  void
  setNoise (double sigma, double quantisation)
  {
    noise_sigma_ = sigma;
    noise_quantisation_ = quantisation;
  }

  /** \brief The standard deviation s of the depth noise (a fraction of the diagonal). */
  double
  getNoiseSigma () const
  {
    return noise_sigma_;
  }

  /** \brief The depth quantisation step q (a fraction of the diagonal). */
  double
  getNoiseQuantisation () const
  {
    return noise_quantisation_;
  }

  /** \brief Look from these directions (from the centre towards each camera) instead of seeded
    * ones: one view each, overriding setNumberOfViews (). Empty: seeded views. */
  void
  setViewDirections (const std::vector<Eigen::Vector3d> &directions)
  {
    directions_ = directions;
  }

  /** \brief The camera positions of the last compute (), in the mesh's frame. */
  const std::vector<Eigen::Vector3d> &
  getCameraPositions () const
  {
    return cameras_;
  }

  /** \brief Scan the mesh.
    * \param[out] output the points seen, in the mesh's units and frame (width = number of
    * points, height 1)
    * \param[out] error one line saying what is wrong, set when false is returned
    * \return false when the settings are out of range, the mesh has no numeric x, y, z, a
    * polygon names a missing vertex, or no view sees any of the mesh
    */
  bool
  compute (pcl::PointCloud<pcl::PointXYZ> &output, std::string &error);

private:
  pcl::PolygonMesh::ConstPtr mesh_;
  int width_ = 640, height_ = 480;
  double field_of_view_ = 58.0 * M_PI / 180.0;
  double camera_distance_ = 3.0;
  int views_ = 1;
  unsigned seed_ = 0;
  double noise_sigma_ = 0.003, noise_quantisation_ = 0.001;
  std::vector<Eigen::Vector3d> directions_;
  std::vector<Eigen::Vector3d> cameras_;
};
} // namespace isomatch
} // namespace pcl
