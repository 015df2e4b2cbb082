// BM_Signature and BM_SignatureReferencePoints: the whole signature of a sampled surface.
#include "benchmark_cases.h"
#include "process_memory.h"

#include <pcl_isomatch/signature_pipeline.h>

#include <benchmark/benchmark.h>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
const std::vector<int> kSignaturePoints = {10000, 30000, 100000, 200000, 400000};
const std::vector<int> kSignatureReferencePoints = {64, 128, 256, 512, 1024};
constexpr int kPointsOfReferencePointScaling = 30000;
constexpr int kReferencePointsOfPointScaling = 256;

void
signatureBenchmark (benchmark::State &state, BenchmarkInputs &inputs, int points, int reference_points,
                    std::size_t max_graph_points)
{
  // Sampled afresh for every case, so the memory counters see only this case's surface.
  pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
  std::string error;
  if (!inputs.sampleShape (inputs.signatureShape (), static_cast<std::size_t> (points), *surface, error))
  {
    state.SkipWithError (error.c_str ());
    return;
  }
  SignatureParameters parameters;
  parameters.reference_points = reference_points;
  parameters.bins = BenchmarkInputs::kBins;
  parameters.max_graph_points = max_graph_points;

  resetPeakResidentMemory ();
  const double resident_before = residentMegabytes ();
  double esig_seconds = 0, fps_seconds = 0, histogram_seconds = 0;
  SignatureResult result;
  for (auto _ : state)
  {
    if (!computeSignature (surface, parameters, result, error))
    {
      state.SkipWithError (error.c_str ());
      break;
    }
    esig_seconds += result.esig_seconds;
    fps_seconds += result.fps_seconds;
    histogram_seconds += result.histogram_seconds;
  }
  const double peak = peakResidentMegabytes ();

  state.counters["points"] = static_cast<double> (surface->size ());
  state.counters["reference_points"] = reference_points;
  state.counters["graph_points"] = static_cast<double> (result.graph_vertices);
  state.counters["graph_edges"] = static_cast<double> (result.graph_edges);
  state.counters["esig_s"] = benchmark::Counter (esig_seconds, benchmark::Counter::kAvgIterations);
  state.counters["fps_gdm_s"] = benchmark::Counter (fps_seconds, benchmark::Counter::kAvgIterations);
  state.counters["histograms_s"] = benchmark::Counter (histogram_seconds, benchmark::Counter::kAvgIterations);
  // The process's peak while the signatures were computed (surface and program included), and
  // how far it rose above the resident size before the first one.
  state.counters["peak_rss_MB"] = peak;
  state.counters["signature_MB"] = peak - resident_before;
}
} // namespace

void
registerSignatureBenchmarks (BenchmarkInputs &inputs)
{
  // The pipeline runs on all cores: wall-clock time is the measure, and CPU time is the process's
  // (all threads), not the calling thread's.
  auto *by_points = benchmark::RegisterBenchmark ("BM_Signature", [&inputs] (benchmark::State &state) {
    signatureBenchmark (state, inputs, static_cast<int> (state.range (0)), kReferencePointsOfPointScaling,
                        kDefaultMaxGraphPoints);
  });
  for (const int points : kSignaturePoints)
    by_points->Arg (points);

  // The same without thinning: the graph takes every point, which shows the cost of the
  // algorithm itself against P.
  auto *unthinned = benchmark::RegisterBenchmark ("BM_SignatureUnthinned", [&inputs] (benchmark::State &state) {
    signatureBenchmark (state, inputs, static_cast<int> (state.range (0)), kReferencePointsOfPointScaling, 0);
  });
  for (const int points : kSignaturePoints)
    unthinned->Arg (points);

  auto *by_reference_points =
      benchmark::RegisterBenchmark ("BM_SignatureReferencePoints", [&inputs] (benchmark::State &state) {
        signatureBenchmark (state, inputs, kPointsOfReferencePointScaling, static_cast<int> (state.range (0)),
                            kDefaultMaxGraphPoints);
      });
  for (const int reference_points : kSignatureReferencePoints)
    by_reference_points->Arg (reference_points);

  for (auto *benchmark : {by_points, unthinned, by_reference_points})
    benchmark->Unit (benchmark::kMillisecond)->UseRealTime ()->MeasureProcessCPUTime ();
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
