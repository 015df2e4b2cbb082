// BM_Retrieval: the all-against-all dissimilarity matrix of a collection, from cached signatures.
#include "benchmark_cases.h"

#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval.h>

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
retrievalBenchmark (benchmark::State &state, BenchmarkInputs &inputs)
{
  const std::vector<RowMajorMatrixXf> *signatures = nullptr;
  const std::vector<std::string> *names = nullptr;
  std::string error;
  if (!inputs.collectionSignatures (signatures, names, error))
  {
    state.SkipWithError (error.c_str ());
    return;
  }
  Eigen::MatrixXd dissimilarity;
  for (auto _ : state)
  {
    if (!computeDissimilarityMatrix (*signatures, 0, dissimilarity, error))
    {
      state.SkipWithError (error.c_str ());
      break;
    }
    benchmark::DoNotOptimize (dissimilarity.data ());
  }
  if (state.error_occurred ())
    return;

  const double shapes = static_cast<double> (signatures->size ());
  state.counters["shapes"] = shapes;
  state.counters["pairs"] = shapes * (shapes - 1) / 2;
  // The scores show that a faster matching still ranks the shapes as before.
  std::vector<std::string> labels;
  for (const auto &name : *names)
    labels.push_back (classFromFileName (name));
  RetrievalScores scores;
  if (evaluateRetrieval (dissimilarity, labels, scores, error))
  {
    state.counters["nearest_neighbour"] = scores.nearest_neighbour;
    state.counters["first_tier"] = scores.first_tier;
    state.counters["second_tier"] = scores.second_tier;
  }
}
} // namespace

bool
registerRetrievalBenchmark (BenchmarkInputs &inputs)
{
  if (!inputs.hasData ())
    return false;
  benchmark::RegisterBenchmark ("BM_Retrieval",
                                [&inputs] (benchmark::State &state) { retrievalBenchmark (state, inputs); })
      ->Unit (benchmark::kMillisecond)
      ->UseRealTime ()
      ->MeasureProcessCPUTime ();
  return true;
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
