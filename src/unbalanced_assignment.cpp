#include <pcl_isomatch/linear_assignment.h>
#include <pcl_isomatch/unbalanced_assignment.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace isomatch
{
namespace
{
/** A finite, non-negative cost or +∞; anything else is refused. */
bool
isUnmatchedCost (float value)
{
  return value >= 0.f && !std::isnan (value);
}

/** The cost matrix padded with zero rows or columns up to max (R, C) × max (R, C). */
RowMajorMatrixXf
paddedToSquare (const RowMajorMatrixXf &cost)
{
  const Eigen::Index n = std::max (cost.rows (), cost.cols ());
  RowMajorMatrixXf square = RowMajorMatrixXf::Zero (n, n);
  square.topLeftCorner (cost.rows (), cost.cols ()) = cost;
  return square;
}

/** The (R + C) × (R + C) matrix whose optimal assignment is the unbalanced optimum: rows
  * 0..R−1 are the real rows, R..R+C−1 one dummy row per column; columns 0..C−1 the real ones,
  * C..C+R−1 one dummy column per row. A real row on a dummy column is left unmatched, a dummy
  * row on a real column leaves that column unmatched; dummies meet dummies for nothing. */
RowMajorMatrixXf
withDummies (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched)
{
  const Eigen::Index rows = cost.rows (), columns = cost.cols ();
  RowMajorMatrixXf square (rows + columns, rows + columns);
  square.topLeftCorner (rows, columns) = cost;
  square.topRightCorner (rows, rows).setConstant (unmatched.row);
  square.bottomLeftCorner (columns, columns).setConstant (unmatched.column);
  square.bottomRightCorner (columns, rows).setZero ();
  return square;
}
} // namespace

bool
solveUnbalancedAssignment (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched,
                           std::vector<int> &row_to_column, double &total_cost, std::string &error)
{
  if (!isUnmatchedCost (unmatched.row) || !isUnmatchedCost (unmatched.column))
  {
    error = "the cost of leaving a row or a column unmatched must be ≥ 0 or infinite (row " +
            std::to_string (unmatched.row) + ", column " + std::to_string (unmatched.column) + ")";
    return false;
  }
  if (cost.rows () == 0 || cost.cols () == 0)
  {
    error = "cost matrix is empty (" + std::to_string (cost.rows ()) + "×" + std::to_string (cost.cols ()) +
            "); there is nothing to assign";
    return false;
  }

  const bool as_many_as_possible = unmatched.matchesAsManyAsPossible ();
  const RowMajorMatrixXf square = as_many_as_possible ? paddedToSquare (cost) : withDummies (cost, unmatched);
  std::vector<int> square_assignment;
  double square_total = 0.;
  if (!solveLinearAssignment (square, square_assignment, square_total, error))
    return false;

  const int rows = static_cast<int> (cost.rows ()), columns = static_cast<int> (cost.cols ());
  row_to_column.assign (static_cast<std::size_t> (rows), -1);
  std::vector<bool> column_matched (static_cast<std::size_t> (columns), false);
  total_cost = 0.;
  int unmatched_rows = 0;
  for (int i = 0; i < rows; ++i)
  {
    const int j = square_assignment[static_cast<std::size_t> (i)];
    if (j < columns)
    {
      row_to_column[static_cast<std::size_t> (i)] = j;
      column_matched[static_cast<std::size_t> (j)] = true;
      total_cost += cost (i, j);
    }
    else
      ++unmatched_rows;
  }
  // Summed from the original costs, so that padding contributes no rounding of its own.
  const auto unmatched_columns = std::count (column_matched.begin (), column_matched.end (), false);
  if (unmatched_rows > 0 && std::isfinite (unmatched.row))
    total_cost += static_cast<double> (unmatched_rows) * unmatched.row;
  if (unmatched_columns > 0 && std::isfinite (unmatched.column))
    total_cost += static_cast<double> (unmatched_columns) * unmatched.column;
  return true;
}
} // namespace isomatch
} // namespace pcl
