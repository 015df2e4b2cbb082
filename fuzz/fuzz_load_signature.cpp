// Fuzz target: arbitrary bytes as a signature .pcd. loadSignature must either refuse the file
// with one error line or return an N×B matrix of bins in [0, 1]; a small one then
// matches itself with dissimilarity 0, up to the solver's rounding.
#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/signature_matrix.h>

#include "fuzz_input.h"

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t *data, std::size_t size)
{
  using pcl::isomatch::fuzz::require;
  const std::string path = pcl::isomatch::fuzz::writeInput (data, size, ".pcd");
  pcl::isomatch::RowMajorMatrixXf signature;
  std::string error;
  if (!pcl::isomatch::loadSignature (path, signature, error))
  {
    require (!error.empty () && error.find ('\n') == std::string::npos, "a refusal is one non-empty line");
    return 0;
  }
  require (signature.rows () > 0 && signature.cols () > 0, "a non-empty signature");
  require ((signature.array () >= 0.f && signature.array () <= 1.f).all (), "bins in [0, 1]");
  // The exact assignment is cubic in N: match only small signatures, to keep inputs fast.
  if (signature.rows () <= 64 && signature.cols () <= 64)
  {
    pcl::isomatch::SignatureMatch match;
    require (pcl::isomatch::matchSignatures (signature, signature, match, error), "a signature matches itself");
    // A χ² cost of bins in [0, 1] is at most 2B; the solver's potentials round relative to that.
    const double rounding = 1e-12 * 2.0 * static_cast<double> (signature.cols () * signature.rows ());
    require (match.dissimilarity <= rounding, "a signature is at dissimilarity 0 from itself");
  }
  return 0;
}
