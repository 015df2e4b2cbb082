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
          std::to_string (b.spectrum.size ()) +
          " eigenvalues (or no area) cannot be compared; compute both with the "
          "same settings";
  return false;
}

double
globalTerms (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights)
{
  return weights.spectrum * shapeDNADistance (a.spectrum, b.spectrum) +
         weights.size * logSizeDifference (a.area, b.area);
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
spectralGlobalTerms (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights,
                     double &terms, std::string &error)
{
  if (!sameSpectrumLength (a, b, error))
    return false;
  terms = globalTerms (a, b, weights);
  return true;
}
} // namespace isomatch
} // namespace pcl
