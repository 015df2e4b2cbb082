#pragma once

// Shared by the fuzz targets: the readers take paths, so each input is written to a file first.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace pcl
{
namespace isomatch
{
namespace fuzz
{
/** \brief Write \a data to a file of this process ending in \a extension and return its path.
  *
  * The file lives in $TMPDIR (default /tmp) and is overwritten by the next input, so a long run
  * keeps one file per target; it is removed when the process exits normally (a crash leaves it).
  */
inline std::string
writeInput (const std::uint8_t *data, std::size_t size, const char *extension)
{
  struct RemovedAtExit
  {
    std::string path;
    ~RemovedAtExit () { std::remove (path.c_str ()); }
  };
  const char *folder = std::getenv ("TMPDIR");
  static RemovedAtExit input{std::string (folder != nullptr && *folder != '\0' ? folder : "/tmp") +
                             "/pcl_isomatch_fuzz_" + std::to_string (::getpid ()) + extension};
  const std::string &path = input.path;
  std::ofstream (path, std::ios::binary | std::ios::trunc)
      .write (reinterpret_cast<const char *> (data), static_cast<std::streamsize> (size));
  return path;
}

/** \brief Stop with a message when a property that must hold does not, so the fuzzer records the
  * input as a crash.
  */
inline void
require (bool condition, const char *what)
{
  if (!condition)
  {
    std::fprintf (stderr, "pcl_isomatch fuzz: property violated: %s\n", what);
    std::abort ();
  }
}
} // namespace fuzz
} // namespace isomatch
} // namespace pcl
