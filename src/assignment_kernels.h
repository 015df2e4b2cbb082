#pragma once

#include "vector_blocks.h"

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** The two smallest values of row[j] − price[j]: \a first, at the lowest such column
  * \a column, and \a second, the smallest over all other columns (equal to first on a tie). */
struct CheapestTwo
{
  float first;
  float second;
  int column;
};

/** The smallest open distance, and the lowest order among the columns that hold it. */
struct Nearest
{
  double distance;
  std::int64_t order;
};

/** The inner loops of solveLinearAssignment, compiled for one instruction set. Each returns
  * exact minima and breaks ties by the lowest column (or order), so every instruction set gives
  * the same result bit for bit. */
struct AssignmentKernels
{
  /** The cheapest two of row[j] − price[j] over the columns j < n, in float. */
  CheapestTwo (*cheapest_two) (const float *row, const float *price, int n);

  /** cheapest_two of two rows, best[0] for row_a and best[1] for row_b, in one pass. */
  void (*cheapest_two_of_pair) (const float *row_a, const float *row_b, const float *price, int n, CheapestTwo *best);

  /** min_j row[j] − potential[j] over the columns j < n, in double. */
  double (*smallest_reduced_cost) (const float *row, const double *potential, int n);

  /** One step of Dijkstra's search from row i: for every column j < n,
    * open[j] = min (open[j], row[j] − open_potential[j] − offset) in double, and
    * predecessor[j] = i where that is smaller; returns the smallest open[j] afterwards and,
    * among the columns that hold it, the lowest order[j] (distinct per column). */
  Nearest (*relax_and_find_nearest) (const float *row, const double *open_potential, double offset, int i,
                                     const std::int64_t *order, double *open, std::int64_t *predecessor, int n);
};

/** The kernels compiled for \a set; \a set must be one of supportedInstructionSets (). */
const AssignmentKernels &
assignmentKernels (InstructionSet set);
} // namespace detail
} // namespace isomatch
} // namespace pcl
