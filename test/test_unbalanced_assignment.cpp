// The rectangular and unbalanced assignment against brute force over every partial matching.
#include "assignment_test_costs.h"

#include <pcl_isomatch/unbalanced_assignment.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

using pcl::isomatch::RowMajorMatrixXf;
using pcl::isomatch::solveUnbalancedAssignment;
using pcl::isomatch::UnmatchedCosts;
using namespace assignment_test;

namespace
{
constexpr float kInfinity = std::numeric_limits<float>::infinity ();

/** What a matching costs under the problem's rules, or +∞ when they forbid it: a forbidden
  * matching leaves out more of an infinite side than the sizes force. */
double
matchingCost (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched, const std::vector<int> &row_to_column)
{
  const int rows = static_cast<int> (cost.rows ()), columns = static_cast<int> (cost.cols ());
  int matched = 0;
  double total = 0.;
  for (int i = 0; i < rows; ++i)
    if (row_to_column[static_cast<std::size_t> (i)] >= 0)
    {
      ++matched;
      total += cost (i, row_to_column[static_cast<std::size_t> (i)]);
    }
  if (unmatched.matchesAsManyAsPossible () && matched < std::min (rows, columns))
    return std::numeric_limits<double>::infinity ();
  if (std::isfinite (unmatched.row))
    total += static_cast<double> (rows - matched) * unmatched.row;
  if (std::isfinite (unmatched.column))
    total += static_cast<double> (columns - matched) * unmatched.column;
  return total;
}

/** The least cost over every partial matching, row by row: each row takes a free column or none. */
double
bruteForceMinimum (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched)
{
  double best = std::numeric_limits<double>::infinity ();
  std::vector<int> row_to_column (static_cast<std::size_t> (cost.rows ()), -1);
  std::vector<bool> used (static_cast<std::size_t> (cost.cols ()), false);
  const std::function<void (int)> visit = [&] (int row) {
    if (row == cost.rows ())
    {
      best = std::min (best, matchingCost (cost, unmatched, row_to_column));
      return;
    }
    row_to_column[static_cast<std::size_t> (row)] = -1;
    visit (row + 1);
    for (int j = 0; j < cost.cols (); ++j)
      if (!used[static_cast<std::size_t> (j)])
      {
        used[static_cast<std::size_t> (j)] = true;
        row_to_column[static_cast<std::size_t> (row)] = j;
        visit (row + 1);
        used[static_cast<std::size_t> (j)] = false;
      }
    row_to_column[static_cast<std::size_t> (row)] = -1;
  };
  visit (0);
  return best;
}

RowMajorMatrixXf
rectangularCosts (int rows, int columns, std::mt19937 &rng, const std::function<float (std::mt19937 &)> &draw)
{
  RowMajorMatrixXf cost (rows, columns);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j)
      cost (i, j) = draw (rng);
  return cost;
}

/** Solves, checks that the result is a valid matching whose reported total is its cost. */
double
solveAndCheck (const RowMajorMatrixXf &cost, const UnmatchedCosts &unmatched, std::vector<int> &row_to_column)
{
  double total = -1.;
  std::string error;
  EXPECT_TRUE (solveUnbalancedAssignment (cost, unmatched, row_to_column, total, error)) << error;
  EXPECT_EQ (row_to_column.size (), static_cast<std::size_t> (cost.rows ()));
  std::vector<bool> used (static_cast<std::size_t> (cost.cols ()), false);
  for (const int j : row_to_column)
    if (j >= 0)
    {
      EXPECT_LT (j, cost.cols ());
      EXPECT_FALSE (used[static_cast<std::size_t> (j)]) << "column " << j << " matched twice";
      used[static_cast<std::size_t> (j)] = true;
    }
  EXPECT_NEAR (total, matchingCost (cost, unmatched, row_to_column), 1e-9 * (1. + std::abs (total)));
  return total;
}

const std::vector<UnmatchedCosts> &
unmatchedCostCases ()
{
  static const std::vector<UnmatchedCosts> cases = {
      {kInfinity, kInfinity}, {0.3f, kInfinity}, {kInfinity, 0.3f}, {0.3f, 0.f}, {0.f, 0.f}, {0.2f, 0.45f}, {2.f, 2.f}};
  return cases;
}
} // namespace

TEST (UnbalancedAssignment, EqualsBruteForceOnEveryShapeUpToSixBySix)
{
  std::mt19937 rng (61);
  for (int rows = 1; rows <= 6; ++rows)
    for (int columns = 1; columns <= 6; ++columns)
      for (const UnmatchedCosts &unmatched : unmatchedCostCases ())
        for (int m = 0; m < 3; ++m)
        {
          const RowMajorMatrixXf cost = rectangularCosts (rows, columns, rng, m == 0 ? fewLevels : uniformUnit);
          std::vector<int> assignment;
          const double total = solveAndCheck (cost, unmatched, assignment);
          const double best = bruteForceMinimum (cost, unmatched);
          ASSERT_NEAR (total, best, 1e-9 * (1. + std::abs (best)))
              << rows << "×" << columns << ", unmatched row " << unmatched.row << ", column " << unmatched.column;
        }
}

TEST (UnbalancedAssignment, MatchesEveryRowOfAShortMatrixWhenLeftoversCannotBeChosen)
{
  std::mt19937 rng (5);
  const RowMajorMatrixXf cost = rectangularCosts (3, 7, rng, uniformUnit);
  std::vector<int> assignment;
  solveAndCheck (cost, UnmatchedCosts (), assignment);
  for (const int j : assignment)
    EXPECT_GE (j, 0);
}

TEST (UnbalancedAssignment, LeavesOutPairsDearerThanTheirUnmatchedCosts)
{
  // Row 1 costs at least 5 wherever it goes, more than leaving it and a column out (1 + 1).
  RowMajorMatrixXf cost (2, 3);
  cost << 0.1f, 4.f, 4.f, 5.f, 6.f, 7.f;
  std::vector<int> assignment;
  const double total = solveAndCheck (cost, UnmatchedCosts{1.f, 1.f}, assignment);
  EXPECT_EQ (assignment, (std::vector<int>{0, -1}));
  EXPECT_NEAR (total, 0.1 + 1. + 2. * 1., 1e-6);
}

TEST (UnbalancedAssignment, SquareWithInfiniteCostsIsTheLinearAssignment)
{
  std::mt19937 rng (8);
  for (int m = 0; m < 10; ++m)
  {
    const RowMajorMatrixXf cost = randomCosts (40, rng, uniformUnit);
    std::vector<int> unbalanced, square;
    const double total = solveAndCheck (cost, UnmatchedCosts (), unbalanced);
    const double square_total = assignment_test::solveAndCheck (cost, square);
    EXPECT_NEAR (total, square_total, 1e-9 * square_total);
    EXPECT_TRUE (isPermutation (unbalanced, 40));
  }
}

TEST (UnbalancedAssignment, RefusesNegativeOrNaNUnmatchedCostsAndEmptyMatrices)
{
  std::mt19937 rng (2);
  const RowMajorMatrixXf cost = rectangularCosts (2, 3, rng, uniformUnit);
  for (const UnmatchedCosts &bad : {UnmatchedCosts{-1.f, 0.f}, UnmatchedCosts{0.f, std::nanf ("")}})
  {
    std::vector<int> assignment{7};
    double total = 42.;
    std::string error;
    EXPECT_FALSE (solveUnbalancedAssignment (cost, bad, assignment, total, error));
    EXPECT_NE (error.find ("unmatched"), std::string::npos) << error;
    EXPECT_EQ (assignment, std::vector<int>{7});
    EXPECT_EQ (total, 42.);
  }
  std::vector<int> assignment{7};
  double total = 42.;
  std::string error;
  EXPECT_FALSE (solveUnbalancedAssignment (RowMajorMatrixXf (0, 3), UnmatchedCosts (), assignment, total, error));
  EXPECT_NE (error.find ("empty"), std::string::npos) << error;
  EXPECT_EQ (assignment, std::vector<int>{7});
  EXPECT_EQ (total, 42.);
}
