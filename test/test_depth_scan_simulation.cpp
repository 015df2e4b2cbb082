// The scan simulator against scenes whose views are known in closed form: a plane seen face on,
// a sphere's visible cap, and the noise model of a disparity sensor.
#include "laplacian_test_surfaces.h"

#include <pcl_isomatch/depth_scan_simulation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace
{
using pcl::isomatch::DepthScanSimulation;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

pcl::PolygonMesh::ConstPtr
shared (const pcl::PolygonMesh &mesh)
{
  return std::make_shared<const pcl::PolygonMesh> (mesh);
}

// The 2 × 2 square z = 0, [0, 2]², seen from straight above its centre.
DepthScanSimulation
squareFromAbove ()
{
  DepthScanSimulation scan;
  scan.setInputMesh (shared (laplacian_test::rectangleGrid (2.0, 2.0, 8, 8)));
  scan.setViewDirections ({Eigen::Vector3d::UnitZ ()});
  return scan;
}

Cloud
scanned (DepthScanSimulation &scan)
{
  Cloud cloud;
  std::string error;
  EXPECT_TRUE (scan.compute (cloud, error)) << error;
  return cloud;
}

// The default camera's focal length in pixels.
double
focalLength (const DepthScanSimulation &scan)
{
  return 0.5 * scan.getImageWidth () / std::tan (0.5 * scan.getFieldOfView ());
}
} // namespace

TEST (DepthScanSimulation, PlaneSeenFaceOnFillsItsPixelsAtExactDepth)
{
  DepthScanSimulation scan = squareFromAbove ();
  scan.setNoise (0.0, 0.0);
  const Cloud cloud = scanned (scan);
  for (const auto &p : cloud)
  {
    EXPECT_NEAR (p.z, 0.f, 1e-5f);
    EXPECT_GE (p.x, -1e-5f);
    EXPECT_LE (p.x, 2.f + 1e-5f);
    EXPECT_GE (p.y, -1e-5f);
    EXPECT_LE (p.y, 2.f + 1e-5f);
  }
  // The square's image is a square of 2 f / z0 pixels a side, z0 = 3 R, R = √2: every pixel
  // centre inside it sees the plane, so the count is its area up to the pixels along its border.
  ASSERT_EQ (scan.getCameraPositions ().size (), 1u);
  const double side = 2.0 * focalLength (scan) / (3.0 * std::sqrt (2.0));
  EXPECT_NEAR (static_cast<double> (cloud.size ()), side * side, 4.0 * side);
  EXPECT_EQ (cloud.width, cloud.size ());
  EXPECT_EQ (cloud.height, 1u);
  EXPECT_TRUE (cloud.is_dense);
}

TEST (DepthScanSimulation, TiltedPlaneKeepsItsPointsOnThePlane)
{
  // Two large triangles tilted 60° away from the camera: depth interpolated linearly in the
  // image (in 1 / z) keeps every point on the plane; interpolated linearly in z it would not.
  const double tilt = 60.0 * M_PI / 180.0;
  const Eigen::Vector3d u (1.0, 0.0, 0.0), v (0.0, std::cos (tilt), std::sin (tilt));
  const std::vector<Eigen::Vector3d> corners = {-u - v, u - v, u + v, -u + v};
  DepthScanSimulation scan;
  scan.setInputMesh (shared (laplacian_test::makeMesh (corners, {{0, 1, 2}, {0, 2, 3}})));
  scan.setViewDirections ({Eigen::Vector3d::UnitZ ()});
  scan.setNoise (0.0, 0.0);
  const Cloud cloud = scanned (scan);
  ASSERT_GT (cloud.size (), 1000u);
  const Eigen::Vector3d normal = u.cross (v);
  double farthest = 0.0;
  for (const auto &p : cloud)
    farthest = std::max (farthest, std::abs (normal.dot (p.getVector3fMap ().cast<double> ())));
  EXPECT_LT (farthest, 1e-5);
}

TEST (DepthScanSimulation, SphereShowsItsVisibleCapAndNothingBehindIt)
{
  DepthScanSimulation scan;
  scan.setInputMesh (shared (laplacian_test::icosphere (4)));
  scan.setViewDirections ({Eigen::Vector3d::UnitX ()});
  scan.setNoise (0.0, 0.0);
  const Cloud cloud = scanned (scan);
  // From distance d = 3 the visible cap of the unit sphere ends where cos θ = 1 / d.
  float lowest = 1.f;
  for (const auto &p : cloud)
  {
    const Eigen::Vector3f point = p.getVector3fMap ();
    EXPECT_NEAR (point.norm (), 1.f, 0.01f); // the icosphere's chords lie within 1 % of the sphere
    EXPECT_GE (point.x (), 1.f / 3.f - 0.02f);
    lowest = std::min (lowest, point.x ());
  }
  EXPECT_LT (lowest, 1.f / 3.f + 0.05f); // and the view reaches the cap's edge
  // The silhouette is the disc of the cone of half-angle asin (1 / 3), f tan of it pixels wide.
  const double radius = focalLength (scan) * std::tan (std::asin (1.0 / 3.0));
  EXPECT_NEAR (static_cast<double> (cloud.size ()), M_PI * radius * radius, 0.03 * M_PI * radius * radius);
}

TEST (DepthScanSimulation, ViewsMergeInTheMeshsFrame)
{
  DepthScanSimulation scan;
  scan.setInputMesh (shared (laplacian_test::icosphere (3)));
  scan.setNoise (0.0, 0.0);
  scan.setViewDirections ({Eigen::Vector3d::UnitX ()});
  const std::size_t one = scanned (scan).size ();
  scan.setViewDirections ({Eigen::Vector3d::UnitX (), -Eigen::Vector3d::UnitX ()});
  const Cloud both = scanned (scan);
  EXPECT_NEAR (static_cast<double> (both.size ()), 2.0 * one, 0.01 * one); // the sphere looks alike from either side
  const auto front = std::count_if (both.begin (), both.end (), [] (const pcl::PointXYZ &p) { return p.x > 0.f; });
  EXPECT_EQ (static_cast<std::size_t> (front), one);
  EXPECT_EQ (scan.getCameraPositions ().size (), 2u);
  EXPECT_NEAR (scan.getCameraPositions ()[1].x (), -3.0, 1e-5);
}

TEST (DepthScanSimulation, DepthNoiseIsTheDisparitySensorsAtTheCentresDepth)
{
  // Every pixel of the square seen face on is at the centre's depth z0, where the model's σ is
  // s × the diagonal.
  DepthScanSimulation scan = squareFromAbove ();
  const double diagonal = std::sqrt (8.0);
  scan.setNoise (0.01, 0.0);
  const Cloud noisy = scanned (scan);
  ASSERT_GT (noisy.size (), 1000u);
  double sum = 0.0, squares = 0.0;
  for (const auto &p : noisy)
  {
    sum += p.z;
    squares += static_cast<double> (p.z) * p.z;
  }
  const double mean = sum / noisy.size ();
  const double deviation = std::sqrt (squares / noisy.size () - mean * mean);
  EXPECT_NEAR (deviation, 0.01 * diagonal, 0.05 * 0.01 * diagonal);
  EXPECT_NEAR (mean, 0.0, 0.05 * 0.01 * diagonal);

  // Quantisation alone: one depth for the whole square, within half a step of the true one.
  scan.setNoise (0.0, 0.01);
  const Cloud stepped = scanned (scan);
  std::set<float> depths;
  for (const auto &p : stepped)
    depths.insert (p.z);
  EXPECT_EQ (depths.size (), 1u);
  EXPECT_LE (std::abs (*depths.begin ()), 0.5 * 0.01 * diagonal * 1.01);
}

TEST (DepthScanSimulation, SeedsGiveTheSameScanAndOthersAnother)
{
  DepthScanSimulation scan;
  scan.setInputMesh (shared (laplacian_test::icosphere (3)));
  scan.setNumberOfViews (3);
  scan.setSeed (5);
  const Cloud first = scanned (scan);
  const std::vector<Eigen::Vector3d> cameras = scan.getCameraPositions ();
  ASSERT_EQ (cameras.size (), 3u);
  const Cloud again = scanned (scan);
  ASSERT_EQ (first.size (), again.size ());
  EXPECT_TRUE (std::equal (first.begin (), first.end (), again.begin (),
                           [] (const auto &a, const auto &b) { return a.x == b.x && a.y == b.y && a.z == b.z; }));
  for (const Eigen::Vector3d &camera : cameras)
    EXPECT_NEAR (camera.norm (), 3.0, 1e-5); // on the sphere of 3 radii around the centre
  scan.setSeed (6);
  scanned (scan);
  EXPECT_FALSE (scan.getCameraPositions ()[0].isApprox (cameras[0]));
}

TEST (DepthScanSimulation, RefusesWhatItCannotScanInOneLine)
{
  const auto refusal = [] (DepthScanSimulation scan) {
    Cloud cloud;
    std::string error;
    EXPECT_FALSE (scan.compute (cloud, error));
    EXPECT_FALSE (error.empty ());
    EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
    EXPECT_TRUE (cloud.empty ());
    return error;
  };
  EXPECT_NE (refusal (DepthScanSimulation ()).find ("no mesh"), std::string::npos);
  DepthScanSimulation scan = squareFromAbove ();
  scan.setViewDirections ({});
  scan.setNumberOfViews (0);
  EXPECT_NE (refusal (scan).find ("views"), std::string::npos);
  scan = squareFromAbove ();
  scan.setFieldOfView (M_PI);
  EXPECT_NE (refusal (scan).find ("field of view"), std::string::npos);
  scan = squareFromAbove ();
  scan.setCameraDistance (1.0);
  EXPECT_NE (refusal (scan).find ("distance"), std::string::npos);
  scan = squareFromAbove ();
  scan.setNoise (-0.1, 0.0);
  EXPECT_NE (refusal (scan).find ("noise"), std::string::npos);
  scan = squareFromAbove ();
  scan.setImageSize (0, 240);
  EXPECT_NE (refusal (scan).find ("image size"), std::string::npos);
  scan = squareFromAbove ();
  scan.setViewDirections ({Eigen::Vector3d::Zero ()});
  EXPECT_NE (refusal (scan).find ("direction"), std::string::npos);

  pcl::PolygonMesh broken = laplacian_test::rectangleGrid (1.0, 1.0, 2, 2);
  broken.polygons[0].vertices[1] = 99;
  scan.setInputMesh (shared (broken));
  scan.setViewDirections ({Eigen::Vector3d::UnitZ ()});
  EXPECT_NE (refusal (scan).find ("vertex 99"), std::string::npos);
  pcl::PolygonMesh empty = laplacian_test::rectangleGrid (1.0, 1.0, 2, 2);
  empty.polygons.clear ();
  scan.setInputMesh (shared (empty));
  EXPECT_NE (refusal (scan).find ("no triangles"), std::string::npos);
}
