#include "cost_dump.h"

#include "benchmark_cases.h"
#include "dump_folder.h"

#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/chi_square_distance.h>
#include <pcl_isomatch/signature_matching.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
bool
littleEndian ()
{
  const std::uint16_t one = 1;
  return *reinterpret_cast<const unsigned char *> (&one) == 1;
}

// NumPy's .npy format 1.0: magic, version, a little-endian header length, a Python dict literal
// padded with spaces to a multiple of 64 bytes and ended by '\n', then the raw values.
bool
writeNpy (const std::string &path, const RowMajorMatrixXf &matrix)
{
  std::ostringstream dict;
  dict << "{'descr': '" << (littleEndian () ? '<' : '>') << "f4', 'fortran_order': False, 'shape': (" << matrix.rows ()
       << ", " << matrix.cols () << "), }";
  std::string header = dict.str ();
  const std::size_t preamble = 10;
  header.append ((64 - (preamble + header.size () + 1) % 64) % 64, ' ');
  header.push_back ('\n');

  std::ofstream file (path, std::ios::binary);
  const std::uint16_t length = static_cast<std::uint16_t> (header.size ());
  file.write ("\x93NUMPY\x01\x00", 8);
  file.put (static_cast<char> (length & 0xff));
  file.put (static_cast<char> (length >> 8));
  file << header;
  file.write (reinterpret_cast<const char *> (matrix.data ()),
              static_cast<std::streamsize> (matrix.size () * sizeof (float)));
  return static_cast<bool> (file);
}

std::string
jsonString (const std::string &text)
{
  std::string quoted = "\"";
  for (const char c : text)
  {
    if (c == '"' || c == '\\')
      quoted.push_back ('\\');
    quoted.push_back (c);
  }
  return quoted + "\"";
}
} // namespace

bool
dumpCostMatrices (BenchmarkInputs &inputs, const std::string &folder, std::string &error)
{
  namespace fs = std::filesystem;
  if (!createDumpFolder (folder, error))
    return false;

  const auto shapes = inputs.matchShapes ();
  std::ostringstream json;
  json << "{\n  \"source\": " << jsonString (inputs.sourceName ()) << ",\n  \"shapes\": [" << jsonString (shapes.first)
       << ", " << jsonString (shapes.second) << "],\n  \"bins\": " << BenchmarkInputs::kBins << ",\n  \"matrices\": [";
  for (std::size_t i = 0; i < kMatchSizes.size (); ++i)
  {
    const int n = kMatchSizes[i];
    const RowMajorMatrixXf *x = nullptr, *y = nullptr;
    SignatureMatch match;
    if (!inputs.matchSignatures (n, false, x, y, error) || !matchSignatures (*x, *y, match, error))
      return false;
    const RowMajorMatrixXf cost = chiSquareCostMatrix (*x, *y);
    const std::string name = "chi2_cost_" + std::to_string (n) + ".npy";
    if (!writeFileAtomically ((fs::path (folder) / name).string (),
                              [&cost] (const std::string &temporary) { return writeNpy (temporary, cost); }, error))
      return false;

    char total[32];
    std::snprintf (total, sizeof (total), "%.17g", match.dissimilarity);
    json << (i ? ",\n" : "\n") << "    {\"n\": " << n << ", \"file\": " << jsonString (name) << ", \"total\": " << total
         << "}";
  }
  json << "\n  ]\n}\n";

  const std::string text = json.str ();
  return writeTextFileAtomically ((fs::path (folder) / "costs.json").string (), text, error);
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
