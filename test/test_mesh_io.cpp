#include <pcl_isomatch/mesh_io.h>

#include "temporary_folder.h"

#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using pcl::isomatch::loadMesh;
using pcl::isomatch::saveCloud;
using pcl::isomatch::test::writeFile;

using Triangles = std::vector<std::vector<int>>;

class MeshIO : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    folder_ = pcl::isomatch::test::temporaryFolder (std::string ("mesh_io_") +
                                                    ::testing::UnitTest::GetInstance ()->current_test_info ()->name ());
  }

  void
  TearDown () override
  {
    std::filesystem::remove_all (folder_);
  }

  std::string
  file (const std::string &name, const std::string &content)
  {
    return writeFile (folder_ / name, content);
  }

  fs::path folder_;
};

Triangles
trianglesOf (const pcl::PolygonMesh &mesh)
{
  Triangles triangles;
  for (const auto &polygon : mesh.polygons)
    triangles.emplace_back (polygon.vertices.begin (), polygon.vertices.end ());
  return triangles;
}

pcl::PointCloud<pcl::PointXYZ>
verticesOf (const pcl::PolygonMesh &mesh)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  return vertices;
}

void
expectVertex (const pcl::PointXYZ &p, float x, float y, float z)
{
  EXPECT_FLOAT_EQ (p.x, x);
  EXPECT_FLOAT_EQ (p.y, y);
  EXPECT_FLOAT_EQ (p.z, z);
}

// A unit square as a quad (0 1 2 3) and a triangle (0 1 4) below it.
const char *const kSquareOff = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 -1 0\n4 0 1 2 3\n3 0 1 4\n";
const Triangles kSquareTriangles = {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}};

TEST_F (MeshIO, OffQuadIsSplitIntoAFan)
{
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE (loadMesh (file ("square.off", kSquareOff), mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), kSquareTriangles);
  const auto vertices = verticesOf (mesh);
  ASSERT_EQ (vertices.size (), 5u);
  expectVertex (vertices[2], 1.f, 1.f, 0.f);
  expectVertex (vertices[4], 0.5f, -1.f, 0.f);
}

TEST_F (MeshIO, OffVariantsReadAlike)
{
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"counts_on_keyword_line.off", "OFF 5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 -1 0\n4 0 1 2 3\n3 0 1 4\n"},
      {"counts_glued.off", "OFF5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 -1 0\n4 0 1 2 3\n3 0 1 4\n"},
      {"comments.off", "# made by hand\nOFF # keyword\n\n5 2 0\n# vertices\n0 0 0\n1 0 0 # second\n1 1 0\n"
                       "0 1 0\n\n0.5 -1 0\n# faces\n4 0 1 2 3\n3 0 1 4\n"},
      {"crlf.off", "OFF\r\n5 2 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n0.5 -1 0\r\n4 0 1 2 3\r\n3 0 1 4\r\n"},
      {"colours.off", "COFF\n5 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
                      "0 1 0 9 9 9 255\n0.5 -1 0 1 1 1 255\n4 0 1 2 3 0.5 0.5 0.5\n3 0 1 4 1 0 0\n"},
      {"normals.off", "NOFF\n5 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n0.5 -1 0 0 0 1\n"
                      "4 0 1 2 3\n3 0 1 4\n"},
      {"tabs_and_signs.off", "OFF\n5\t2\t0\n+0 0.0 0e0\n1. 0 0\n1\t1\t0\n0 1 0\n.5 -1 0\n4  0 1  2 3\n3 0 1 4"},
      {"UPPER_CASE.OFF", kSquareOff},
  };
  for (const auto &variant : variants)
  {
    pcl::PolygonMesh mesh;
    std::string error;
    ASSERT_TRUE (loadMesh (file (variant.first, variant.second), mesh, error)) << variant.first << ": " << error;
    EXPECT_EQ (trianglesOf (mesh), kSquareTriangles) << variant.first;
    const auto vertices = verticesOf (mesh);
    ASSERT_EQ (vertices.size (), 5u) << variant.first;
    expectVertex (vertices[1], 1.f, 0.f, 0.f);
    expectVertex (vertices[4], 0.5f, -1.f, 0.f);
  }
}

TEST_F (MeshIO, AsciiPlyQuadIsSplitIntoAFan)
{
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                          "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 -1 0\n4 0 1 2 3\n3 0 1 4\n";
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE (loadMesh (file ("square.ply", ply), mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), kSquareTriangles);
  expectVertex (verticesOf (mesh)[4], 0.5f, -1.f, 0.f);
}

TEST_F (MeshIO, BinaryPlyWrittenByPclReadsBack)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (int i = 0; i < 6; ++i)
    vertices.push_back (pcl::PointXYZ (0.25f * i, std::sin (0.5f * i), -1.5f + i));
  pcl::PolygonMesh written;
  pcl::toPCLPointCloud2 (vertices, written.cloud);
  for (const auto &t : Triangles{{0, 1, 2}, {2, 3, 4}, {5, 4, 3}, {0, 2, 5}})
  {
    pcl::Vertices face;
    face.vertices.assign (t.begin (), t.end ());
    written.polygons.push_back (face);
  }
  const std::string path = (folder_ / "binary.PLY").string ();
  ASSERT_EQ (pcl::io::savePLYFileBinary (path, written), 0);

  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE (loadMesh (path, mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), trianglesOf (written));
  const auto read = verticesOf (mesh);
  ASSERT_EQ (read.size (), vertices.size ());
  for (std::size_t i = 0; i < read.size (); ++i)
    expectVertex (read[i], vertices[i].x, vertices[i].y, vertices[i].z);
}

TEST_F (MeshIO, PlyWithDoubleCoordinatesIsAccepted)
{
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                          "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_TRUE (loadMesh (file ("double.ply", ply), mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), (Triangles{{0, 1, 2}}));
}

// PCL 1.13's OBJReader corrupts memory on this file (more vn than v, tab-separated v lines).
TEST_F (MeshIO, ObjFacesWithSlashesNegativeIndicesAndManyNormals)
{
  const std::string obj = "# square\nmtllib square.mtl\no square\nv 0 0 0\nv\t1 0 0\nv 1 1 0 1.0\n"
                          "v 0 1 0\nv 0.5 -1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                          "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\ng face\nusemtl red\ns off\n"
                          "f 1/1/1 2/2/2 3/3/3 4//4\nf -5 -4 -1\nl 1 2\n";
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE (loadMesh (file ("square.obj", obj), mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), kSquareTriangles);
  const auto vertices = verticesOf (mesh);
  ASSERT_EQ (vertices.size (), 5u);
  expectVertex (vertices[1], 1.f, 0.f, 0.f);
  expectVertex (vertices[4], 0.5f, -1.f, 0.f);
}

TEST_F (MeshIO, ZeroAreaFacesAndUnusedVerticesAreKept)
{
  // Face 1 is a sliver (collinear vertices); vertex 4 is used by no face.
  const std::string off = "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n7 7 7\n3 0 1 2\n3 0 1 3\n";
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE (loadMesh (file ("sliver.off", off), mesh, error)) << error;
  EXPECT_EQ (trianglesOf (mesh), (Triangles{{0, 1, 2}, {0, 1, 3}}));
  EXPECT_EQ (verticesOf (mesh).size (), 5u);
}

struct BadFile
{
  std::string name, content, expected;
};

TEST_F (MeshIO, EveryBadFileGivesOneLineNamingIt)
{
  const std::string ply_header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::vector<BadFile> cases = {
      {"empty.off", "", "empty"},
      {"empty.ply", "", "empty"},
      {"empty.obj", "", "empty"},
      {"only_comments.off", "# nothing\n\n", "only comments"},
      {"wrong_content.off", "solid cube\nfacet normal 0 0 1\n", "not an OFF file"},
      {"wrong_content.ply", "solid cube\nfacet normal 0 0 1\n", "not a PLY file"},
      {"wrong_content.obj", "solid cube\nfacet normal 0 0 1\n", "not an OBJ mesh"},
      {"binary.obj", std::string ("v 0 0 0\n\0\1\2", 11), "binary data"},
      {"homogeneous.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", "not supported"},
      {"binary_off.off", "OFF BINARY\n", "binary OFF"},
      {"bad_counts.off", "OFF\nthree one zero\n", "counts"},
      {"huge_counts.off", "OFF\n1000000000 1 0\n0 0 0\n", "truncated or corrupt"},
      {"huge_counts.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
       "property float x\nproperty float y\nproperty float z\nelement face 1\n"
       "property list uchar int vertex_indices\nend_header\n0000",
       "truncated or corrupt"},
      {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "never ends"},
      {"truncated_vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "truncated"},
      {"truncated_faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "truncated"},
      {"truncated_face_line.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "lists fewer"},
      {"bad_vertex.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "three numbers"},
      {"bad_vertex.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "three numbers"},
      {"bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n", "not a vertex reference"},
      {"no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
      {"no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"},
      {"no_faces.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
       "no faces"},
      {"two_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3"},
      {"two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "at least 3"},
      {"out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "numbered 0 to 2"},
      {"out_of_range.ply", ply_header + "3 0 1 3\n", "numbered 0 to 2"},
      {"out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "defined before it"},
      {"negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", "vertex -1"},
      {"negative.ply", ply_header + "3 0 1 -1\n", "vertex -1"},
      {"negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "defined before it"},
      {"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "counts vertices from 1"},
      {"nan_vertex.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "NaN or infinite"},
      {"mesh.stl", "solid cube\n", "unknown extension"},
  };
  for (const auto &bad : cases)
  {
    const std::string path = file (bad.name, bad.content);
    pcl::PolygonMesh mesh;
    std::string error;
    EXPECT_FALSE (loadMesh (path, mesh, error)) << bad.name;
    EXPECT_NE (error.find ("'" + path + "'"), std::string::npos) << bad.name << ": " << error;
    EXPECT_NE (error.find (bad.expected), std::string::npos) << bad.name << ": " << error;
    EXPECT_EQ (error.find ('\n'), std::string::npos) << bad.name << ": " << error;
    EXPECT_TRUE (mesh.polygons.empty ()) << bad.name;
  }
}

TEST_F (MeshIO, TruncatedBinaryPlyIsRejected)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (int i = 0; i < 100; ++i)
    vertices.push_back (pcl::PointXYZ (i, i * i, 1));
  pcl::PolygonMesh written;
  pcl::toPCLPointCloud2 (vertices, written.cloud);
  for (int i = 0; i + 2 < 100; ++i)
  {
    pcl::Vertices face;
    face.vertices = {i, i + 1, i + 2};
    written.polygons.push_back (face);
  }
  const fs::path whole = folder_ / "whole.ply";
  ASSERT_EQ (pcl::io::savePLYFileBinary (whole.string (), written), 0);
  const fs::path cut = folder_ / "cut.ply";
  fs::copy_file (whole, cut);
  fs::resize_file (cut, fs::file_size (whole) - 200);

  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_FALSE (loadMesh (cut.string (), mesh, error));
  EXPECT_NE (error.find ("'" + cut.string () + "'"), std::string::npos) << error;
  EXPECT_NE (error.find ("truncated"), std::string::npos) << error;
}

TEST_F (MeshIO, MissingFileAndDirectoryAreNamed)
{
  pcl::PolygonMesh mesh;
  std::string error;
  const std::string missing = (folder_ / "missing.off").string ();
  EXPECT_FALSE (loadMesh (missing, mesh, error));
  EXPECT_NE (error.find ("'" + missing + "'"), std::string::npos) << error;
  EXPECT_NE (error.find ("no such file"), std::string::npos) << error;

  const fs::path directory = folder_ / "folder.off";
  fs::create_directory (directory);
  error.clear ();
  EXPECT_FALSE (loadMesh (directory.string (), mesh, error));
  EXPECT_NE (error.find ("'" + directory.string () + "'"), std::string::npos) << error;
  EXPECT_NE (error.find ("directory"), std::string::npos) << error;
}

TEST_F (MeshIO, UnreadableFileIsNamed)
{
  if (::geteuid () == 0)
    GTEST_SKIP () << "root reads every file, so permissions cannot make one unreadable";
  const std::string path = file ("locked.off", kSquareOff);
  fs::permissions (path, fs::perms::none);
  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_FALSE (loadMesh (path, mesh, error));
  EXPECT_NE (error.find ("'" + path + "'"), std::string::npos) << error;
  EXPECT_NE (error.find ("permissions"), std::string::npos) << error;
  fs::permissions (path, fs::perms::owner_all);
}

TEST_F (MeshIO, ConsoleVerbosityIsRestored)
{
  pcl::console::setVerbosityLevel (pcl::console::L_DEBUG);
  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_FALSE (loadMesh (file ("garbage.ply", "ply\nformat nonsense\n"), mesh, error));
  EXPECT_EQ (pcl::console::getVerbosityLevel (), pcl::console::L_DEBUG);
  EXPECT_TRUE (loadMesh (file ("square.off", kSquareOff), mesh, error)) << error;
  EXPECT_EQ (pcl::console::getVerbosityLevel (), pcl::console::L_DEBUG);
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}

pcl::PointCloud<pcl::PointNormal>
someSurfels ()
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  for (int i = 0; i < 50; ++i)
  {
    pcl::PointNormal p;
    p.x = 0.1f * i;
    p.y = std::cos (0.3f * i);
    p.z = -2.f + i;
    p.normal_x = 0.6f;
    p.normal_y = 0.f;
    p.normal_z = -0.8f;
    p.curvature = 0.01f * i;
    cloud.push_back (p);
  }
  return cloud;
}

void
expectSameSurfels (const pcl::PointCloud<pcl::PointNormal> &a, const pcl::PointCloud<pcl::PointNormal> &b)
{
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); ++i)
  {
    EXPECT_EQ (a[i].getVector3fMap (), b[i].getVector3fMap ()) << i;
    EXPECT_EQ (a[i].getNormalVector3fMap (), b[i].getNormalVector3fMap ()) << i;
    EXPECT_EQ (a[i].curvature, b[i].curvature) << i;
  }
}

TEST_F (MeshIO, SavedCloudsReadBackWithPcl)
{
  const auto cloud = someSurfels ();
  std::string error;
  const std::string pcd = (folder_ / "surfels.pcd").string ();
  ASSERT_TRUE (saveCloud (pcd, cloud, error)) << error;
  pcl::PointCloud<pcl::PointNormal> read;
  ASSERT_EQ (pcl::io::loadPCDFile (pcd, read), 0);
  expectSameSurfels (cloud, read);

  const std::string ply = (folder_ / "surfels.PLY").string ();
  ASSERT_TRUE (saveCloud (ply, cloud, error)) << error;
  read.clear ();
  ASSERT_EQ (pcl::io::loadPLYFile (ply, read), 0);
  expectSameSurfels (cloud, read);
}

TEST_F (MeshIO, SaveRefusesBadDestinationsAndLeavesNoFile)
{
  const auto cloud = someSurfels ();
  std::string error;
  const std::string unknown = (folder_ / "surfels.xyz").string ();
  EXPECT_FALSE (saveCloud (unknown, cloud, error));
  EXPECT_NE (error.find ("'" + unknown + "'"), std::string::npos) << error;
  EXPECT_FALSE (fs::exists (unknown));

  const std::string empty = (folder_ / "empty.pcd").string ();
  error.clear ();
  EXPECT_FALSE (saveCloud (empty, pcl::PointCloud<pcl::PointNormal> (), error));
  EXPECT_NE (error.find ("empty"), std::string::npos) << error;
  EXPECT_FALSE (fs::exists (empty));

  const std::string no_folder = (folder_ / "no" / "such" / "folder.pcd").string ();
  error.clear ();
  EXPECT_FALSE (saveCloud (no_folder, cloud, error));
  EXPECT_NE (error.find ("'" + no_folder + "'"), std::string::npos) << error;
  EXPECT_TRUE (fs::is_empty (folder_));
}
} // namespace
