#pragma once

// Helpers shared by the library's file readers and writers. Internal: not installed.

#include <pcl/console/print.h>

#include <string>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief Check that \a path names a readable, non-empty regular file.
  * \param[in] path the file
  * \param[in] what what the file should hold ("mesh", "surface"), for the message
  * \param[out] error one line (what, which file, what to do), set when false is returned
  */
bool
checkInputFile (const std::string &path, const std::string &what, std::string &error);

/** \brief a × b and a + b, saturating at the largest value instead of wrapping around, so that
  * the absurd counts of a corrupt header compare as huge rather than small. */
unsigned long long
saturatingProduct (unsigned long long a, unsigned long long b);
unsigned long long
saturatingSum (unsigned long long a, unsigned long long b);

/** \brief What the header of a PLY file declares. */
struct PlyHeader
{
  unsigned long long vertices = 0;
  unsigned long long faces = 0;
};

/** \brief Read and sanity-check the header of a PLY file before PCL parses it.
  *
  * PCL allocates what a header declares before reading the data, so a corrupt count could take
  * all the memory. Every element takes at least its binary size (ASCII: two characters per
  * property, at least one byte per element), so a header declaring more than the file's size
  * can hold is refused as a truncated or corrupt file; so are unknown property types.
  * \param[in] path the PLY file
  * \param[in] what what the file should hold ("mesh", "surface"), for the message
  * \param[out] header the vertex and face counts
  * \param[out] error one line (what, which file, what to do), set when false is returned
  */
bool
readPlyHeader (const std::string &path, const std::string &what, PlyHeader &header, std::string &error);

/** \brief Silences PCL's console while alive.
  *
  * PCL's readers and writers print their own diagnostics; our callers report one clear line
  * instead. PCL's verbosity is one global, and loads run in parallel, so the guards count
  * themselves: the first one in silences, the last one out restores the verbosity it found.
  */
class QuietConsole
{
public:
  QuietConsole ();
  ~QuietConsole ();
  QuietConsole (const QuietConsole &) = delete;
  QuietConsole &
  operator= (const QuietConsole &) = delete;
};
} // namespace detail
} // namespace isomatch
} // namespace pcl
