#include <pcl_isomatch/chi_square_distance.h>

#include "chi_square_kernels.h"

#include <cassert>
#include <vector>

namespace pcl
{
namespace isomatch
{
float
chiSquareDistance (const float *a, const float *b, int bins)
{
  float sum = 0.f;
  for (int k = 0; k < bins; ++k)
    sum += detail::chiSquareTerm (a[k], b[k]);
  return 0.5f * sum;
}

void
detail::chiSquareCostMatrix (InstructionSet set, const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
                             ChiSquareScratch &scratch, RowMajorMatrixXf &cost)
{
  assert (x.cols () == y.cols ());
  const auto rows = static_cast<int> (x.rows ());
  const auto columns = static_cast<int> (y.rows ());
  const auto bins = static_cast<int> (x.cols ());

  groupByBinValue (x.data (), rows, bins, scratch.x_groups);
  // y transposed (bin-major), so that bin k of every y row is one contiguous run.
  scratch.y_by_bin.resize (static_cast<std::size_t> (bins) * columns);
  for (int j = 0; j < columns; ++j)
    for (int k = 0; k < bins; ++k)
      scratch.y_by_bin[static_cast<std::size_t> (k) * columns + j] = y (j, k);

  cost.resize (rows, columns);
  chiSquareKernels (set).cost_matrix (scratch.x_groups, scratch.y_by_bin.data (), columns, cost.data (), scratch.terms);
}

void
chiSquareCostMatrix (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, RowMajorMatrixXf &cost)
{
  thread_local detail::ChiSquareScratch scratch;
  detail::chiSquareCostMatrix (detail::bestInstructionSet (), x, y, scratch, cost);
}

RowMajorMatrixXf
chiSquareCostMatrix (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y)
{
  RowMajorMatrixXf cost;
  chiSquareCostMatrix (x, y, cost);
  return cost;
}
} // namespace isomatch
} // namespace pcl
