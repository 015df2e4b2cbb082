// Bad input from the user's side, file → surface → signature → match: every case is either
// refused with one line naming the file, or handled by a documented fallback whose result this
// test pins down (never a silent wrong result). Cases the stage tests already cover are not
// repeated here: test_mesh_io.cpp (bad meshes), test_surface_loading.cpp (bad clouds),
// test_signature_io.cpp (bad signatures, atomic writes), test_gdm_histogram_signature.cpp
// (bad parameters).
#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/signature_source.h>
#include <pcl_isomatch/surface_loading.h>

#include "sampled_surfaces.h"
#include "temporary_folder.h"

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointNormal>;
using pcl::isomatch::test::writeFile;

class BadInput : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    folder_ = pcl::isomatch::test::temporaryFolder (std::string ("bad_input_") +
                                                    ::testing::UnitTest::GetInstance ()->current_test_info ()->name ());
    options_.surface.samples = 2000;
    options_.signature.reference_points = 16;
    options_.signature.threads = 1;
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

  std::string
  saveCloud (const std::string &name, const Cloud &cloud) const
  {
    EXPECT_EQ (pcl::io::savePCDFileBinary (path (name), cloud), 0);
    return path (name);
  }

  // The signature of a file through the apps' path, or an empty matrix and the error.
  pcl::isomatch::RowMajorMatrixXf
  signatureOf (const std::string &file, std::string &error) const
  {
    pcl::isomatch::RowMajorMatrixXf signature;
    pcl::isomatch::SignatureSourceReport report;
    error.clear ();
    if (!pcl::isomatch::obtainSignature (file, options_, signature, report, error))
      return {};
    return signature;
  }

  fs::path folder_;
  pcl::isomatch::SignatureOptions options_;
};

// One line that names the file and says \a expected.
void
expectRefusal (const std::string &error, const std::string &file, const std::string &expected)
{
  EXPECT_NE (error.find ("'" + file + "'"), std::string::npos) << error;
  EXPECT_NE (error.find (expected), std::string::npos) << error;
  EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
}

// Writes \a content to \a file; loadSurface must refuse it in one line saying \a expected.
std::string
expectSurfaceRefused (const fs::path &file, const std::string &content, const std::string &expected,
                      const pcl::isomatch::SurfaceLoadingOptions &options)
{
  const std::string written = writeFile (file, content);
  pcl::PointCloud<pcl::PointNormal> loaded;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::loadSurface (written, options, loaded, error)) << file;
  expectRefusal (error, written, expected);
  return written;
}

// Where the data of a .pcd starts: after the line "DATA ...".
std::uintmax_t
dataStart (const std::string &file)
{
  std::ifstream in (file, std::ios::binary);
  std::string line;
  while (std::getline (in, line))
    if (line.rfind ("DATA ", 0) == 0)
      return static_cast<std::uintmax_t> (in.tellg ());
  ADD_FAILURE () << file << " has no DATA line";
  return 0;
}

// The largest resident set the process has had, in megabytes.
double
peakMegabytes ()
{
  rusage usage{};
  getrusage (RUSAGE_SELF, &usage);
  return static_cast<double> (usage.ru_maxrss) / 1024.0;
}

TEST_F (BadInput, OnePointOrFewerPointsThanNIsOneLine)
{
  std::string error;
  const std::string one = saveCloud ("one.pcd", *sampled_surfaces::sampleSphere (1, 1));
  EXPECT_EQ (signatureOf (one, error).size (), 0);
  expectRefusal (error, one, "a single point");

  const std::string few = saveCloud ("few.pcd", *sampled_surfaces::sampleSphere (12, 1));
  EXPECT_EQ (signatureOf (few, error).size (), 0);
  expectRefusal (error, few, "fewer than the 16 reference points");
}

TEST_F (BadInput, NonFinitePointsAndBadNormalsAreDroppedWithoutChangingTheSignature)
{
  const Cloud::Ptr clean = sampled_surfaces::sampleSphere (1500, 3);
  Cloud dirty;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const float inf = std::numeric_limits<float>::infinity ();
  for (std::size_t i = 0; i < clean->size (); ++i)
  {
    dirty.push_back ((*clean)[i]);
    if (i % 10 != 0)
      continue;
    // Every tenth point is followed by one broken point of each kind.
    for (int kind = 0; kind < 5; ++kind)
    {
      pcl::PointNormal bad = (*clean)[i];
      switch (kind)
      {
      case 0: bad.x = nan; break;
      case 1: bad.z = -inf; break;
      case 2: bad.normal_y = nan; break;
      case 3: bad.getNormalVector3fMap ().setZero (); break;
      default: bad.normal_x = inf; break;
      }
      dirty.push_back (bad);
    }
  }
  dirty.is_dense = false;
  std::string error;
  const auto expected = signatureOf (saveCloud ("clean.pcd", *clean), error);
  ASSERT_EQ (expected.rows (), 16) << error;
  const auto signature = signatureOf (saveCloud ("dirty.pcd", dirty), error);
  ASSERT_EQ (signature.rows (), 16) << error;
  EXPECT_TRUE ((signature.array () == expected.array ()).all ());
}

TEST_F (BadInput, NormalsOfAnyLengthAreScaledToUnitLength)
{
  const Cloud::Ptr unit = sampled_surfaces::sampleSphere (1500, 4);
  Cloud scaled = *unit;
  for (std::size_t i = 0; i < scaled.size (); ++i)
    scaled[i].getNormalVector3fMap () *= std::ldexp (1.f, i % 2 == 0 ? -10 : 10); // exact
  std::string error;
  const auto expected = signatureOf (saveCloud ("unit.pcd", *unit), error);
  ASSERT_EQ (expected.rows (), 16) << error;
  const auto signature = signatureOf (saveCloud ("scaled.pcd", scaled), error);
  ASSERT_EQ (signature.rows (), 16) << error;
  EXPECT_TRUE ((signature.array () == expected.array ()).all ());
}

TEST_F (BadInput, CoincidentPointsOrUnmeasurableSizesAreRefused)
{
  Cloud identical = *sampled_surfaces::sampleSphere (500, 5);
  for (auto &p : identical)
    p.getVector3fMap () = Eigen::Vector3f (0.5f, -2.f, 7.f);
  std::string error;
  const std::string same = saveCloud ("identical.pcd", identical);
  EXPECT_EQ (signatureOf (same, error).size (), 0);
  expectRefusal (error, same, "all its 500 points coincide");

  for (const float scale : {1e-20f, 1e20f})
  {
    Cloud scaled = *sampled_surfaces::sampleSphere (500, 5);
    for (auto &p : scaled)
      p.getVector3fMap () *= scale;
    const std::string file = saveCloud ("scaled.pcd", scaled);
    EXPECT_EQ (signatureOf (file, error).size (), 0) << scale;
    expectRefusal (error, file, "rescale it");
  }
  // Far inside the range the signature does not depend on the scale (×2⁴⁰ is exact in floats).
  Cloud small = *sampled_surfaces::sampleSphere (1500, 5);
  const auto expected = signatureOf (saveCloud ("unit.pcd", small), error);
  for (auto &p : small)
    p.getVector3fMap () *= std::ldexp (1.f, -40);
  const auto signature = signatureOf (saveCloud ("small.pcd", small), error);
  ASSERT_EQ (signature.rows (), 16) << error;
  EXPECT_TRUE ((signature.array () == expected.array ()).all ());
}

// The documented fallback for a surface of several connected parts: the largest is used, with a
// PCL_WARN saying how many points were left out, and the result is that of the largest part alone.
TEST_F (BadInput, SeparatePartsUseTheLargestWithAWarning)
{
  const Cloud::Ptr large = sampled_surfaces::sampleSphere (1500, 6);
  Cloud::Ptr both (new Cloud (*large));
  const Cloud::Ptr small = sampled_surfaces::sampleSphere (700, 7);
  for (auto p : *small)
  {
    p.x += 5.f; // a second, smaller sphere far from the first
    both->push_back (p);
  }
  pcl::isomatch::SignatureParameters parameters = options_.signature;
  pcl::isomatch::SignatureResult alone, parts;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::computeSignature (large, parameters, alone, error)) << error;
  ::testing::internal::CaptureStderr ();
  ASSERT_TRUE (pcl::isomatch::computeSignature (both, parameters, parts, error)) << error;
  const std::string warnings = ::testing::internal::GetCapturedStderr ();
  EXPECT_NE (warnings.find ("connected components"), std::string::npos) << warnings;
  EXPECT_NE (warnings.find ("dropping 700 vertices"), std::string::npos) << warnings;
  EXPECT_EQ (parts.dropped_vertices, 700u);
  EXPECT_EQ (parts.reference_indices, alone.reference_indices);
  EXPECT_TRUE ((parts.signature.array () == alone.signature.array ()).all ());
}

TEST_F (BadInput, DegenerateFacesAndUnusedVerticesOfAMeshGetNoSamples)
{
  // One real triangle in z = 0; a zero-area sliver (collinear corners), a triangle with a repeated
  // corner, and a vertex far away that no face uses.
  const std::string mesh =
      writeFile (folder_ / "degenerate.off", "OFF\n7 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 0\n4 0 0\n100 100 100\n"
                                             "3 0 1 2\n3 3 4 5\n3 1 1 2\n");
  Cloud cloud;
  std::string error;
  pcl::isomatch::SurfaceLoadingOptions options;
  options.samples = 1000;
  ASSERT_TRUE (pcl::isomatch::loadSurface (mesh, options, cloud, error)) << error;
  ASSERT_EQ (cloud.size (), 1000u);
  for (const auto &p : cloud)
  {
    EXPECT_EQ (p.z, 0.f);
    EXPECT_GE (p.x, 0.f);
    EXPECT_GE (p.y, 0.f);
    EXPECT_LE (p.x + p.y, 1.f + 1e-6f);
    EXPECT_EQ (p.getNormalVector3fMap (), Eigen::Vector3f (0, 0, 1));
  }
}

TEST_F (BadInput, AFileOfAnotherFormatBehindTheExtensionIsNamed)
{
  const std::string ply_cloud = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string pcd_cloud = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\n"
                                "HEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string off_mesh = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string obj_mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::mt19937 generator (8);
  std::string noise (3000, '\0');
  for (auto &c : noise)
    c = static_cast<char> (generator ());
  struct Case
  {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"ply.pcd", ply_cloud, "not a readable PCD file"},
      {"pcd.ply", pcd_cloud, "not a PLY file"},
      {"off.obj", off_mesh, "no 'v' or 'f' lines"},
      {"obj.off", obj_mesh, "not an OFF file"},
      {"off.ply", off_mesh, "not a PLY file"},
      {"pcd.off", pcd_cloud, "not an OFF file"},
      {"noise.pcd", noise, "not a readable PCD file"},
      {"noise.ply", noise, "not a PLY file"},
      {"noise.obj", noise, "binary data"},
      {"noise.off", noise, "binary data"},
  };
  for (const auto &c : cases)
  {
    const std::string file = writeFile (folder_ / c.name, c.content);
    std::string error;
    EXPECT_EQ (signatureOf (file, error).size (), 0) << c.name;
    expectRefusal (error, file, c.expected);
  }
}

TEST_F (BadInput, EmptyFilesOfEveryFormatAreNamed)
{
  for (const char *name : {"empty.pcd", "empty.ply", "empty.obj", "empty.off"})
  {
    const std::string file = writeFile (folder_ / name, "");
    std::string error;
    EXPECT_EQ (signatureOf (file, error).size (), 0) << name;
    expectRefusal (error, file, "the file is empty");
    pcl::isomatch::RowMajorMatrixXf loaded;
    EXPECT_FALSE (pcl::isomatch::loadSignature (file, loaded, error)) << name;
    expectRefusal (error, file, "the file is empty");
  }
}

// Meshes and clouds cut short, in the other formats than PCD (below): the surface path names them.
TEST_F (BadInput, TruncatedMeshesAndPlyCloudsAreNamed)
{
  const std::string ply_cloud = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n0 0 0\n1 0 0\n";
  const std::string ply_mesh = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  struct Case
  {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"cloud_cut.ply", ply_cloud, "not a readable PLY file"},
      {"mesh_cut.ply", ply_mesh, "truncated"},
      {"mesh_cut.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "truncated"},
      {"face_cut.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2", "at least 3"},
  };
  for (const auto &c : cases)
  {
    const std::string file = writeFile (folder_ / c.name, c.content);
    std::string error;
    EXPECT_EQ (signatureOf (file, error).size (), 0) << c.name;
    expectRefusal (error, file, c.expected);
  }
}

TEST_F (BadInput, TruncatedOrCorruptPcdIsNamed)
{
  Cloud cloud = *sampled_surfaces::sampleSphere (400, 9);
  const std::string binary = path ("binary.pcd"), compressed = path ("compressed.pcd"), ascii = path ("ascii.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinary (binary, cloud), 0);
  ASSERT_EQ (pcl::io::savePCDFileBinaryCompressed (compressed, cloud), 0);
  ASSERT_EQ (pcl::io::savePCDFileASCII (ascii, cloud), 0);
  // PCL pads binary files to whole pages, so a cut is placed after the header.
  const auto cut = [this] (const std::string &from, const std::string &name, std::uintmax_t keep) {
    fs::copy_file (from, path (name));
    fs::resize_file (path (name), keep);
    return path (name);
  };
  std::vector<std::string> broken = {
      cut (binary, "binary_cut.pcd", dataStart (binary) + 400 * sizeof (pcl::PointNormal) / 4),
      cut (binary, "header_only.pcd", dataStart (binary) - 30),
      cut (compressed, "compressed_cut.pcd", dataStart (compressed) + 500),
      cut (ascii, "ascii_cut.pcd", fs::file_size (ascii) / 2),
  };
  // Garbled compressed data, past the two sizes that follow the header.
  std::string bytes;
  {
    std::ifstream in (compressed, std::ios::binary);
    bytes.assign (std::istreambuf_iterator<char> (in), std::istreambuf_iterator<char> ());
  }
  const std::size_t data = bytes.find ("DATA binary_compressed\n") + 23;
  for (std::size_t i = data + 8; i < bytes.size (); i += 3)
    bytes[i] = static_cast<char> (bytes[i] ^ 0x5a);
  broken.push_back (writeFile (folder_ / "compressed_garbled.pcd", bytes));
  for (const auto &file : broken)
  {
    pcl::PointCloud<pcl::PointNormal> loaded;
    std::string error;
    EXPECT_FALSE (pcl::isomatch::loadSurface (file, options_.surface, loaded, error)) << file;
    expectRefusal (error, file, "not a readable PCD file");
  }
}

// PCL allocates what a header declares before it reads any data; such files are refused first.
TEST_F (BadInput, HeadersDeclaringMoreThanTheFileHoldsAreRefusedBeforeAllocating)
{
  const std::string pcd_header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  struct Case
  {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"binary.pcd", pcd_header + "WIDTH 300000000\nHEIGHT 1\nPOINTS 300000000\nDATA binary\n0000",
       "announces 300000000 points"},
      {"ascii.pcd", pcd_header + "WIDTH 300000000\nHEIGHT 1\nPOINTS 300000000\nDATA ascii\n0 0 0\n",
       "announces 300000000 points"},
      {"compressed.pcd", pcd_header + "WIDTH 300000000\nHEIGHT 1\nPOINTS 300000000\nDATA binary_compressed\n00000000",
       "truncated or corrupt"},
      {"count.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 300000000\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA "
       "binary\n0000",
       "announces"},
      {"negative.pcd", pcd_header + "WIDTH -1\nHEIGHT 1\nPOINTS -1\nDATA binary\n0000", "not one non-negative number"},
      {"compressed_sizes.pcd",
       pcd_header + "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary_compressed\n" +
           std::string ("\x08\0\0\0\xff\xff\xff\xff", 8) + std::string (8, '\0'),
       "compressed data is truncated or corrupt"},
      // 2³² × 2³² points would wrap around to 0 in 64 bits.
      {"wrapping.pcd", pcd_header + "WIDTH 4294967296\nHEIGHT 4294967296\nPOINTS 3\nDATA binary\n0000", "is not WIDTH"},
      {"wrapping.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 4611686018427387904\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n0000",
       "more than the file's"},
      {"wide.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty double x\nproperty double y\n"
       "property double z\nproperty double nx\nproperty double ny\nproperty double nz\nend_header\n" +
           std::string (200, '\0'),
       "at least 4800 bytes"},
  };
  const double before = peakMegabytes ();
  for (const auto &c : cases)
    EXPECT_FALSE (pcl::isomatch::isSignatureFile (
        expectSurfaceRefused (folder_ / c.name, c.content, c.expected, options_.surface)))
        << c.name;
  // 300 million points of 12 bytes would take 3.6 GB.
  EXPECT_LT (peakMegabytes () - before, 200.0);
}

// PCL 1.13 reads keywords by prefix, splits a line two ways that disagree on unusual blanks,
// reads on after DATA and copies by TYPE whatever SIZE says: fuzzing found crashes and heap
// corruption through each. Only the header form PCL writes is passed on to it.
TEST_F (BadInput, PcdHeadersPclWouldMisreadAreRefused)
{
  const std::string fields = "VERSION 0.7\nFIELDS x y z\n";
  const std::string sizes = "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const std::string points = "WIDTH 1\nHEIGHT 1\nPOINTS 1\n";
  const std::string one_point = "0 0 0\n";
  struct Case
  {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"repeated.pcd", fields + sizes + "FIELDS x\n" + points + "DATA ascii\n" + one_point, "repeated or out of order"},
      {"order.pcd", "FIELDS x y z\nVERSION 0.7\n" + sizes + points + "DATA ascii\n" + one_point,
       "repeated or out of order"},
      {"no_type.pcd", fields + "SIZE 4 4 4\nCOUNT 1 1 1\n" + points + "DATA ascii\n" + one_point, "no TYPE line"},
      {"prefix.pcd", fields + sizes + "WIDTHS 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n" + one_point, "'WIDTHS'"},
      {"vertical_tab.pcd", "VERSION 0.7\nFIELDS x y\vz\n" + sizes + points + "DATA ascii\n" + one_point,
       "control or non-ASCII character"},
      {"blank.pcd", fields + sizes + "  \n" + points + "DATA ascii\n" + one_point, "blank space only"},
      {"type.pcd", fields + "SIZE 4 4 3\nTYPE F F F\nCOUNT 1 1 1\n" + points + "DATA ascii\n" + one_point,
       "TYPE F with SIZE 3"},
      {"letter.pcd", fields + "SIZE 4 4 4\nTYPE F F Q\nCOUNT 1 1 1\n" + points + "DATA ascii\n" + one_point, "TYPE Q"},
      {"zero_count.pcd", fields + "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\n" + points + "DATA ascii\n" + one_point,
       "one positive number per field"},
      {"points.pcd", fields + sizes + "WIDTH 2\nHEIGHT 1\nPOINTS 0\nDATA binary\n" + std::string (24, '\0'),
       "is not WIDTH"},
      {"viewpoint.pcd", fields + sizes + "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0\nPOINTS 1\nDATA ascii\n" + one_point,
       "VIEWPOINT"},
      {"format.pcd", fields + sizes + points + "DATA binary extra\n" + std::string (12, '\0'), "one format"},
      {"header_in_data.pcd", fields + sizes + points + "DATA binary\nPOINTS 99\n" + std::string (12, '\0'),
       "another header line"},
      // The uncompressed size must be what the points take: PCL copies that many bytes.
      {"unpacked.pcd",
       fields + sizes + points + "DATA binary_compressed\n" + std::string ("\x04\0\0\0\0\0\0\0", 8) +
           std::string (4, '\0'),
       "compressed data is truncated or corrupt"},
  };
  for (const auto &c : cases)
    expectSurfaceRefused (folder_ / c.name, c.content, c.expected, options_.surface);
  // Points in the form PCL writes, with a comment, Windows line ends and a viewpoint, are read.
  const std::string good = writeFile (
      folder_ / "good.pcd", "# .PCD v0.7\r\nVERSION 0.7\r\nFIELDS x y z normal_x normal_y normal_z\r\n"
                            "SIZE 4 4 4 4 4 4\r\nTYPE F F F F F F\r\nCOUNT 1 1 1 1 1 1\r\nWIDTH 2\r\nHEIGHT 1\r\n"
                            "VIEWPOINT 0 0 0 1 0 0 0\r\nPOINTS 2\r\nDATA ascii\r\n0 0 0 0 0 1\r\n1 0 0 0 0 1\r\n");
  pcl::PointCloud<pcl::PointNormal> loaded;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::loadSurface (good, options_.surface, loaded, error)) << error;
  EXPECT_EQ (loaded.size (), 2u);
}

TEST_F (BadInput, SignatureFilesThatAreNotSignaturesAreNamed)
{
  pcl::isomatch::RowMajorMatrixXf good (4, 3);
  good << 0.5f, 0.5f, 0.f, 0.f, 1.f, 0.f, 0.25f, 0.25f, 0.5f, 1.f, 0.f, 0.f;
  std::string error;
  const std::string saved = path ("good.pcd");
  ASSERT_TRUE (pcl::isomatch::saveSignature (saved, good, error)) << error;
  const std::string header =
      "VERSION 0.7\nFIELDS gdm_histogram\nSIZE 4\nTYPE F\nCOUNT 3\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  fs::copy_file (saved, path ("cut.pcd"));
  fs::resize_file (path ("cut.pcd"), dataStart (saved) + 20); // 4 rows of 12 bytes are announced
  struct Case
  {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"nan.pcd", header + "0.5 nan 0\n1 0 0\n", "NaN"},
      {"negative.pcd", header + "0.5 -0.5 0\n1 0 0\n", "negative"},
      {"huge.pcd", header + "0.5 7e20 0\n1 0 0\n", "above 1"},
      {"empty.pcd",
       "VERSION 0.7\nFIELDS gdm_histogram\nSIZE 4\nTYPE F\nCOUNT 3\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n",
       "no histograms"},
      {"integers.pcd",
       "VERSION 0.7\nFIELDS gdm_histogram\nSIZE 4\nTYPE I\nCOUNT 3\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 0 0\n",
       "not a signature"},
      {"mesh.pcd", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "not a readable .pcd"},
      // A SIZE of 3 bytes for a float histogram: its bins would be read past each point.
      {"small_size.pcd",
       "VERSION 0.7\nFIELDS gdm_histogram\nSIZE 3\nTYPE F\nCOUNT 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0.5\n1\n",
       "TYPE F with SIZE 3"},
      {"cut.pcd", "", "not a readable .pcd"},
  };
  for (const auto &c : cases)
  {
    const std::string file = c.content.empty () ? path (c.name) : writeFile (folder_ / c.name, c.content);
    pcl::isomatch::RowMajorMatrixXf loaded;
    EXPECT_FALSE (pcl::isomatch::loadSignature (file, loaded, error)) << c.name;
    expectRefusal (error, file, c.expected);
    EXPECT_EQ (loaded.size (), 0) << c.name;
  }
  // A damaged signature is still recognised as a signature, and reported as one.
  EXPECT_TRUE (pcl::isomatch::isSignatureFile (path ("cut.pcd")));
  EXPECT_EQ (signatureOf (path ("cut.pcd"), error).size (), 0);
  expectRefusal (error, path ("cut.pcd"), "cannot read signature");
}

TEST_F (BadInput, PathsThatAreNoRegularFilesAreNamed)
{
  const std::string fifo = path ("pipe.pcd");
  ASSERT_EQ (::mkfifo (fifo.c_str (), 0600), 0);
  const std::string plain = writeFile (folder_ / "plain.txt", "x");
  fs::create_directory (folder_ / "folder.ply");
  struct Case
  {
    std::string file, expected;
  };
  const std::vector<Case> cases = {
      {fifo, "not a regular file"},
      {plain + "/inside.pcd", "no such file"},
      {path ("folder.ply"), "it is a directory"},
      {path ("missing.off"), "no such file"},
      {"", "no such file"},
  };
  for (const auto &c : cases)
  {
    std::string error;
    EXPECT_EQ (signatureOf (c.file, error).size (), 0) << c.file;
    expectRefusal (error, c.file, c.expected);
    pcl::isomatch::RowMajorMatrixXf loaded;
    EXPECT_FALSE (pcl::isomatch::loadSignature (c.file, loaded, error)) << c.file;
    expectRefusal (error, c.file, c.expected);
  }
}

TEST_F (BadInput, OutputsIntoReadOnlyPlacesFailAndLeaveNoFile)
{
  pcl::isomatch::RowMajorMatrixXf signature = pcl::isomatch::RowMajorMatrixXf::Constant (2, 2, 0.5f);
  std::string error;
  // Where nobody may create files: procfs refuses even root.
  const std::string in_proc = "/proc/self/signature.pcd";
  EXPECT_FALSE (pcl::isomatch::saveSignature (in_proc, signature, error));
  EXPECT_NE (error.find ("'" + in_proc + "'"), std::string::npos) << error;
  EXPECT_FALSE (fs::exists (in_proc));

  if (::geteuid () == 0)
    GTEST_SKIP () << "root writes into every folder, so permissions cannot make one read-only";
  const fs::path locked = folder_ / "locked";
  fs::create_directory (locked);
  fs::permissions (locked, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string target = (locked / "signature.pcd").string ();
  EXPECT_FALSE (pcl::isomatch::saveSignature (target, signature, error));
  EXPECT_NE (error.find ("not writable"), std::string::npos) << error;
  EXPECT_TRUE (fs::is_empty (locked));
  fs::permissions (locked, fs::perms::owner_all);
}
} // namespace
