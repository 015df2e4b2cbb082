#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace pcl
{
namespace isomatch
{
namespace bench
{
/** \brief Create the folder a --dump_* flag names, with its parents.
  * \param[out] error one line, set when false is returned
  */
inline bool
createDumpFolder (const std::string &folder, std::string &error)
{
  std::error_code ec;
  std::filesystem::create_directories (folder, ec);
  if (ec)
    error = "cannot create '" + folder + "': " + ec.message ();
  return !ec;
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
