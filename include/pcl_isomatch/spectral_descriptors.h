#pragma once

#include <pcl_isomatch/laplacian_eigenpairs.h>

#include <Eigen/Core>

#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Reuter et al.'s ShapeDNA: the K smallest non-zero eigenvalues λ₁ … λ_K.
  *
  * With \a scale_invariant each is multiplied by the area, λᵢ·A, which does not change when the
  * surface is scaled (λ scales by 1 / s², A by s²).
  * \param[in] eigenpairs at least K + 1 pairs, the first the zero one
  * \param[in] count K
  * \param[in] scale_invariant multiply by the area
  * \return K values, ascending; empty when there are fewer than K + 1 pairs
  */
Eigen::VectorXd
shapeDNA (const LaplacianEigenpairs &eigenpairs, int count, bool scale_invariant);

/** \brief Reuter et al.'s distance of two ShapeDNA vectors: the Euclidean distance of λᵢ / i,
  * which weighs the eigenvalues evenly, as they grow linearly in i (Weyl's law).
  */
double
shapeDNADistance (const Eigen::VectorXd &a, const Eigen::VectorXd &b);

/** \brief What spectral point signatures are computed from: the raw pairs, or the pairs of the
  * surface scaled to unit area (λ·A, φ²·A), whose signatures do not depend on the scale.
  */
enum class SpectralScale
{
  AS_GIVEN,
  UNIT_AREA,
};

/** \brief Sun, Ovsjanikov & Guibas' heat kernel signature h (x, t) = Σₖ exp (−λₖ t) φₖ(x)² at the
  * given rows, over every pair given (the constant one included).
  * \param[in] eigenpairs the pairs
  * \param[in] rows rows of eigenpairs.vectors (operator rows, not input indices)
  * \param[in] times the diffusion times, in the units of \a scale
  * \param[in] scale whether the pairs are taken as given or normalised to unit area
  * \return one row per entry of \a rows, one column per time
  */
Eigen::MatrixXd
heatKernelSignature (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows, const Eigen::VectorXd &times,
                     SpectralScale scale);

/** \brief Diffusion times log-spaced from 4 ln 10 / λ_K to 4 ln 10 / λ₁ (Sun et al. §4.1), in
  * the units of \a scale; \a count of them.
  */
Eigen::VectorXd
heatKernelTimes (const LaplacianEigenpairs &eigenpairs, int count, SpectralScale scale);

/** \brief Aubry, Schlickewei & Cremers' wave kernel signature: for each log-energy e,
  * Σₖ φₖ(x)² exp (−(e − ln λₖ)² / 2σ²) / Σₖ exp (−(e − ln λₖ)² / 2σ²) over the non-zero
  * eigenvalues, with \a count energies evenly spaced between ln λ₁ + 2σ and ln λ_K − 2σ and σ
  * seven times their spacing (the authors' choice). Under \a scale UNIT_AREA the eigenvalues are
  * λ·A and the functions φ²·A, so the energies are the same for any scale.
  */
Eigen::MatrixXd
waveKernelSignature (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows, int count,
                     SpectralScale scale);
} // namespace isomatch
} // namespace pcl
