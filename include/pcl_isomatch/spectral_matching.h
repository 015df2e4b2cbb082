#pragma once

#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/spectral_signature.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The weight of the ShapeDNA term against δh: the middle of the weights with the highest
  * first tier on the even-numbered shapes of TOSCA-76 (bench/spectral_weights.py; docs/RESULTS.md
  * holds its table, with the odd-numbered shapes' scores). */
constexpr double kDefaultSpectrumWeight = 8.0;

/** \brief The weight of the size term when size is kept, chosen with kDefaultSpectrumWeight. */
constexpr double kDefaultSizeWeight = 256.0;

/** \brief How the parts of two spectral signatures add up to their dissimilarity. */
struct SpectralMatchingWeights
{
  /** Times the ShapeDNA distance of the two spectra. */
  double spectrum = kDefaultSpectrumWeight;
  /** Times |ln (√A₁ / √A₂)|; 0 (the default) keeps the dissimilarity scale-invariant, for
    * collections in mixed units. */
  double size = 0.0;
};

/** \brief The weights that keep size, for collections in one unit of length. */
inline SpectralMatchingWeights
sizeKeptSpectralWeights ()
{
  SpectralMatchingWeights weights;
  weights.size = kDefaultSizeWeight;
  return weights;
}

/** \brief Two spectral signatures matched: the rows' optimal assignment and the terms. */
struct SpectralMatch
{
  /** The heat kernel rows matched one to one by χ² and exact assignment; rows.dissimilarity is δh. */
  SignatureMatch rows;
  /** The ShapeDNA distance of the spectra, and |ln (√A₁ / √A₂)|, before their weights. */
  double spectrum_distance = 0.0, size_difference = 0.0;
  /** δh + weights.spectrum × spectrum_distance + weights.size × size_difference. */
  double dissimilarity = 0.0;
};

/** \brief Match two spectral signatures (the same N, T and K).
  * \return false, with one line in \a error, when they differ in shape or hold invalid values
  */
bool
matchSpectralSignatures (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights,
                         SpectralMatch &match, std::string &error);

/** \brief The part of the spectral dissimilarity that the rows' matching does not give:
  * weights.spectrum × the ShapeDNA distance + weights.size × the size difference.
  * \return false, with one line in \a error, when the spectra differ in length or an area is missing
  */
bool
spectralGlobalTerms (const SpectralSignature &a, const SpectralSignature &b, const SpectralMatchingWeights &weights,
                     double &terms, std::string &error);
} // namespace isomatch
} // namespace pcl
