#pragma once

#include "vector_blocks.h"

#include <pcl_isomatch/row_major_matrix.h>

#include <vector>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** One term of eq. 3 without the ½. A bin pair with a + b = 0 (two empty bins) yields an
  * exact 0, computed as 0 / 1 instead of by a branch, so that the same formula runs lane-wise.
  * For a + b ≠ 0 the masks multiply by 1 and add 0, so the value is exactly
  * (a − b)² / (a + b). */
inline float
chiSquareTerm (float a, float b)
{
  const float sum = a + b;
  const float difference = a - b;
  const float compared = static_cast<float> (sum != 0.f);
  return difference * difference * compared / (sum + (1.f - compared));
}

/** The rows of a signature grouped, bin by bin, by their exact value. Rows with the same value
  * in a bin share their χ² term against any other histogram, so a cost matrix needs one division
  * per group and column rather than per row and column: histograms of normalised counts take
  * few distinct values (about 30 per bin for N = 256). */
struct BinGroups
{
  int rows = 0;
  int bins = 0;
  /** The value of each group and the bin it belongs to. */
  std::vector<float> value;
  std::vector<int> bin;
  /** row_group[i * bins + k] is the group of row i in bin k. */
  std::vector<int> row_group;
};

/** Groups the rows of a rows × bins row-major signature by their value in each bin. */
void
groupByBinValue (const float *signature, int rows, int bins, BinGroups &groups);

/** The χ² cost matrix kernel, compiled for one instruction set; every set gives the same bits. */
struct ChiSquareKernels
{
  /** cost[i * columns + j] = chiSquareDistance (x_i, y_j) for every row i of x and j < columns,
    * from the groups of x and y stored bin by bin: y_by_bin[k * columns + j] = y (j, k).
    * \a terms is working memory, resized as needed. */
  void (*cost_matrix) (const BinGroups &x, const float *y_by_bin, int columns, float *cost, std::vector<float> &terms);
};

/** The working memory of one cost matrix, kept between matrices so that a loop of them (a
  * retrieval run makes thousands) does not allocate: on some machines the page faults of
  * fresh memory cost more than the matrix itself. */
struct ChiSquareScratch
{
  BinGroups x_groups;
  std::vector<float> y_by_bin;
  std::vector<float> terms;
};

/** The kernel compiled for \a set; \a set must be one of supportedInstructionSets (). */
const ChiSquareKernels &
chiSquareKernels (InstructionSet set);

/** chiSquareCostMatrix (x, y, cost) by the kernel of \a set, in \a scratch's memory. */
void
chiSquareCostMatrix (InstructionSet set, const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
                     ChiSquareScratch &scratch, RowMajorMatrixXf &cost);
} // namespace detail
} // namespace isomatch
} // namespace pcl
