// BM_PointCloudLaplacian and BM_LaplacianEigenpairs: the Laplace–Beltrami stage of a sampled
// surface; BM_SpectralSignature: the apps' default signature of it as a cloud, every stage.
#include "benchmark_cases.h"

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/point_cloud_laplacian.h>
#include <pcl_isomatch/spectral_signature.h>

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
  // A cloud without its mesh: the signature builds the cloud's own Laplacian on its thinned points.
  auto *signature = benchmark::RegisterBenchmark ("BM_SpectralSignature", [&inputs] (benchmark::State &state) {
    pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
    std::string error;
    if (!inputs.sampleShape (inputs.signatureShape (), static_cast<std::size_t> (state.range (0)), *surface, error))
    {
      state.SkipWithError (error.c_str ());
      return;
    }
    SpectralSignature computed;
    for (auto _ : state)
      if (!computeSpectralSignature (surface, nullptr, 0.0, SpectralSignatureParameters (), computed, error))
      {
        state.SkipWithError (error.c_str ());
        break;
      }
    state.counters["reference_s"] = computed.reference_seconds;
    state.counters["eigenpair_s"] = computed.eigenpair_seconds;
  });
  for (auto *benchmark : {laplacian, eigenpairs, signature})
  {
    for (const int points : kLaplacianPoints)
      benchmark->Arg (points);
    benchmark->Unit (benchmark::kMillisecond)->UseRealTime ()->MeasureProcessCPUTime ();
  }
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
