#pragma once

#include <pcl_isomatch/laplace_beltrami_operator.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The lowest eigenpairs of a Laplace–Beltrami operator, S φ = λ M φ. */
struct LaplacianEigenpairs
{
  /** \brief Ascending; the first is 0 up to rounding (the constant function). */
  Eigen::VectorXd values;
  /** \brief One eigenfunction per column, M-orthonormal (φᵢᵀ M φⱼ = δᵢⱼ), over the operator's rows. */
  Eigen::MatrixXd vectors;
  /** \brief The area of the described part (LaplaceBeltramiOperator::area), for scale-invariant forms. */
  double area = 0.0;
  /** \brief The input index of each row of \a vectors (LaplaceBeltramiOperator::vertices). */
  std::vector<int> vertices;
};

/** \brief The \a count smallest eigenpairs, by shift-invert Lanczos (Spectra's
  * SymEigsShiftSolver) on M^-½ S M^-½, whose shifted matrices Eigen's sparse LDLᵀ factorises.
  *
  * Spectrum slicing: a cut c above the count-th eigenvalue is found from Weyl's law and checked
  * with the inertia of the LDLᵀ of the shifted matrix (its negative pivots count the eigenvalues
  * below c). Operators of 1,000 rows or more are solved in two slices at once, [0, c/2) about a
  * shift below the spectrum and [c/2, c) about its centre, one per core; smaller ones in one.
  * Each slice's count is checked against the inertia, and a slice that falls short is solved
  * again with more pairs, so every copy of a repeated eigenvalue is found. The result is
  * deterministic and does not depend on the number of cores: Spectra starts from a fixed vector.
  * An eigenfunction's sign, and the basis of a repeated eigenvalue's space, are whatever Lanczos
  * converged to.
  * \param[in] laplacian the operator (of one connected part)
  * \param[in] count K + 1 pairs for K non-zero eigenvalues; at least 1, below the row count
  * \param[out] eigenpairs the pairs
  * \param[out] error one line when false is returned
  * \return false when \a count is not below the operator's rows or Lanczos did not converge
  */
bool
computeLaplacianEigenpairs (const LaplaceBeltramiOperator &laplacian, int count, LaplacianEigenpairs &eigenpairs,
                            std::string &error);
} // namespace isomatch
} // namespace pcl
