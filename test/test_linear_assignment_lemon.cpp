// The assignment solvers (square and unbalanced) against LEMON's network simplex, the oracle for
// matrices too large for brute force. Built only when LEMON is installed (test/CMakeLists.txt).
#include "assignment_test_costs.h"

#include <pcl_isomatch/unbalanced_assignment.h>

#include <gtest/gtest.h>

#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>

#include <random>
#include <thread>
#include <vector>

using pcl::isomatch::RowMajorMatrixXf;
using pcl::isomatch::solveLinearAssignment;
using namespace assignment_test;

namespace
{
/** The optimal assignment by LEMON's network simplex: a min-cost flow of one unit from each
  * row node to the column nodes. Cost is double for float costs, long long for integer ones. */
template <typename Cost>
std::vector<int>
lemonAssignment (const RowMajorMatrixXf &cost)
{
  const int n = static_cast<int> (cost.rows ());
  lemon::SmartDigraph graph;
  graph.reserveNode (2 * n);
  graph.reserveArc (n * n);
  std::vector<lemon::SmartDigraph::Node> rows, columns;
  for (int i = 0; i < n; ++i)
    rows.push_back (graph.addNode ());
  for (int j = 0; j < n; ++j)
    columns.push_back (graph.addNode ());
  lemon::SmartDigraph::ArcMap<Cost> arc_cost (graph);
  lemon::SmartDigraph::NodeMap<int> supply (graph);
  for (int i = 0; i < n; ++i)
  {
    supply[rows[i]] = 1;
    supply[columns[i]] = -1;
    for (int j = 0; j < n; ++j)
      arc_cost[graph.addArc (rows[i], columns[j])] = static_cast<Cost> (cost (i, j));
  }
  lemon::NetworkSimplex<lemon::SmartDigraph, int, Cost> simplex (graph);
  simplex.costMap (arc_cost).supplyMap (supply);
  EXPECT_EQ (simplex.run (), simplex.OPTIMAL);

  std::vector<int> row_to_column (static_cast<std::size_t> (n), -1);
  for (lemon::SmartDigraph::ArcIt arc (graph); arc != lemon::INVALID; ++arc)
    if (simplex.flow (arc) > 0)
      row_to_column[static_cast<std::size_t> (graph.id (graph.source (arc)))] = graph.id (graph.target (arc)) - n;
  return row_to_column;
}

/** The optimal total of the unbalanced problem by network simplex: every row sends one unit, to
  * a column or to a node Z (left out, cost \a row_cost); every column receives one, from a row
  * or from Z (left out, cost \a column_cost); Z supplies C − R so that both counts balance. */
template <typename Cost>
Cost
lemonUnbalancedTotal (const RowMajorMatrixXf &cost, Cost row_cost, Cost column_cost)
{
  const int rows = static_cast<int> (cost.rows ()), columns = static_cast<int> (cost.cols ());
  lemon::SmartDigraph graph;
  std::vector<lemon::SmartDigraph::Node> row_nodes, column_nodes;
  for (int i = 0; i < rows; ++i)
    row_nodes.push_back (graph.addNode ());
  for (int j = 0; j < columns; ++j)
    column_nodes.push_back (graph.addNode ());
  const lemon::SmartDigraph::Node left_out = graph.addNode ();
  lemon::SmartDigraph::ArcMap<Cost> arc_cost (graph);
  lemon::SmartDigraph::NodeMap<int> supply (graph);
  supply[left_out] = columns - rows;
  for (int i = 0; i < rows; ++i)
  {
    supply[row_nodes[i]] = 1;
    arc_cost[graph.addArc (row_nodes[i], left_out)] = row_cost;
    for (int j = 0; j < columns; ++j)
      arc_cost[graph.addArc (row_nodes[i], column_nodes[j])] = static_cast<Cost> (cost (i, j));
  }
  for (int j = 0; j < columns; ++j)
  {
    supply[column_nodes[j]] = -1;
    arc_cost[graph.addArc (left_out, column_nodes[j])] = column_cost;
  }
  lemon::NetworkSimplex<lemon::SmartDigraph, int, Cost> simplex (graph);
  simplex.costMap (arc_cost).supplyMap (supply);
  EXPECT_EQ (simplex.run (), simplex.OPTIMAL);
  return simplex.totalCost ();
}

RowMajorMatrixXf
integerRectangle (int rows, int columns, std::mt19937 &rng)
{
  RowMajorMatrixXf cost (rows, columns);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j)
      cost (i, j) = integerUpTo1000 (rng);
  return cost;
}

double
solveUnbalanced (const RowMajorMatrixXf &cost, const pcl::isomatch::UnmatchedCosts &unmatched)
{
  std::vector<int> assignment;
  double total = -1.;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::solveUnbalancedAssignment (cost, unmatched, assignment, total, error)) << error;
  return total;
}
} // namespace

TEST (LinearAssignment, EqualsNetworkSimplexOnLargeFloatCosts)
{
  std::mt19937 rng (256);
  for (int m = 0; m < 20; ++m)
  {
    const RowMajorMatrixXf cost = m % 2 == 0 ? randomCosts (256, rng, uniformUnit) : chiSquareCosts (256, rng);
    std::vector<int> assignment;
    const double total = solveAndCheck (cost, assignment);
    const std::vector<int> oracle = lemonAssignment<double> (cost);
    ASSERT_TRUE (isPermutation (oracle, 256));
    const double best = sumOfAssignment (cost, oracle);
    EXPECT_NEAR (total, best, 1e-9 * best) << "matrix " << m;
  }
}

TEST (LinearAssignment, EqualsNetworkSimplexOnSignatureLikeChiSquareCosts)
{
  // Pairs of similar shapes (the hard case: many near-ties) and of different ones.
  std::mt19937 rng (4);
  const std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>> shapes = {{{1.f, 1.f}, {1.f, 1.f}},
                                                                           {{0.5f, 0.3f}, {0.5f, 0.3f}},
                                                                           {{0.8f, 0.2f}, {0.7f, 0.25f}},
                                                                           {{1.f, 1.f}, {0.4f, 0.1f}},
                                                                           {{0.6f, 0.6f}, {0.3f, 0.2f}}};
  for (const auto &[first, second] : shapes)
  {
    const RowMajorMatrixXf cost = pcl::isomatch::chiSquareCostMatrix (
        ellipsoidSignature (256, first[0], first[1], rng), ellipsoidSignature (256, second[0], second[1], rng));
    std::vector<int> assignment;
    const double total = solveAndCheck (cost, assignment);
    const std::vector<int> oracle = lemonAssignment<double> (cost);
    ASSERT_TRUE (isPermutation (oracle, 256));
    const double best = sumOfAssignment (cost, oracle);
    EXPECT_NEAR (total, best, 1e-9 * best) << first.transpose () << " vs " << second.transpose ();
  }
}

TEST (LinearAssignment, EqualsNetworkSimplexWhenTheAuctionRunsOutOfBids)
{
  // Rows that are (nearly) all alike wage one long price war over the same columns; the bid
  // budget cuts the auction off, and the exact phase starts from its last complete phase.
  std::mt19937 rng (11);
  for (const int n : {64, 256})
  {
    RowMajorMatrixXf alike (n, n), near_constant (n, n);
    std::vector<float> column_cost (static_cast<std::size_t> (n));
    for (float &value : column_cost)
      value = uniformUnit (rng);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
      {
        alike (i, j) = column_cost[static_cast<std::size_t> (j)] + (i == j ? 1e-4f : 0.f);
        near_constant (i, j) = 1.f + 1e-6f * static_cast<float> (rng () % 8);
      }
    for (const RowMajorMatrixXf *cost : {&alike, &near_constant})
    {
      std::vector<int> assignment;
      const double total = solveAndCheck (*cost, assignment);
      const double best = sumOfAssignment (*cost, lemonAssignment<double> (*cost));
      EXPECT_NEAR (total, best, 1e-12 * best) << "n = " << n;
    }
  }
}

TEST (LinearAssignment, EqualsNetworkSimplexOnIntegerCosts)
{
  // Integer-valued float costs are solved exactly: the totals must be equal, not just close.
  std::mt19937 rng (1000);
  for (const int n : {50, 129, 256})
    for (const auto draw : {fewLevels, integerUpTo1000})
    {
      const RowMajorMatrixXf cost = randomCosts (n, rng, draw);
      std::vector<int> assignment;
      const double total = solveAndCheck (cost, assignment);
      const std::vector<int> oracle = lemonAssignment<long long> (cost);
      ASSERT_TRUE (isPermutation (oracle, n));
      EXPECT_EQ (total, sumOfAssignment (cost, oracle)) << "n = " << n;
    }
}

TEST (LinearAssignment, EqualsNetworkSimplexOnAdversarialIntegerCosts)
{
  // c(i, j) = i·j and (i·j) mod n: structured matrices with long price wars and many ties.
  for (const int n : {64, 200})
  {
    RowMajorMatrixXf product (n, n), modular (n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
      {
        product (i, j) = static_cast<float> (i * j);
        modular (i, j) = static_cast<float> ((i * j) % n);
      }
    for (const RowMajorMatrixXf *cost : {&product, &modular})
    {
      std::vector<int> assignment;
      const double total = solveAndCheck (*cost, assignment);
      EXPECT_EQ (total, sumOfAssignment (*cost, lemonAssignment<long long> (*cost))) << "n = " << n;
    }
  }
}

TEST (LinearAssignment, ReusesItsWorkspaceAcrossSizesAndThreads)
{
  std::mt19937 rng (99);
  std::vector<RowMajorMatrixXf> costs;
  for (const int n : {256, 3, 100, 1, 256, 17})
    costs.push_back (randomCosts (n, rng, integerUpTo1000));
  std::vector<double> expected;
  for (const RowMajorMatrixXf &cost : costs)
  {
    std::vector<int> assignment;
    expected.push_back (solveAndCheck (cost, assignment));
    EXPECT_EQ (expected.back (), sumOfAssignment (cost, lemonAssignment<long long> (cost)));
  }
  // Two threads solving the same sequence concurrently reach the same totals.
  std::vector<double> totals[2];
  auto solve_all = [&costs] (std::vector<double> &out) {
    for (int repeat = 0; repeat < 3; ++repeat)
      for (const RowMajorMatrixXf &cost : costs)
      {
        std::vector<int> assignment;
        double total = 0.;
        std::string error;
        out.push_back (solveLinearAssignment (cost, assignment, total, error) ? total : -1.);
      }
  };
  std::thread first (solve_all, std::ref (totals[0]));
  std::thread second (solve_all, std::ref (totals[1]));
  first.join ();
  second.join ();
  for (const auto &thread_totals : totals)
    for (std::size_t k = 0; k < thread_totals.size (); ++k)
      EXPECT_EQ (thread_totals[k], expected[k % expected.size ()]);
}

TEST (UnbalancedAssignment, EqualsNetworkSimplexWithFiniteUnmatchedCosts)
{
  // Integer costs and unmatched costs: the totals must be equal. Unmatched costs from below the
  // typical pair to above every pair, so that anything from no pair to every pair is optimal.
  std::mt19937 rng (404);
  for (const auto &[rows, columns] : {std::pair{60, 200}, std::pair{200, 60}, std::pair{150, 256}})
    for (const int row_cost : {0, 40, 300, 1001})
      for (const int column_cost : {0, 120})
      {
        const RowMajorMatrixXf cost = integerRectangle (rows, columns, rng);
        const pcl::isomatch::UnmatchedCosts unmatched{static_cast<float> (row_cost), static_cast<float> (column_cost)};
        EXPECT_EQ (solveUnbalanced (cost, unmatched),
                   static_cast<double> (lemonUnbalancedTotal<long long> (cost, row_cost, column_cost)))
            << rows << "×" << columns << ", unmatched row " << row_cost << ", column " << column_cost;
      }
}

TEST (UnbalancedAssignment, EqualsNetworkSimplexWhenAsManyPairsAsPossibleAreMatched)
{
  // A leftover dearer than any matching makes the network simplex match min (R, C) pairs; the
  // leftovers the sizes force are then subtracted, as the solver does not charge them.
  std::mt19937 rng (405);
  constexpr long long forbidding = 1000LL * 256 * 2 + 1;
  for (const auto &[rows, columns] : {std::pair{70, 256}, std::pair{256, 70}, std::pair{1, 90}})
  {
    const RowMajorMatrixXf cost = integerRectangle (rows, columns, rng);
    const long long forced = forbidding * std::abs (columns - rows);
    EXPECT_EQ (solveUnbalanced (cost, pcl::isomatch::UnmatchedCosts ()),
               static_cast<double> (lemonUnbalancedTotal<long long> (cost, forbidding, forbidding) - forced))
        << rows << "×" << columns;
  }
}

TEST (UnbalancedAssignment, EqualsNetworkSimplexOnChiSquareCostsOfViewAndModel)
{
  // A view's fewer rows against a model's: χ² costs, rows left out at a typical pair's cost.
  std::mt19937 rng (406);
  for (int m = 0; m < 6; ++m)
  {
    const RowMajorMatrixXf view = ellipsoidSignature (90, 1.f, 0.6f, rng);
    const RowMajorMatrixXf model = ellipsoidSignature (256, 1.f, m % 2 == 0 ? 0.6f : 0.3f, rng);
    const RowMajorMatrixXf cost = pcl::isomatch::chiSquareCostMatrix (view, model);
    const float row_cost = m < 3 ? 0.05f : std::numeric_limits<float>::infinity ();
    // With every row matched (m ≥ 3) a row left out is only dearer, so 10⁶ stands for ∞.
    const double best = lemonUnbalancedTotal<double> (cost, m < 3 ? row_cost : 1e6, 0.);
    const double total = solveUnbalanced (cost, pcl::isomatch::UnmatchedCosts{row_cost, 0.f});
    EXPECT_NEAR (total, best, 1e-9 * (1. + best)) << "matrix " << m;
  }
}
