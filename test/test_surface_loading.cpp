#include <pcl_isomatch/surface_loading.h>

#include "temporary_folder.h"

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace
{
namespace fs = std::filesystem;
using pcl::isomatch::loadSurface;
using pcl::isomatch::SurfaceLoadingOptions;
using pcl::isomatch::SurfaceLoadingReport;
using Cloud = pcl::PointCloud<pcl::PointNormal>;

class SurfaceLoading : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    folder_ = pcl::isomatch::test::temporaryFolder (std::string ("surface_loading_") +
                                                    ::testing::UnitTest::GetInstance ()->current_test_info ()->name ());
    options_.samples = 500;
  }

  void
  TearDown () override
  {
    fs::remove_all (folder_);
  }

  std::string
  path (const std::string &name) const
  {
    return (folder_ / name).string ();
  }

  fs::path folder_;
  SurfaceLoadingOptions options_;
};

// The unit square in z = 0 as two counter-clockwise triangles.
const char *const kSquareOff = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

// A 20 × 20 grid on the plane z = 0.3 x - 0.2 y + 1, whose unit normal is ±(-0.3, 0.2, 1) / |.|.
Cloud
tiltedPlane ()
{
  Cloud cloud;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
    {
      pcl::PointNormal p;
      p.x = 0.05f * i;
      p.y = 0.05f * j;
      p.z = 0.3f * p.x - 0.2f * p.y + 1.f;
      p.normal_x = p.normal_y = p.normal_z = p.curvature = 0.f;
      cloud.push_back (p);
    }
  return cloud;
}

const Eigen::Vector3f kTiltedNormal = Eigen::Vector3f (-0.3f, 0.2f, 1.f).normalized ();

TEST_F (SurfaceLoading, OffMeshIsSampled)
{
  const std::string off = pcl::isomatch::test::writeFile (path ("square.off"), kSquareOff);
  Cloud cloud;
  std::string error;
  SurfaceLoadingReport report;
  ASSERT_TRUE (loadSurface (off, options_, cloud, error, &report)) << error;
  ASSERT_EQ (cloud.size (), 500u);
  for (const auto &p : cloud)
  {
    EXPECT_EQ (p.z, 0.f);
    EXPECT_EQ (p.getNormalVector3fMap (), Eigen::Vector3f (0, 0, 1));
  }
  EXPECT_TRUE (report.from_mesh);
  EXPECT_EQ (report.mesh_vertices, 4u);
  EXPECT_EQ (report.mesh_faces, 2u);
  EXPECT_DOUBLE_EQ (report.mesh_area, 1.0);
  EXPECT_GT (report.sampling_seconds, 0.0);
  EXPECT_EQ (report.normals_seconds, 0.0);
}

TEST_F (SurfaceLoading, PlyWithFacesIsAMeshAndWithoutFacesACloud)
{
  const Cloud plane = tiltedPlane ();
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2 (pcl::PointCloud<pcl::PointXYZ> (), mesh.cloud);
  pcl::PointCloud<pcl::PointXYZ> corners;
  corners.push_back (pcl::PointXYZ (0, 0, 0));
  corners.push_back (pcl::PointXYZ (1, 0, 0));
  corners.push_back (pcl::PointXYZ (0, 1, 0));
  pcl::toPCLPointCloud2 (corners, mesh.cloud);
  pcl::Vertices face;
  face.vertices = {0, 1, 2};
  mesh.polygons.push_back (face);
  ASSERT_EQ (pcl::io::savePLYFileBinary (path ("mesh.ply"), mesh), 0);

  Cloud cloud;
  std::string error;
  SurfaceLoadingReport report;
  ASSERT_TRUE (loadSurface (path ("mesh.ply"), options_, cloud, error, &report)) << error;
  EXPECT_TRUE (report.from_mesh);
  EXPECT_EQ (report.mesh_faces, 1u);
  EXPECT_EQ (cloud.size (), 500u);

  Cloud oriented = plane;
  for (auto &p : oriented)
    p.getNormalVector3fMap () = kTiltedNormal;
  ASSERT_EQ (pcl::io::savePLYFileBinary (path ("cloud.ply"), oriented), 0);
  ASSERT_TRUE (loadSurface (path ("cloud.ply"), options_, cloud, error, &report)) << error;
  EXPECT_FALSE (report.from_mesh);
  EXPECT_EQ (report.mesh_faces, 0u);
  EXPECT_EQ (report.mesh_area, 0.0);
  ASSERT_EQ (cloud.size (), oriented.size ());
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    EXPECT_EQ (cloud[i].getVector3fMap (), oriented[i].getVector3fMap ());
    EXPECT_LT ((cloud[i].getNormalVector3fMap () - kTiltedNormal).norm (), 1e-6f);
  }
}

TEST_F (SurfaceLoading, CloudNormalsAreKeptAtUnitLength)
{
  Cloud cloud = tiltedPlane ();
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    cloud[i].getNormalVector3fMap () = 3.f * kTiltedNormal;
    cloud[i].curvature = 0.001f * i;
  }
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("normals.pcd"), cloud), 0);
  Cloud loaded;
  std::string error;
  SurfaceLoadingReport report;
  ASSERT_TRUE (loadSurface (path ("normals.pcd"), options_, loaded, error, &report)) << error;
  ASSERT_EQ (loaded.size (), cloud.size ());
  for (std::size_t i = 0; i < loaded.size (); ++i)
  {
    EXPECT_LT ((loaded[i].getNormalVector3fMap () - kTiltedNormal).norm (), 1e-6f);
    EXPECT_EQ (loaded[i].curvature, cloud[i].curvature);
  }
  EXPECT_FALSE (report.from_mesh);
  EXPECT_EQ (report.normals_seconds, 0.0);
}

TEST_F (SurfaceLoading, MissingNormalsAreEstimated)
{
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::copyPointCloud (tiltedPlane (), points);
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("plane.pcd"), points), 0);
  Cloud loaded;
  std::string error;
  SurfaceLoadingReport report;
  ASSERT_TRUE (loadSurface (path ("plane.pcd"), options_, loaded, error, &report)) << error;
  ASSERT_EQ (loaded.size (), points.size ());
  for (const auto &p : loaded)
  {
    EXPECT_NEAR (p.getNormalVector3fMap ().norm (), 1.f, 1e-5f);
    EXPECT_GT (std::abs (p.getNormalVector3fMap ().dot (kTiltedNormal)), 0.9999f);
  }
  EXPECT_FALSE (report.from_mesh);
  EXPECT_GT (report.normals_seconds, 0.0);
}

TEST_F (SurfaceLoading, DoubleCoordinatePlyCloudIsRead)
{
  const std::string ply = pcl::isomatch::test::writeFile (path ("double.ply"),
                                                          "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                                                          "property double y\nproperty double z\nproperty double nx\n"
                                                          "property double ny\nproperty double nz\nend_header\n"
                                                          "0 0 5 0 0 1\n1 0 5 0 0 1\n1 1 5 0 0 1\n0 1 5 0 0 1\n");
  Cloud loaded;
  std::string error;
  ASSERT_TRUE (loadSurface (ply, options_, loaded, error)) << error;
  ASSERT_EQ (loaded.size (), 4u);
  EXPECT_EQ (loaded[2].getVector3fMap (), Eigen::Vector3f (1, 1, 5));
  EXPECT_EQ (loaded[2].getNormalVector3fMap (), Eigen::Vector3f (0, 0, 1));
}

TEST_F (SurfaceLoading, NonFinitePointsAndBadNormalsAreRemoved)
{
  Cloud cloud = tiltedPlane ();
  for (auto &p : cloud)
    p.getNormalVector3fMap () = kTiltedNormal;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const float inf = std::numeric_limits<float>::infinity ();
  cloud[3].x = nan;
  cloud[10].y = inf;
  cloud[20].z = -inf;
  cloud[30].getNormalVector3fMap () = Eigen::Vector3f::Zero ();
  cloud[40].normal_y = nan;
  cloud.is_dense = false;
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("holes.pcd"), cloud), 0);

  Cloud loaded;
  std::string error;
  ASSERT_TRUE (loadSurface (path ("holes.pcd"), options_, loaded, error)) << error;
  EXPECT_EQ (loaded.size (), cloud.size () - 5);
  EXPECT_TRUE (loaded.is_dense);
  EXPECT_EQ (loaded.width, loaded.size ());
  for (const auto &p : loaded)
  {
    EXPECT_TRUE (p.getVector3fMap ().allFinite ());
    EXPECT_LT ((p.getNormalVector3fMap () - kTiltedNormal).norm (), 1e-6f);
  }
  // The survivors keep their order: point 4 of the file is now point 3.
  EXPECT_EQ (loaded[3].getVector3fMap (), cloud[4].getVector3fMap ());
}

TEST_F (SurfaceLoading, NothingValidLeftIsAnError)
{
  Cloud cloud = tiltedPlane ();
  for (auto &p : cloud)
    p.x = std::numeric_limits<float>::quiet_NaN ();
  cloud.is_dense = false;
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("all_nan.pcd"), cloud), 0);
  Cloud loaded;
  std::string error;
  EXPECT_FALSE (loadSurface (path ("all_nan.pcd"), options_, loaded, error));
  EXPECT_NE (error.find ("'" + path ("all_nan.pcd") + "'"), std::string::npos) << error;
  EXPECT_NE (error.find ("no point"), std::string::npos) << error;
}

TEST_F (SurfaceLoading, BadInputsGiveOneLineNamingTheFile)
{
  pcl::isomatch::test::writeFile (path ("square.off"), kSquareOff);
  pcl::isomatch::test::writeFile (path ("flat.off"), "OFF\n3 1 0\n0 0 0\n1 1 1\n2 2 2\n3 0 1 2\n");
  pcl::isomatch::test::writeFile (path ("garbage.pcd"), "this is not a cloud\n");
  pcl::isomatch::test::writeFile (path ("garbage.ply"), "this is not a cloud\n");
  pcl::isomatch::test::writeFile (path ("cloud.xyz"), "0 0 0\n");
  pcl::isomatch::test::writeFile (path ("empty_cloud.pcd"),
                                  "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                  "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n");
  pcl::isomatch::test::writeFile (path ("no_xyz.ply"),
                                  "ply\nformat ascii 1.0\nelement vertex 1\nproperty float intensity\n"
                                  "end_header\n0.5\n");
  struct Case
  {
    std::string file, expected;
    SurfaceLoadingOptions options;
  };
  SurfaceLoadingOptions no_samples, few_neighbours, negative_threads;
  no_samples.samples = 0;
  few_neighbours.normal_k = 2;
  negative_threads.threads = -1;
  const std::vector<Case> cases = {
      {"missing.pcd", "no such file", {}},          {"cloud.xyz", "unknown extension", {}},
      {"garbage.pcd", "not a readable PCD", {}},    {"garbage.ply", "not a PLY file", {}},
      {"empty_cloud.pcd", "no point", {}},          {"no_xyz.ply", "no numeric x, y, z", {}},
      {"flat.off", "total area is zero", {}},       {"square.off", "samples", no_samples},
      {"square.off", "neighbours", few_neighbours}, {"square.off", "thread", negative_threads},
  };
  for (const auto &c : cases)
  {
    Cloud loaded;
    std::string error;
    EXPECT_FALSE (loadSurface (path (c.file), c.options, loaded, error)) << c.file;
    EXPECT_NE (error.find ("'" + path (c.file) + "'"), std::string::npos) << c.file << ": " << error;
    EXPECT_NE (error.find (c.expected), std::string::npos) << c.file << ": " << error;
    EXPECT_EQ (error.find ('\n'), std::string::npos) << c.file << ": " << error;
  }
}
} // namespace
