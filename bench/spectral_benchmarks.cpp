// BM_PointCloudLaplacian and BM_LaplacianEigenpairs: the Laplace–Beltrami stage of a sampled surface.
#include "benchmark_cases.h"

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/point_cloud_laplacian.h>

#include <benchmark/benchmark.h>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
bool
sampledLaplacian (benchmark::State &state, BenchmarkInputs &inputs, int points, LaplaceBeltramiOperator &laplacian)
{
  pcl::PointCloud<pcl::PointNormal> surface;
  std::string error;
  if (!inputs.sampleShape (inputs.signatureShape (), static_cast<std::size_t> (points), surface, error) ||
      !buildPointCloudLaplacian (surface, kDefaultLaplacianNeighbours, laplacian, error))
  {
    state.SkipWithError (error.c_str ());
    return false;
  }
  state.counters["rows"] = static_cast<double> (laplacian.stiffness.rows ());
  state.counters["nonzeros"] = static_cast<double> (laplacian.stiffness.nonZeros ());
  return true;
}
} // namespace

void
registerSpectralBenchmarks (BenchmarkInputs &inputs)
{
  auto *laplacian = benchmark::RegisterBenchmark ("BM_PointCloudLaplacian", [&inputs] (benchmark::State &state) {
    pcl::PointCloud<pcl::PointNormal> surface;
    std::string error;
    if (!inputs.sampleShape (inputs.signatureShape (), static_cast<std::size_t> (state.range (0)), surface, error))
    {
      state.SkipWithError (error.c_str ());
      return;
    }
    LaplaceBeltramiOperator built;
    for (auto _ : state)
      if (!buildPointCloudLaplacian (surface, kDefaultLaplacianNeighbours, built, error))
      {
        state.SkipWithError (error.c_str ());
        break;
      }
  });
  auto *eigenpairs = benchmark::RegisterBenchmark ("BM_LaplacianEigenpairs", [&inputs] (benchmark::State &state) {
    LaplaceBeltramiOperator built;
    if (!sampledLaplacian (state, inputs, static_cast<int> (state.range (0)), built))
      return;
    LaplacianEigenpairs pairs;
    std::string error;
    for (auto _ : state)
      if (!computeLaplacianEigenpairs (built, kLaplacianEigenpairs, pairs, error))
      {
        state.SkipWithError (error.c_str ());
        break;
      }
    state.counters["eigenpairs"] = kLaplacianEigenpairs;
  });
  for (auto *benchmark : {laplacian, eigenpairs})
  {
    for (const int points : kLaplacianPoints)
      benchmark->Arg (points);
    benchmark->Unit (benchmark::kMillisecond)->UseRealTime ()->MeasureProcessCPUTime ();
  }
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
