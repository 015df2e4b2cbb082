#pragma once

#include <pcl_isomatch/row_major_matrix.h>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Solve the linear assignment problem exactly: the minimum-cost perfect matching of the
  * rows and columns of a dense square cost matrix.
  *
  * An ε-scaling auction (Bertsekas) in float finds a near-optimal assignment and column prices
  * fast; Jonker & Volgenant's shortest augmenting path phase then makes it optimal. Between the
  * two, every row that is not exactly on its cheapest column under the prices (in double) is
  * freed and assigned again by a Dijkstra search over reduced costs, so the auction is only a
  * warm start and the result is exact whatever it leaves. Potentials of the exact phase are kept
  * in double, so integer costs are solved exactly and float costs to within the rounding of
  * those potentials: the total can exceed the optimum by about N × 2⁻⁵² × the largest cost
  * (two rows 10⁻¹⁸ apart in a matrix of costs near 1 may come out swapped).
  * The inner loops are vectorised for the widest instruction set the processor runs (AVX-512,
  * AVX2 or the baseline), with the same result on each. O(N³) in the worst case; the working
  * memory is reused between calls on the same thread. Rectangular matrices, and leaving rows or
  * columns unmatched at a cost: solveUnbalancedAssignment.
  * \param[in] cost an N × N matrix of finite costs, N ≥ 1
  * \param[out] row_to_column row i is assigned to column row_to_column[i] (a permutation)
  * \param[out] total_cost Σ_i cost (i, row_to_column[i]), summed in double
  * \param[out] error one line saying what is wrong with \a cost, set when false is returned
  * \return false, leaving the outputs untouched, when \a cost is empty, not square or holds
  * NaN or infinite values
  */
bool
solveLinearAssignment (const RowMajorMatrixXf &cost, std::vector<int> &row_to_column, double &total_cost,
                       std::string &error);
} // namespace isomatch
} // namespace pcl
