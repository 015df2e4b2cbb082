#include "pcd_reading.h"

#include "io_support.h"

#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <system_error>

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
// The header lines in the order PCL writes them; VERSION and VIEWPOINT may be left out.
const std::array<std::string, 10> kKeywords = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                               "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
enum Keyword
{
  kVersion,
  kFields,
  kSize,
  kType,
  kCount,
  kWidth,
  kHeight,
  kViewpoint,
  kPoints,
  kData
};

// PCL keeps data offsets in 32-bit integers; a 200,000-point PointNormal cloud takes 10 MB.
constexpr unsigned long long kMostDataBytes = 1ull << 31;
// A real header is a few hundred bytes; the bound ends the scan of a file that only starts like one.
constexpr std::size_t kLongestHeader = 1u << 20;

struct PcdHeader
{
  std::vector<std::string> names;
  std::vector<unsigned long long> sizes, counts;
  std::string types;
  unsigned long long width = 0, height = 0, points = 0;
  std::string format;
  unsigned long long data_start = 0;
};

// A whole-token non-negative integer; false for "-1", "1e3", "x" or more than 18 digits.
bool
parseCount (const std::string &token, unsigned long long &value)
{
  if (token.empty () || token.size () > 18 || token.find_first_not_of ("0123456789") != std::string::npos)
    return false;
  value = std::stoull (token);
  return true;
}

bool
parseFiniteNumber (const std::string &token)
{
  char *end = nullptr;
  const double value = std::strtod (token.c_str (), &end);
  return end == token.c_str () + token.size () && std::isfinite (value);
}

bool
validSize (char type, unsigned long long size)
{
  if (type == 'F')
    return size == 4 || size == 8;
  return (type == 'I' || type == 'U') && (size == 1 || size == 2 || size == 4 || size == 8);
}

std::vector<std::string>
splitOnBlanks (const std::string &line)
{
  std::vector<std::string> tokens;
  std::size_t at = 0;
  while ((at = line.find_first_not_of (" \t", at)) != std::string::npos)
  {
    const std::size_t end = std::min (line.find_first_of (" \t", at), line.size ());
    tokens.push_back (line.substr (at, end - at));
    at = end;
  }
  return tokens;
}

// Parse one header line's values into \a header; false with \a reason when they are malformed.
bool
parseValues (Keyword keyword, const std::vector<std::string> &values, PcdHeader &header, std::string &reason)
{
  const std::string &name = kKeywords[keyword];
  const auto one_per_field = [&] () {
    if (values.size () == header.names.size ())
      return true;
    reason = "its " + name + " line gives " + std::to_string (values.size ()) + " values for " +
             std::to_string (header.names.size ()) + " fields; it is corrupt";
    return false;
  };
  switch (keyword)
  {
  case kVersion: return true;
  case kFields:
    header.names = values;
    if (!values.empty ())
      return true;
    reason = "its FIELDS line names no field; it is corrupt";
    return false;
  case kSize:
  case kCount:
  {
    if (!one_per_field ())
      return false;
    auto &numbers = keyword == kSize ? header.sizes : header.counts;
    numbers.resize (values.size ());
    for (std::size_t f = 0; f < values.size (); ++f)
      if (!parseCount (values[f], numbers[f]) || numbers[f] == 0)
      {
        reason = "its " + name + " line does not give one positive number per field; it is corrupt";
        return false;
      }
    return true;
  }
  case kType:
    if (!one_per_field ())
      return false;
    for (std::size_t f = 0; f < values.size (); ++f)
    {
      if (values[f].size () != 1 || !validSize (values[f][0], header.sizes[f]))
      {
        reason = "field '" + header.names[f] + "' has TYPE " + values[f] + " with SIZE " +
                 std::to_string (header.sizes[f]) + "; PCD types are F of 4 or 8 bytes, I and U of 1, 2, 4 or 8";
        return false;
      }
      header.types += values[f][0];
    }
    return true;
  case kWidth:
  case kHeight:
  case kPoints:
  {
    auto &number = keyword == kWidth ? header.width : keyword == kHeight ? header.height : header.points;
    if (values.size () == 1 && parseCount (values[0], number))
      return true;
    reason = "its " + name + " line is not one non-negative number; it is corrupt";
    return false;
  }
  case kViewpoint:
    if (values.size () == 7 && std::all_of (values.begin (), values.end (), parseFiniteNumber))
      return true;
    reason = "its VIEWPOINT line is not 7 finite numbers (tx ty tz qw qx qy qz); it is corrupt";
    return false;
  case kData:
    if (values.size () == 1 && (values[0] == "ascii" || values[0] == "binary" || values[0] == "binary_compressed"))
    {
      header.format = values[0];
      return true;
    }
    reason = "its DATA line does not name one format (ascii, binary or binary_compressed); it is corrupt";
    return false;
  }
  return false;
}

// PCL's reader goes on reading header lines after DATA while they are empty or start with a
// keyword (by prefix) or '#': data that starts like that would change what PCL reads.
bool
dataReadsAsHeader (std::ifstream &stream, std::string &reason)
{
  static const std::array<const char *, 12> pcl_keywords = {
      "#", "VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::string line;
  while (std::getline (stream, line))
  {
    if (line.empty ())
      continue;
    const auto blank = [] (char c) { return std::isspace (static_cast<unsigned char> (c)) != 0; };
    const auto start = std::find_if_not (line.begin (), line.end (), blank);
    const std::string word (start, std::find_if (start, line.end (), blank));
    const auto starts = [&word] (const char *keyword) { return word.rfind (keyword, 0) == 0; };
    if (word.empty () || std::none_of (pcl_keywords.begin (), pcl_keywords.end (), starts))
      return false;
    if (!starts ("#") && !starts ("VERSION"))
    {
      reason = "its data starts with '" + word + "', which PCL would read as another header line; it is corrupt";
      return true;
    }
  }
  return false;
}

// Read the header lines up to DATA; false with \a reason for anything but the form PCL writes.
bool
parseHeaderLines (std::ifstream &stream, PcdHeader &header, std::string &reason)
{
  std::size_t next = 0, scanned = 0, line_number = 0;
  std::string line;
  while (std::getline (stream, line))
  {
    ++line_number;
    scanned += line.size () + 1;
    if (scanned > kLongestHeader)
      break;
    if (line.empty ())
      continue; // as PCL does; a line of blank space alone ends PCL's header, so it is refused below
    if (line.back () == '\r')
      line.pop_back ();
    const bool printable =
        std::all_of (line.begin (), line.end (), [] (char c) { return c == '\t' || (c >= 0x20 && c <= 0x7e); });
    const std::vector<std::string> tokens = splitOnBlanks (line);
    if (!printable || tokens.empty ())
    {
      reason = "header line " + std::to_string (line_number) +
               (printable ? " is blank space only" : " holds a control or non-ASCII character") +
               "; the header is corrupt or this is not a PCD";
      return false;
    }
    if (tokens[0][0] == '#')
      continue;
    const auto found = std::find (kKeywords.begin (), kKeywords.end (), tokens[0]);
    if (found == kKeywords.end ())
    {
      reason = header.names.empty () ? "it has no PCD header: no FIELDS line"
                                     : "its header has a line '" + tokens[0] + "' before DATA, which PCD does not know";
      return false;
    }
    const std::size_t at = found - kKeywords.begin ();
    if (at < next)
    {
      reason = "its " + tokens[0] +
               " line is repeated or out of order; a PCD header is VERSION, FIELDS, SIZE, "
               "TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA";
      return false;
    }
    for (std::size_t missing = next; missing < at; ++missing)
      if (missing != kVersion && missing != kViewpoint)
      {
        reason = "its header has no " + kKeywords[missing] + " line before " + tokens[0] + "; it is corrupt";
        return false;
      }
    next = at + 1;
    if (!parseValues (static_cast<Keyword> (at), {tokens.begin () + 1, tokens.end ()}, header, reason))
      return false;
    if (at == kData)
    {
      const auto position = stream.tellg ();
      header.data_start = position < 0 ? ~0ull : static_cast<unsigned long long> (position);
      return !dataReadsAsHeader (stream, reason);
    }
  }
  reason = header.names.empty () ? "it has no PCD header: no FIELDS line" : "its header has no DATA line";
  return false;
}

// Whether the data after the header can hold what the header declares.
bool
checkDataSize (std::ifstream &stream, const PcdHeader &header, unsigned long long file_size, std::string &reason)
{
  if (header.points != saturatingProduct (header.width, header.height))
  {
    reason = "its POINTS (" + std::to_string (header.points) + ") is not WIDTH × HEIGHT (" +
             std::to_string (header.width) + " × " + std::to_string (header.height) + "); it is corrupt";
    return false;
  }
  if (header.points == 0)
    return true;
  unsigned long long point_size = 0, values_per_point = 0;
  for (std::size_t f = 0; f < header.names.size (); ++f)
  {
    point_size = saturatingSum (point_size, saturatingProduct (header.sizes[f], header.counts[f]));
    values_per_point = saturatingSum (values_per_point, header.counts[f]);
  }
  const unsigned long long declared = saturatingProduct (header.points, point_size);
  const unsigned long long data_bytes = file_size - std::min (file_size, header.data_start);
  if (header.format == "binary_compressed")
  {
    // The data opens with its compressed and uncompressed sizes (32-bit little-endian).
    unsigned char size_bytes[8] = {};
    stream.clear ();
    stream.seekg (static_cast<std::streamoff> (std::min (header.data_start, file_size)));
    stream.read (reinterpret_cast<char *> (size_bytes), sizeof (size_bytes));
    const auto word = [&size_bytes] (int at) {
      return static_cast<unsigned long long> (size_bytes[at]) | (size_bytes[at + 1] << 8) | (size_bytes[at + 2] << 16) |
             (static_cast<unsigned long long> (size_bytes[at + 3]) << 24);
    };
    const unsigned long long packed = word (0), unpacked = word (4);
    if (stream.gcount () != sizeof (size_bytes) || packed > data_bytes - 8 || unpacked != declared)
    {
      reason = "its compressed data is truncated or corrupt: it gives sizes of " + std::to_string (packed) + " and " +
               std::to_string (unpacked) + " bytes for " + std::to_string (declared) + " bytes of points";
      return false;
    }
  }
  // Binary data takes the point size per point, ascii at least one character per value.
  const bool fits = header.format == "binary_compressed" ? true
                    : header.format == "binary"          ? declared <= data_bytes
                                                : saturatingProduct (header.points, values_per_point) <= data_bytes;
  if (!fits)
  {
    reason = "the header announces " + std::to_string (header.points) + " points of " + std::to_string (point_size) +
             " bytes, more than its " + std::to_string (file_size) + " bytes can hold; it is truncated or corrupt";
    return false;
  }
  if (declared > kMostDataBytes)
  {
    reason = "its points take " + std::to_string (declared) + " bytes, more than the 2^31 PCL reads; split the cloud";
    return false;
  }
  return true;
}

bool
checkPcdHeader (const std::string &path, std::string &reason, std::vector<std::string> *names)
{
  std::ifstream stream (path, std::ios::binary);
  std::error_code ec;
  const auto file_size = std::filesystem::file_size (path, ec);
  if (!stream || ec)
  {
    reason = "it cannot be opened";
    return false;
  }
  PcdHeader header;
  const bool valid = parseHeaderLines (stream, header, reason) && checkDataSize (stream, header, file_size, reason);
  if (names != nullptr)
    *names = header.names;
  return valid;
}
} // namespace

bool
readPcd (const std::string &path, pcl::PCLPointCloud2 &blob, std::string &reason)
{
  if (!checkPcdHeader (path, reason, nullptr))
    return false;
  pcl::PCDReader reader;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  reason = "wrong content, corrupt or truncated";
  try
  {
    if (reader.readHeader (path, blob, origin, orientation, version, data_type, data_index) < 0 || blob.fields.empty ())
      return false;
    if (static_cast<std::size_t> (blob.width) * blob.height == 0)
      return true;
    return reader.read (path, blob) >= 0;
  }
  catch (const std::bad_alloc &)
  {
    throw; // the callers say that memory ran out
  }
  catch (const std::exception &)
  {
    // What PCL throws on malformed files (e.g. std::out_of_range) means a corrupt file.
    return false;
  }
}

bool
readPcdFieldNames (const std::string &path, std::vector<std::string> &names)
{
  std::string reason;
  checkPcdHeader (path, reason, &names);
  return !names.empty ();
}

} // namespace detail
} // namespace isomatch
} // namespace pcl
