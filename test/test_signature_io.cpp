#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/signature_matrix.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
fs::path
scratchFolder (const std::string &name)
{
  const char *root = std::getenv ("PCL_ISOMATCH_TEST_TMP");
  const fs::path folder = fs::path (root ? root : fs::temp_directory_path ().string ()) / ("signature_io_" + name);
  fs::remove_all (folder);
  fs::create_directories (folder);
  return folder;
}

pcl::isomatch::RowMajorMatrixXf
exampleSignature (int rows, int bins)
{
  pcl::isomatch::RowMajorMatrixXf signature (rows, bins);
  for (int i = 0; i < rows; ++i)
    for (int b = 0; b < bins; ++b)
      signature (i, b) = static_cast<float> ((i * 31 + b * 7) % 13) / 13.f;
  return signature;
}

std::size_t
filesIn (const fs::path &folder)
{
  return static_cast<std::size_t> (std::distance (fs::directory_iterator (folder), fs::directory_iterator ()));
}
} // namespace

TEST (SignatureIO, RoundTripKeepsEveryBit)
{
  const fs::path folder = scratchFolder ("round_trip");
  for (int bins : {3, 16, 64})
  {
    const auto signature = exampleSignature (40, bins);
    const std::string path = (folder / ("s" + std::to_string (bins) + ".pcd")).string ();
    std::string error;
    ASSERT_TRUE (pcl::isomatch::saveSignature (path, signature, error)) << error;
    pcl::isomatch::RowMajorMatrixXf loaded;
    ASSERT_TRUE (pcl::isomatch::loadSignature (path, loaded, error)) << error;
    ASSERT_EQ (loaded.rows (), 40);
    ASSERT_EQ (loaded.cols (), bins);
    EXPECT_TRUE ((loaded.array () == signature.array ()).all ());
  }
  EXPECT_EQ (filesIn (folder), 3u) << "no temporary file may be left behind";
}

// The retrieval caches every method's descriptor in a signature file; not every descriptor is a
// histogram (fps_area carries a surface area), so loadDescriptor takes any finite value.
TEST (SignatureIO, DescriptorsHoldAnyFiniteValueSignaturesOnlyBins)
{
  const fs::path folder = scratchFolder ("descriptor");
  auto descriptor = exampleSignature (5, 4);
  descriptor (4, 0) = 19643.5f;
  const std::string path = (folder / "descriptor.pcd").string ();
  std::string error;
  ASSERT_TRUE (pcl::isomatch::saveSignature (path, descriptor, error)) << error;
  pcl::isomatch::RowMajorMatrixXf loaded;
  ASSERT_TRUE (pcl::isomatch::loadDescriptor (path, loaded, error)) << error;
  EXPECT_TRUE ((loaded.array () == descriptor.array ()).all ());
  EXPECT_FALSE (pcl::isomatch::loadSignature (path, loaded, error));
  EXPECT_NE (error.find ("above 1"), std::string::npos) << error;

  descriptor (0, 0) = std::numeric_limits<float>::infinity ();
  ASSERT_TRUE (pcl::isomatch::saveSignature (path, descriptor, error)) << error;
  EXPECT_FALSE (pcl::isomatch::loadDescriptor (path, loaded, error));
  EXPECT_NE (error.find ("NaN or infinite"), std::string::npos) << error;
}

TEST (SignatureIO, TypedCloudReadsTheSameFile)
{
  const fs::path folder = scratchFolder ("typed");
  const auto signature = exampleSignature (10, 16);
  const std::string path = (folder / "s.pcd").string ();
  std::string error;
  ASSERT_TRUE (pcl::isomatch::saveSignature (path, signature, error));
  pcl::PointCloud<pcl::isomatch::GDMHistogram<16>> cloud;
  ASSERT_EQ (pcl::io::loadPCDFile (path, cloud), 0);
  ASSERT_EQ (cloud.size (), 10u);
  EXPECT_TRUE ((pcl::isomatch::toSignatureMatrix (cloud).array () == signature.array ()).all ());
  pcl::PointCloud<pcl::isomatch::GDMHistogram<8>> wrong_size;
  EXPECT_FALSE (pcl::isomatch::fromSignatureMatrix (signature, wrong_size));
}

TEST (SignatureIO, NotASignatureIsAClearError)
{
  const fs::path folder = scratchFolder ("errors");
  std::string error;
  pcl::isomatch::RowMajorMatrixXf loaded;

  EXPECT_FALSE (pcl::isomatch::loadSignature ((folder / "missing.pcd").string (), loaded, error));
  EXPECT_NE (error.find ("missing.pcd"), std::string::npos) << error;

  pcl::PointCloud<pcl::PointXYZ> xyz;
  xyz.push_back (pcl::PointXYZ (1, 2, 3));
  const std::string xyz_path = (folder / "xyz.pcd").string ();
  pcl::io::savePCDFileASCII (xyz_path, xyz);
  EXPECT_FALSE (pcl::isomatch::loadSignature (xyz_path, loaded, error));
  EXPECT_NE (error.find ("not a signature"), std::string::npos) << error;

  const std::string garbage_path = (folder / "garbage.pcd").string ();
  std::ofstream (garbage_path) << "this is no point cloud\n";
  EXPECT_FALSE (pcl::isomatch::loadSignature (garbage_path, loaded, error));
  EXPECT_NE (error.find ("garbage.pcd"), std::string::npos) << error;

  EXPECT_FALSE (pcl::isomatch::loadSignature (folder.string (), loaded, error));
  EXPECT_EQ (loaded.size (), 0);
}

TEST (AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary)
{
  const fs::path folder = scratchFolder ("atomic");
  const std::string path = (folder / "out.txt").string ();
  std::string error;
  ASSERT_TRUE (pcl::isomatch::writeFileAtomically (
      path,
      [] (const std::string &t) {
        std::ofstream (t) << "good";
        return true;
      },
      error));
  EXPECT_FALSE (pcl::isomatch::writeFileAtomically (
      path,
      [] (const std::string &t) {
        std::ofstream (t) << "half";
        return false;
      },
      error));
  std::ifstream in (path);
  std::string content;
  in >> content;
  EXPECT_EQ (content, "good");
  EXPECT_EQ (filesIn (folder), 1u);
}

TEST (AtomicFile, MissingFolderOrDirectoryTargetIsAClearError)
{
  const fs::path folder = scratchFolder ("atomic_errors");
  std::string error;
  bool called = false;
  const auto writer = [&called] (const std::string &) {
    called = true;
    return true;
  };
  EXPECT_FALSE (pcl::isomatch::writeFileAtomically ((folder / "no" / "such" / "x.pcd").string (), writer, error));
  EXPECT_NE (error.find ("does not exist"), std::string::npos) << error;
  EXPECT_FALSE (pcl::isomatch::writeFileAtomically (folder.string (), writer, error));
  EXPECT_NE (error.find ("directory"), std::string::npos) << error;
  EXPECT_FALSE (called);
}

TEST (AtomicFile, StaleTemporariesOfDeadProcessesAreRemoved)
{
  const fs::path folder = scratchFolder ("stale");
  // A process that has ended: its id names no running process (until the system reuses it).
  const pid_t child = ::fork ();
  ASSERT_GE (child, 0);
  if (child == 0)
    ::_exit (0);
  ASSERT_EQ (::waitpid (child, nullptr, 0), child);
  const std::string dead = std::to_string (child), alive = std::to_string (::getpid ());
  const std::vector<std::string> removed = {"a.pcd.tmp." + dead + ".12", "metrics.csv.tmp." + dead + ".0"};
  const std::vector<std::string> kept = {
      "a.pcd",      "b.pcd.tmp." + alive + ".5", "c.tmp.x.5", "d.tmp." + dead, "e.tmp." + dead + ".5.6",
      "f.tmp.1x.5", "tmp." + dead + ".1"};
  for (const auto &name : removed)
    std::ofstream (folder / name) << "x";
  for (const auto &name : kept)
    std::ofstream (folder / name) << "x";

  EXPECT_EQ (pcl::isomatch::removeStaleTemporaries (folder.string ()), removed.size ());
  for (const auto &name : removed)
    EXPECT_FALSE (fs::exists (folder / name)) << name;
  for (const auto &name : kept)
    EXPECT_TRUE (fs::exists (folder / name)) << name;
  EXPECT_EQ (pcl::isomatch::removeStaleTemporaries ((folder / "missing").string ()), 0u);
}

TEST (AtomicFile, TemporaryIsNamedForRemoveStaleTemporaries)
{
  const fs::path folder = scratchFolder ("temporary_name");
  const std::string path = (folder / "out.txt").string ();
  std::string seen, error;
  ASSERT_TRUE (pcl::isomatch::writeFileAtomically (
      path,
      [&seen] (const std::string &t) {
        seen = t;
        std::ofstream (t) << "x";
        return true;
      },
      error));
  const std::string prefix = path + ".tmp." + std::to_string (::getpid ()) + ".";
  EXPECT_EQ (seen.compare (0, prefix.size (), prefix), 0) << seen;
  EXPECT_EQ (filesIn (folder), 1u);
}
