// BM_ChiSquareCostMatrix/<block bytes>: the χ² cost matrix of BM_Match/256's signature pair (48
// columns) by the kernel compiled for one instruction set (16 the baseline, 32 AVX2, 64 AVX-512),
// a set the processor lacks reported as skipped; BM_ChiSquareCostMatrixPlain: the plain loop, one
// chiSquareDistance per pair, which GCC does not vectorise (a float sum keeps its order).
#include "benchmark_cases.h"

#include "../src/chi_square_kernels.h"

#include <pcl_isomatch/chi_square_distance.h>

#include <benchmark/benchmark.h>

#include <cstring>
#include <string>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
constexpr int kRows = 256;

void
plainCostMatrix (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, RowMajorMatrixXf &cost)
{
  cost.resize (x.rows (), y.rows ());
  for (Eigen::Index i = 0; i < x.rows (); ++i)
    for (Eigen::Index j = 0; j < y.rows (); ++j)
      cost (i, j) = chiSquareDistance (x.row (i).data (), y.row (j).data (), static_cast<int> (x.cols ()));
}

bool
signaturePair (benchmark::State &state, BenchmarkInputs &inputs, const RowMajorMatrixXf *&x, const RowMajorMatrixXf *&y)
{
  std::string error;
  if (inputs.matchSignatures (kRows, false, x, y, error))
    return true;
  state.SkipWithError (error.c_str ());
  return false;
}

void
setCounters (benchmark::State &state, const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
             const RowMajorMatrixXf &cost)
{
  RowMajorMatrixXf plain;
  plainCostMatrix (x, y, plain);
  state.counters["rows"] = static_cast<double> (x.rows ());
  state.counters["columns"] = static_cast<double> (x.cols ());
  state.counters["same_bits"] =
      std::memcmp (cost.data (), plain.data (), sizeof (float) * static_cast<std::size_t> (plain.size ())) == 0 ? 1 : 0;
}
} // namespace

void
registerCostMatrixBenchmarks (BenchmarkInputs &inputs)
{
  for (const detail::InstructionSet set : detail::compiledInstructionSets ())
    benchmark::RegisterBenchmark (("BM_ChiSquareCostMatrix/" + std::to_string (static_cast<int> (set))).c_str (),
                                  [&inputs, set] (benchmark::State &state) {
                                    if (!detail::processorRuns (set))
                                    {
                                      state.SkipWithError ("skipped: this processor lacks the instruction set");
                                      return;
                                    }
                                    const RowMajorMatrixXf *x = nullptr, *y = nullptr;
                                    if (!signaturePair (state, inputs, x, y))
                                      return;
                                    detail::ChiSquareScratch scratch;
                                    RowMajorMatrixXf cost;
                                    for (auto _ : state)
                                    {
                                      detail::chiSquareCostMatrix (set, *x, *y, scratch, cost);
                                      benchmark::DoNotOptimize (cost.data ());
                                    }
                                    setCounters (state, *x, *y, cost);
                                  })
        ->Unit (benchmark::kMicrosecond);
  benchmark::RegisterBenchmark ("BM_ChiSquareCostMatrixPlain", [&inputs] (benchmark::State &state) {
    const RowMajorMatrixXf *x = nullptr, *y = nullptr;
    if (!signaturePair (state, inputs, x, y))
      return;
    RowMajorMatrixXf cost;
    for (auto _ : state)
    {
      plainCostMatrix (*x, *y, cost);
      benchmark::DoNotOptimize (cost.data ());
    }
    setCounters (state, *x, *y, cost);
  })->Unit (benchmark::kMicrosecond);
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
