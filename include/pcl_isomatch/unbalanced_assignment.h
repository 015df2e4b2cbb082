#pragma once

#include <pcl_isomatch/row_major_matrix.h>

#include <limits>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief What leaving a row or a column of an unbalanced assignment unmatched costs.
  *
  * Infinite costs (the default) ask for as many pairs as the smaller side has, like SciPy's
  * linear_sum_assignment on a rectangular matrix: every row is matched when there are no more
  * rows than columns, and the columns left over cost nothing (an infinite cost is never paid:
  * leftovers forced by the sizes are free). Finite costs let the assignment
  * match fewer pairs: a pair (i, j) is only matched when it costs less than leaving both out,
  * which is how a partial view is matched into the part of a model it shows.
  */
struct UnmatchedCosts
{
  /** \brief The cost of each row left unmatched, ≥ 0 or infinite. */
  float row = std::numeric_limits<float>::infinity ();
  /** \brief The cost of each column left unmatched, ≥ 0 or infinite. */
  float column = std::numeric_limits<float>::infinity ();

  /** \brief True when either is infinite: match min (rows, columns) pairs. */
  bool
  matchesAsManyAsPossible () const
  {
    return row == std::numeric_limits<float>::infinity () || column == std::numeric_limits<float>::infinity ();
  }
};

/** \brief Solve the rectangular and unbalanced linear assignment problem exactly: a matching of
  * some rows of a dense R × C cost matrix to distinct columns that minimises the matched pairs'
  * costs plus \a unmatched.row for every row and \a unmatched.column for every column it leaves out.
  *
  * When either unmatched cost is infinite, as many pairs as possible are matched: min (R, C),
  * at the least total cost, plus the finite side's cost for each of its |R − C| leftovers. The
  * problem is then made square by zero rows (or columns) up to max (R, C). When both are finite,
  * it is made square with R + C rows and columns, a dummy column of cost \a unmatched.row per
  * row and a dummy row of cost \a unmatched.column per column, and zeros where dummies meet;
  * no large "forbidden" cost is needed. Either square problem is solved by
  * solveLinearAssignment, so the result is as exact as that solver's: its rounding grows with
  * the largest cost, unmatched ones included, so "never leave out" is infinity, not a large
  * number. The working memory is (R + C)² floats in the second case.
  * \param[in] cost an R × C matrix of finite costs, R, C ≥ 1
  * \param[in] unmatched what leaving a row or a column out costs
  * \param[out] row_to_column R entries: the column of row i, or −1 when row i is left unmatched
  * \param[out] total_cost the matched costs plus the unmatched ones, summed in double
  * \param[out] error one line saying what is wrong, set when false is returned
  * \return false, leaving the outputs untouched, when \a cost is empty or holds NaN or infinite
  * values, or an unmatched cost is negative or NaN
  */
bool
solveUnbalancedAssignment (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched,
                           std::vector<int> &row_to_column, double &total_cost, std::string &error);
} // namespace isomatch
} // namespace pcl
