#include "assignment_test_costs.h"
#include "instruction_set_test.h"

#include "../src/assignment_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using pcl::isomatch::RowMajorMatrixXf;
using pcl::isomatch::solveLinearAssignment;
using namespace assignment_test;

namespace
{
/** The minimum over all n! assignments, each summed in double in row order. */
double
bruteForceMinimum (const RowMajorMatrixXf &cost)
{
  std::vector<int> permutation (static_cast<std::size_t> (cost.rows ()));
  std::iota (permutation.begin (), permutation.end (), 0);
  double best = std::numeric_limits<double>::infinity ();
  do
    best = std::min (best, sumOfAssignment (cost, permutation));
  while (std::next_permutation (permutation.begin (), permutation.end ()));
  return best;
}

} // namespace

TEST (LinearAssignment, EqualsBruteForceOnSmallMatrices)
{
  std::mt19937 rng (2016);
  const std::vector<std::pair<const char *, std::function<float (std::mt19937 &)>>> kinds = {
      {"uniform", uniformUnit}, {"few levels", fewLevels}, {"integers", integerUpTo1000}, {"wide range", wideRange}};
  for (int n = 1; n <= 8; ++n)
    for (const auto &kind : kinds)
    {
      const int matrices = n <= 6 ? 500 : (n == 7 ? 250 : 100);
      for (int m = 0; m < matrices; ++m)
      {
        const RowMajorMatrixXf cost = randomCosts (n, rng, kind.second);
        std::vector<int> assignment;
        const double total = solveAndCheck (cost, assignment);
        const double best = bruteForceMinimum (cost);
        // Two optimal assignments may differ in the last bit of their double sums.
        ASSERT_NEAR (total, best, 1e-12 * (1. + std::abs (best)))
            << kind.first << " costs, n = " << n << ", matrix " << m;
      }
    }
}

TEST (LinearAssignment, EqualsBruteForceOnStructuredMatrices)
{
  // Identical rows, identical columns, rank one, all equal: degenerate cases for the
  // auction warm start (every bid ties, and prices war over the same columns).
  std::mt19937 rng (7);
  for (int n = 2; n <= 8; ++n)
    for (int m = 0; m < 30; ++m)
    {
      std::vector<float> a (static_cast<std::size_t> (n)), b (static_cast<std::size_t> (n));
      for (int k = 0; k < n; ++k)
      {
        a[static_cast<std::size_t> (k)] = fewLevels (rng);
        b[static_cast<std::size_t> (k)] = uniformUnit (rng);
      }
      RowMajorMatrixXf same_rows (n, n), same_columns (n, n), rank_one (n, n), constant (n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          same_rows (i, j) = b[static_cast<std::size_t> (j)];
          same_columns (i, j) = b[static_cast<std::size_t> (i)];
          rank_one (i, j) = a[static_cast<std::size_t> (i)] * b[static_cast<std::size_t> (j)];
          constant (i, j) = 2.5f;
        }
      for (const RowMajorMatrixXf *cost : {&same_rows, &same_columns, &rank_one, &constant})
      {
        std::vector<int> assignment;
        const double total = solveAndCheck (*cost, assignment);
        const double best = bruteForceMinimum (*cost);
        ASSERT_NEAR (total, best, 1e-12 * (1. + std::abs (best))) << "n = " << n;
      }
    }
}

TEST (LinearAssignment, FindsANonFiniteCostAnywhere)
{
  // The finiteness check is vectorised: a bad value in any block or in the tail is found.
  const float bad_values[] = {std::numeric_limits<float>::quiet_NaN (), std::numeric_limits<float>::infinity (),
                              -std::numeric_limits<float>::infinity ()};
  std::mt19937 rng (17);
  for (const int n : {1, 3, 5, 9})
    for (int position = 0; position < n * n; ++position)
    {
      RowMajorMatrixXf cost = randomCosts (n, rng, uniformUnit);
      cost (position / n, position % n) = bad_values[position % 3];
      std::vector<int> assignment;
      double total = 0.;
      std::string error;
      EXPECT_FALSE (solveLinearAssignment (cost, assignment, total, error));
      const std::string where = "(" + std::to_string (position / n) + ", " + std::to_string (position % n) + ")";
      EXPECT_NE (error.find (where), std::string::npos) << error;
    }
}

class LinearAssignmentKernels : public EveryInstructionSet
{};
PCL_ISOMATCH_ON_EVERY_INSTRUCTION_SET (LinearAssignmentKernels);

TEST_P (LinearAssignmentKernels, EqualScalarLoops)
{
  // The solver's vectorised inner loops against plain loops, on rows of every length up to a
  // few blocks (block tails) and with few distinct values (ties, where the lowest column must
  // win). Equal results on every instruction set make the solver's result independent of it.
  using namespace pcl::isomatch::detail;
  const double inf = std::numeric_limits<double>::infinity ();
  const InstructionSet set = GetParam ();
  const AssignmentKernels &kernels = assignmentKernels (set);
  std::mt19937 rng (static_cast<unsigned> (set));
  for (int m = 0; m < 3000; ++m)
  {
    const int n = 1 + m % 70;
    std::vector<float> row (n), other_row (n), price (n);
    std::vector<double> potential (n), open (n);
    std::vector<std::int64_t> predecessor (n), order (n);
    for (int j = 0; j < n; ++j)
    {
      row[j] = 0.25f * static_cast<float> (rng () % 8);
      other_row[j] = 0.25f * static_cast<float> (rng () % 8);
      price[j] = 0.125f * static_cast<float> (rng () % 4);
      potential[j] = rng () % 5 == 0 ? -inf : price[j]; // −inf marks a settled column
      open[j] = rng () % 3 == 0 ? inf : 0.25 * static_cast<double> (rng () % 8);
      predecessor[j] = static_cast<std::int64_t> (rng () % 100);
      order[j] = rng () % 2 == 0 ? j - n : j; // as the solver ranks free and assigned columns
    }

    const auto cheapestTwoOf = [&price, n] (const std::vector<float> &values) {
      CheapestTwo best{std::numeric_limits<float>::infinity (), std::numeric_limits<float>::infinity (), -1};
      for (int j = 0; j < n; ++j)
      {
        const float h = values[j] - price[j];
        if (h < best.first)
          best = {h, best.first, j};
        else if (h < best.second)
          best.second = h;
      }
      return best;
    };
    double smallest = inf;
    for (int j = 0; j < n; ++j)
      smallest = std::min (smallest, row[j] - potential[j]);
    const std::string where = "n = " + std::to_string (n);
    const CheapestTwo expected = cheapestTwoOf (row), other_expected = cheapestTwoOf (other_row);
    const CheapestTwo two = kernels.cheapest_two (row.data (), price.data (), n);
    ASSERT_EQ (two.first, expected.first) << where;
    ASSERT_EQ (two.second, expected.second) << where;
    ASSERT_EQ (two.column, expected.column) << where;
    CheapestTwo pair[2];
    kernels.cheapest_two_of_pair (other_row.data (), row.data (), price.data (), n, pair);
    for (const auto &[found, wanted] : {std::pair (pair[0], other_expected), std::pair (pair[1], expected)})
    {
      ASSERT_EQ (found.first, wanted.first) << where;
      ASSERT_EQ (found.second, wanted.second) << where;
      ASSERT_EQ (found.column, wanted.column) << where;
    }
    ASSERT_EQ (kernels.smallest_reduced_cost (row.data (), potential.data (), n), smallest) << where;

    const double offset = 0.125 * static_cast<double> (rng () % 3);
    std::vector<double> expected_open = open;
    std::vector<std::int64_t> expected_predecessor = predecessor;
    double nearest = inf;
    std::int64_t nearest_order = std::numeric_limits<std::int64_t>::max ();
    for (int j = 0; j < n; ++j)
    {
      const double candidate = row[j] - potential[j] - offset;
      if (candidate < expected_open[j])
      {
        expected_open[j] = candidate;
        expected_predecessor[j] = 42;
      }
      if (expected_open[j] < nearest || (expected_open[j] == nearest && order[j] < nearest_order))
      {
        nearest = expected_open[j];
        nearest_order = order[j];
      }
    }
    const Nearest found = kernels.relax_and_find_nearest (row.data (), potential.data (), offset, 42, order.data (),
                                                          open.data (), predecessor.data (), n);
    ASSERT_EQ (found.distance, nearest) << where;
    if (nearest < inf)
    {
      ASSERT_EQ (found.order, nearest_order) << where;
    }
    ASSERT_EQ (open, expected_open) << where;
    ASSERT_EQ (predecessor, expected_predecessor) << where;
  }
}

TEST (LinearAssignment, RejectsEmptyNonSquareAndNonFiniteMatrices)
{
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const float inf = std::numeric_limits<float>::infinity ();
  RowMajorMatrixXf with_nan = RowMajorMatrixXf::Ones (4, 4), with_inf = RowMajorMatrixXf::Ones (4, 4),
                   with_minus_inf = RowMajorMatrixXf::Ones (4, 4);
  with_nan (2, 1) = nan;
  with_inf (0, 3) = inf;
  with_minus_inf (3, 0) = -inf;
  const std::vector<std::pair<RowMajorMatrixXf, std::string>> bad = {{RowMajorMatrixXf (0, 0), "empty"},
                                                                     {RowMajorMatrixXf::Ones (3, 4), "3×4"},
                                                                     {RowMajorMatrixXf::Ones (4, 3), "square"},
                                                                     {with_nan, "(2, 1)"},
                                                                     {with_inf, "(0, 3)"},
                                                                     {with_minus_inf, "(3, 0)"}};
  for (const auto &test : bad)
  {
    std::vector<int> assignment = {7, 7};
    double total = 42.;
    std::string error;
    EXPECT_FALSE (solveLinearAssignment (test.first, assignment, total, error));
    EXPECT_NE (error.find (test.second), std::string::npos) << error;
    // The outputs are left untouched.
    EXPECT_EQ (assignment, std::vector<int> ({7, 7}));
    EXPECT_EQ (total, 42.);
  }
}
