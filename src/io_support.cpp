#include "io_support.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <system_error>

namespace pcl
{
namespace isomatch
{
namespace detail
{
bool
checkInputFile (const std::string &path, const std::string &what, std::string &error)
{
  namespace fs = std::filesystem;
  const std::string prefix = "cannot read " + what + " '" + path + "': ";
  std::error_code ec;
  const fs::file_status status = fs::status (path, ec);
  if (!fs::exists (status))
  {
    error = prefix + "no such file; check the path";
    return false;
  }
  if (fs::is_directory (status))
  {
    error = prefix + "it is a directory; give a file inside it";
    return false;
  }
  if (!fs::is_regular_file (status))
  {
    error = prefix + "not a regular file; give a file on disk";
    return false;
  }
  std::ifstream stream (path, std::ios::binary);
  if (!stream)
  {
    error = prefix + std::strerror (errno) + "; check the file's permissions";
    return false;
  }
  const auto size = fs::file_size (path, ec);
  if (ec || size == 0)
  {
    error = prefix + "the file is empty; export it again";
    return false;
  }
  return true;
}
unsigned long long
saturatingProduct (unsigned long long a, unsigned long long b)
{
  unsigned long long product = 0;
  return __builtin_mul_overflow (a, b, &product) ? std::numeric_limits<unsigned long long>::max () : product;
}

unsigned long long
saturatingSum (unsigned long long a, unsigned long long b)
{
  unsigned long long sum = 0;
  return __builtin_add_overflow (a, b, &sum) ? std::numeric_limits<unsigned long long>::max () : sum;
}

namespace
{
// Bytes of one binary PLY scalar, 0 for an unknown type name.
unsigned long long
plyScalarSize (const std::string &type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
    return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
    return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64")
    return 8;
  return 0;
}
} // namespace

bool
readPlyHeader (const std::string &path, const std::string &what, PlyHeader &header, std::string &error)
{
  const std::string prefix = "cannot read " + what + " '" + path + "': ";
  std::ifstream stream (path, std::ios::binary);
  std::string line;
  const auto next = [&stream, &line] {
    if (!std::getline (stream, line))
      return false;
    if (!line.empty () && line.back () == '\r')
      line.pop_back ();
    return true;
  };
  if (!next () || line != "ply")
  {
    error = prefix + "not a PLY file (it does not start with 'ply'); check that the extension "
                     "matches the content";
    return false;
  }
  const auto corrupt = [&error, &prefix, &line] {
    error = prefix + "corrupt PLY header line '" + line.substr (0, 80) + "'; export the file again";
    return false;
  };
  header = PlyHeader ();
  // The smallest number of bytes the data of every element takes: in binary its scalars and the
  // counts of its lists, in ASCII two characters (a digit and a separator) per property; at
  // least one per element. PCL allocates about as much per element as binary data takes.
  bool ascii = false;
  std::string element_name;
  unsigned long long least_bytes = 0, element_count = 0, element_bytes = 0;
  const auto closeElement = [&least_bytes, &element_count, &element_bytes] {
    least_bytes = saturatingSum (least_bytes, saturatingProduct (element_count, std::max (element_bytes, 1ull)));
    element_count = element_bytes = 0;
  };
  // A real header is a few hundred bytes; the bound ends the scan of a file that only starts like one.
  for (std::size_t scanned = 0; scanned < (1u << 20) && next (); scanned += line.size () + 1)
  {
    std::istringstream words (line);
    std::string keyword, name;
    words >> keyword;
    if (keyword == "end_header")
    {
      closeElement ();
      std::error_code ec;
      const auto size = std::filesystem::file_size (path, ec);
      if (!ec && least_bytes > size)
      {
        error = prefix + "the header announces elements of at least " + std::to_string (least_bytes) +
                " bytes, more than the file's " + std::to_string (size) +
                "; it is truncated or corrupt, export it again";
        return false;
      }
      return true;
    }
    if (keyword == "format")
      ascii = (words >> name) && name == "ascii";
    else if (keyword == "property")
    {
      std::string type, count_type;
      if (!(words >> type))
        return corrupt ();
      const bool list = type == "list";
      if (list && !(words >> count_type >> type))
        return corrupt ();
      const unsigned long long size = plyScalarSize (list ? count_type : type);
      if (size == 0 || plyScalarSize (type) == 0)
        return corrupt ();
      // PCL 1.13's PLYReader stops the program (an assert) on a list inside the vertex element.
      if (list && element_name == "vertex")
      {
        error = prefix + "its vertex element has a list property; PCL cannot read that, export "
                         "the vertices with scalar properties only";
        return false;
      }
      element_bytes += ascii ? 2 : size;
    }
    else if (keyword == "element")
    {
      long long count = -1;
      if (!(words >> name >> count) || count < 0)
        return corrupt ();
      closeElement ();
      element_name = name;
      element_count = static_cast<unsigned long long> (count);
      if (name == "vertex")
        header.vertices = element_count;
      else if (name == "face")
        header.faces = element_count;
    }
  }
  error = prefix + "the PLY header never ends (no 'end_header' line); the file is truncated or "
                   "corrupt, export it again";
  return false;
}
namespace
{
std::mutex quiet_mutex;
int quiet_guards = 0;
pcl::console::VERBOSITY_LEVEL verbosity_before_quiet = pcl::console::L_INFO;
} // namespace

QuietConsole::QuietConsole ()
{
  const std::lock_guard<std::mutex> lock (quiet_mutex);
  if (quiet_guards++ == 0)
  {
    verbosity_before_quiet = pcl::console::getVerbosityLevel ();
    pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  }
}

QuietConsole::~QuietConsole ()
{
  const std::lock_guard<std::mutex> lock (quiet_mutex);
  if (--quiet_guards == 0)
    pcl::console::setVerbosityLevel (verbosity_before_quiet);
}

} // namespace detail
} // namespace isomatch
} // namespace pcl
