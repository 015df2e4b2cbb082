#pragma once

// A fresh folder per test for the files a test writes, under $PCL_ISOMATCH_TEST_TMP when set
// (CTest sets it to the build tree) and the system's temporary folder otherwise.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace pcl
{
namespace isomatch
{
namespace test
{
inline std::filesystem::path
temporaryFolder (const std::string &name)
{
  const char *configured = std::getenv ("PCL_ISOMATCH_TEST_TMP");
  const std::filesystem::path base = configured != nullptr && *configured != '\0'
                                         ? std::filesystem::path (configured)
                                         : std::filesystem::temp_directory_path ();
  const std::filesystem::path folder = base / ("pcl_isomatch_" + name + "_" + std::to_string (::getpid ()));
  std::filesystem::remove_all (folder);
  std::filesystem::create_directories (folder);
  return folder;
}

inline std::string
writeFile (const std::filesystem::path &path, const std::string &content)
{
  std::ofstream (path, std::ios::binary) << content;
  return path.string ();
}
} // namespace test
} // namespace isomatch
} // namespace pcl
