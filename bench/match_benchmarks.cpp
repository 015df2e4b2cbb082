// BM_Match, BM_MatchPaper and BM_Assignment: one signature pair of N rows, matched again and again.
#include "benchmark_cases.h"

#include <pcl_isomatch/chi_square_distance.h>
#include <pcl_isomatch/linear_assignment.h>
#include <pcl_isomatch/signature_matching.h>

#include <benchmark/benchmark.h>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
void
matchBenchmark (benchmark::State &state, BenchmarkInputs &inputs, bool paper_variant)
{
  const RowMajorMatrixXf *x = nullptr, *y = nullptr;
  std::string error;
  if (!inputs.matchSignatures (static_cast<int> (state.range (0)), paper_variant, x, y, error))
  {
    state.SkipWithError (error.c_str ());
    return;
  }
  SignatureMatch match;
  for (auto _ : state)
  {
    if (!pcl::isomatch::matchSignatures (*x, *y, match, error))
    {
      state.SkipWithError (error.c_str ());
      break;
    }
    // Whole objects only: Google Benchmark 1.7.1's DoNotOptimize on a lone double ("+m,r") lets
    // GCC 12 lose the value (the reported δh came out as a denormal).
    benchmark::DoNotOptimize (match);
  }
  state.counters["dissimilarity"] = match.dissimilarity;
  // The χ² costs run over every column of a row: the B bins and any extras of the variant.
  state.counters["columns"] = static_cast<double> (x->cols ());
}

void
assignmentBenchmark (benchmark::State &state, BenchmarkInputs &inputs)
{
  const RowMajorMatrixXf *x = nullptr, *y = nullptr;
  std::string error;
  if (!inputs.matchSignatures (static_cast<int> (state.range (0)), false, x, y, error))
  {
    state.SkipWithError (error.c_str ());
    return;
  }
  const RowMajorMatrixXf cost = chiSquareCostMatrix (*x, *y);
  std::vector<int> row_to_column;
  double total = 0;
  for (auto _ : state)
  {
    if (!solveLinearAssignment (cost, row_to_column, total, error))
    {
      state.SkipWithError (error.c_str ());
      break;
    }
    benchmark::DoNotOptimize (row_to_column);
  }
  state.counters["total_cost"] = total;
}
} // namespace

void
registerMatchBenchmarks (BenchmarkInputs &inputs)
{
  auto *match = benchmark::RegisterBenchmark (
      "BM_Match", [&inputs] (benchmark::State &state) { matchBenchmark (state, inputs, false); });
  // The paper's rows: B columns, the width the match target is set at.
  auto *match_paper = benchmark::RegisterBenchmark (
      "BM_MatchPaper", [&inputs] (benchmark::State &state) { matchBenchmark (state, inputs, true); });
  auto *assignment = benchmark::RegisterBenchmark (
      "BM_Assignment", [&inputs] (benchmark::State &state) { assignmentBenchmark (state, inputs); });
  for (const int n : kMatchSizes)
  {
    match->Arg (n);
    match_paper->Arg (n);
    assignment->Arg (n);
  }
  // Process CPU time, so the comparison with SciPy stays fair should the matching use threads.
  match->Unit (benchmark::kMicrosecond)->MeasureProcessCPUTime ();
  match_paper->Unit (benchmark::kMicrosecond)->MeasureProcessCPUTime ();
  assignment->Unit (benchmark::kMicrosecond)->MeasureProcessCPUTime ();
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
