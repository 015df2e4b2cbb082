#include <pcl_isomatch/dissimilarity_matrix.h>
#include <pcl_isomatch/spectral_descriptors.h>
#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/surface_area.h>

namespace pcl
{
namespace isomatch
{
namespace
{
bool
sameSpectrumLength (const SpectralSignature &a, const SpectralSignature &b, std::string &error)
{
  if (a.spectrum.size () == b.spectrum.size () && a.spectrum.size () > 0 && a.area > 0.0 && b.area > 0.0)
    return true;
  error = "spectral signatures with " + std::to_string (a.spectrum.size ()) + " and " +
          std::to_string (b.spectrum.size ()) + " eigenvalues (or no area) cannot be compared; compute both with the "
          "same settings";
  return false;
}

double
globalTerms (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights)
{
  return weights.spectrum * shapeDNADistance (a.spectrum, b.spectrum) + weights.size * logSizeDifference (a.area, b.area);
}
} // namespace

bool
matchSpectralSignatures (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights,
                         SpectralMatch &match, std::string &error)
{
  SpectralMatch result;
  if (!sameSpectrumLength (a, b, error) || !matchSignatures (a.rows, b.rows, result.rows, error))
    return false;
  result.spectrum_distance = shapeDNADistance (a.spectrum, b.spectrum);
  result.size_difference = logSizeDifference (a.area, b.area);
  result.dissimilarity = result.rows.dissimilarity + globalTerms (a, b, weights);
  match = std::move (result);
  return true;
}

bool
computeSpectralDissimilarityMatrix (const std::vector<SpectralSignature> &signatures,
                                    const SpectralMatchingWeights &weights, int threads,
                                    Eigen::MatrixXd &dissimilarity, std::string &error)
{
  std::vector<RowMajorMatrixXf> rows;
  rows.reserve (signatures.size ());
  for (const auto &signature : signatures)
  {
    if (!sameSpectrumLength (signature, signatures.front (), error))
      return false;
    rows.push_back (signature.rows);
  }
  if (!computeDissimilarityMatrix (rows, threads, dissimilarity, error))
    return false;
  for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
    for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
      if (i != j)
        dissimilarity (i, j) += globalTerms (signatures[static_cast<std::size_t> (i)],
                                             signatures[static_cast<std::size_t> (j)], weights);
  return true;
}
} // namespace isomatch
} // namespace pcl
