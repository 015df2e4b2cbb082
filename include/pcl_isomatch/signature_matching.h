#pragma once

#include <pcl_isomatch/signature_matrix.h>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The optimal matching of two signatures' histograms and the dissimilarity it gives. */
struct SignatureMatch
{
  /** \brief assignment[i] is the row of the second signature matched to row i of the first. */
  std::vector<int> assignment;
  /** \brief costs[i] is the χ² distance of that matched pair (eq. 3). */
  std::vector<float> costs;
  /** \brief δh (eq. 4): the sum of \a costs, accumulated in double in row order. It is the
    * optimum, so it does not depend on which of several optimal assignments is found beyond the
    * rounding of that sum. */
  double dissimilarity = 0.0;
};

/** \brief Match the histograms of two signatures one to one so that the sum of their χ²
  * distances is minimal, and return that sum, the dissimilarity δh (Ruggeri & Saupe 2008, §5,
  * eq. 3 and 4).
  *
  * The matching is the exact minimum-cost perfect bipartite matching of the N × N χ² cost
  * matrix (chiSquareCostMatrix, solveLinearAssignment).
  * \param[in] x the first signature, N × B, finite and non-negative
  * \param[in] y the second signature, N × B, finite and non-negative
  * \param[out] match the assignment, its costs and δh; untouched on failure
  * \param[out] error one line saying why, set when false is returned
  * \return false when a signature is empty, holds negative or non-finite bins, or the two
  * differ in N or B
  */
bool
matchSignatures (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, SignatureMatch &match, std::string &error);
} // namespace isomatch
} // namespace pcl
