// BM_ShortestPaths and BM_BoostDijkstra: one full shortest-path run on the eSIG of the signature
// surface, ours (ShortestPathSearch) against Boost's dijkstra_shortest_paths on the same graph.
// BM_BoostCSRDijkstra: Boost used the efficient way (boost_csr_dijkstra.h), the plain-library peer.
// BM_BatchedShortestPaths: the same sources 16 at a time (BatchedShortestPaths).
// BM_GDM and BM_GDMWithSurfaceDistances: the GDM of N = 256 FPS points on that graph, alone and
// with every point's distances to the whole surface, on one thread.
#include "benchmark_cases.h"
#include "boost_csr_dijkstra.h"
#include "boost_dijkstra_oracle.h"

#include "../src/batched_shortest_paths.h"

#include <pcl_isomatch/detail/shortest_path_search.h>
#include <pcl_isomatch/geodesic_fps.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
constexpr int kSurfacePoints = 30000;
constexpr GeodesicGraph::Index kSources = 64;

/** The graph the rows of a 30k-point signature run on: the eSIG with the default parameters,
  * its largest component in breadth-first order (as GeodesicFPS numbers it), and sources spread
  * over its vertex numbers. Built once, on first use. */
struct ShortestPathInput
{
  GeodesicGraph component;
  std::vector<GeodesicGraph::Index> sources;
  std::string error;
};

const ShortestPathInput &
shortestPathInput (BenchmarkInputs &inputs)
{
  static const std::unique_ptr<ShortestPathInput> input = [&inputs] {
    auto built = std::make_unique<ShortestPathInput> ();
    GeodesicGraph graph;
    if (!inputs.signatureESIG (kSurfacePoints, graph, built->error))
      return built;
    std::vector<GeodesicGraph::Index> labels, largest;
    std::vector<std::size_t> sizes;
    graph.largestComponent (labels, sizes, largest);
    built->component = graph.inducedSubgraph (largest);
    const auto vertices = static_cast<GeodesicGraph::Index> (built->component.getNumberOfVertices ());
    for (GeodesicGraph::Index s = 0; s < kSources; ++s)
      built->sources.push_back (static_cast<GeodesicGraph::Index> (std::uint64_t{s} * vertices / kSources));
    return built;
  }();
  return *input;
}

void
setInputCounters (benchmark::State &state, const ShortestPathInput &input)
{
  state.counters["surface_points"] = kSurfacePoints;
  state.counters["vertices"] = static_cast<double> (input.component.getNumberOfVertices ());
  state.counters["edges"] = static_cast<double> (input.component.getNumberOfEdges ());
  state.counters["sources"] = static_cast<double> (input.sources.size ());
}
} // namespace

void
registerShortestPathBenchmarks (BenchmarkInputs &inputs)
{
  benchmark::RegisterBenchmark ("BM_ShortestPaths", [&inputs] (benchmark::State &state) {
    const ShortestPathInput &input = shortestPathInput (inputs);
    if (!input.error.empty ())
    {
      state.SkipWithError (input.error.c_str ());
      return;
    }
    ShortestPathSearch search (input.component);
    std::vector<float> distances;
    // Each repetition goes on from the source the last one stopped at.
    static std::size_t next = 0;
    for (auto _ : state)
    {
      search.distancesFrom (input.sources[next], distances);
      benchmark::DoNotOptimize (distances.data ());
      next = (next + 1) % input.sources.size ();
    }
    setInputCounters (state, input);
  })->Unit (benchmark::kMillisecond);

  benchmark::RegisterBenchmark ("BM_BoostDijkstra", [&inputs] (benchmark::State &state) {
    const ShortestPathInput &input = shortestPathInput (inputs);
    if (!input.error.empty ())
    {
      state.SkipWithError (input.error.c_str ());
      return;
    }
    const BoostDijkstraOracle boost_dijkstra (input.component);
    // Outside the timing: both give the same distances, bit for bit, from every source.
    ShortestPathSearch search (input.component);
    std::vector<float> ours;
    bool same_bits = true;
    for (const GeodesicGraph::Index source : input.sources)
    {
      search.distancesFrom (source, ours);
      const std::vector<float> theirs = boost_dijkstra.distancesFrom (source);
      same_bits = same_bits && std::memcmp (ours.data (), theirs.data (), ours.size () * sizeof (float)) == 0;
    }
    static std::size_t next = 0;
    for (auto _ : state)
    {
      // Boost's own use: each call allocates its distance, colour and queue maps.
      const std::vector<float> distances = boost_dijkstra.distancesFrom (input.sources[next]);
      benchmark::DoNotOptimize (distances.data ());
      next = (next + 1) % input.sources.size ();
    }
    setInputCounters (state, input);
    state.counters["same_bits"] = same_bits ? 1 : 0;
  })->Unit (benchmark::kMillisecond);

  benchmark::RegisterBenchmark ("BM_BoostCSRDijkstra", [&inputs] (benchmark::State &state) {
    const ShortestPathInput &input = shortestPathInput (inputs);
    if (!input.error.empty ())
    {
      state.SkipWithError (input.error.c_str ());
      return;
    }
    BoostCSRDijkstra boost_dijkstra (input.component);
    // Outside the timing: both give the same distances, bit for bit, from every source.
    ShortestPathSearch search (input.component);
    std::vector<float> ours;
    bool same_bits = true;
    for (const GeodesicGraph::Index source : input.sources)
    {
      search.distancesFrom (source, ours);
      const std::vector<float> &theirs = boost_dijkstra.distancesFrom (source);
      same_bits = same_bits && std::memcmp (ours.data (), theirs.data (), ours.size () * sizeof (float)) == 0;
    }
    static std::size_t next = 0;
    for (auto _ : state)
    {
      const std::vector<float> &distances = boost_dijkstra.distancesFrom (input.sources[next]);
      benchmark::DoNotOptimize (distances.data ());
      next = (next + 1) % input.sources.size ();
    }
    setInputCounters (state, input);
    state.counters["same_bits"] = same_bits ? 1 : 0;
  })->Unit (benchmark::kMillisecond);

  benchmark::RegisterBenchmark ("BM_BatchedShortestPaths", [&inputs] (benchmark::State &state) {
    const ShortestPathInput &input = shortestPathInput (inputs);
    if (!input.error.empty ())
    {
      state.SkipWithError (input.error.c_str ());
      return;
    }
    // Consecutive sources in turn, as many as one computation takes: neighbours in the
    // breadth-first numbering, as GeodesicFPS batches nearby points.
    std::vector<std::vector<GeodesicGraph::Index>> batches;
    for (std::size_t first = 0; first < input.sources.size (); first += BatchedShortestPaths::kSources)
      batches.emplace_back (
          input.sources.begin () + static_cast<std::ptrdiff_t> (first),
          input.sources.begin () +
              static_cast<std::ptrdiff_t> (std::min (input.sources.size (), first + BatchedShortestPaths::kSources)));
    BatchedShortestPaths batched (input.component);
    // Outside the timing: the distances of every source are Dijkstra's, bit for bit.
    ShortestPathSearch search (input.component);
    std::vector<float> dijkstra;
    bool same_bits = true;
    std::size_t sweeps = 0;
    for (const auto &batch : batches)
    {
      batched.compute (batch);
      sweeps += batched.getNumberOfSweeps ();
      for (std::size_t lane = 0; lane < batch.size (); ++lane)
      {
        search.distancesFrom (batch[lane], dijkstra);
        for (GeodesicGraph::Index v = 0; v < dijkstra.size (); ++v)
        {
          const float ours = batched.distance (static_cast<int> (lane), v);
          same_bits = same_bits && std::memcmp (&ours, &dijkstra[v], sizeof (float)) == 0;
        }
      }
    }
    static std::size_t next = 0;
    for (auto _ : state)
    {
      batched.compute (batches[next]);
      benchmark::DoNotOptimize (batched);
      next = (next + 1) % batches.size ();
    }
    setInputCounters (state, input);
    state.counters["batch_sources"] = BatchedShortestPaths::kSources;
    state.counters["sweeps_per_batch"] = static_cast<double> (sweeps) / static_cast<double> (batches.size ());
    state.counters["same_bits"] = same_bits ? 1 : 0;
  })->Unit (benchmark::kMillisecond);

  // GeodesicFPS::compute with and without surface distances: both give the same GDM. One thread,
  // as describeCollection computes each shape's GDM.
  for (const bool with_surface : {false, true})
    benchmark::RegisterBenchmark (with_surface ? "BM_GDMWithSurfaceDistances" : "BM_GDM", [&inputs, with_surface] (
                                                                                              benchmark::State &state) {
      const ShortestPathInput &input = shortestPathInput (inputs);
      if (!input.error.empty ())
      {
        state.SkipWithError (input.error.c_str ());
        return;
      }
      GeodesicFPS fps;
      fps.setNumberOfThreads (1);
      fps.setInputGraph (std::make_shared<const GeodesicGraph> (input.component));
      std::vector<pcl::index_t> references;
      Eigen::MatrixXf gdm;
      RowMajorMatrixXf surface_distances;
      const auto compute = [&] {
        return with_surface ? fps.compute (references, gdm, surface_distances) : fps.compute (references, gdm);
      };
      for (auto _ : state)
      {
        if (!compute ())
        {
          state.SkipWithError ("GeodesicFPS::compute failed");
          return;
        }
        benchmark::DoNotOptimize (gdm.data ());
      }
      // Outside the timing: the other way gives the same GDM, bit for bit.
      const Eigen::MatrixXf timed = gdm;
      const bool other_ok =
          with_surface ? fps.compute (references, gdm) : fps.compute (references, gdm, surface_distances);
      setInputCounters (state, input);
      state.counters["reference_points"] = static_cast<double> (references.size ());
      state.counters["same_bits"] = other_ok && gdm.size () == timed.size () &&
                                            std::memcmp (gdm.data (), timed.data (), sizeof (float) * gdm.size ()) == 0
                                        ? 1
                                        : 0;
    })->Unit (benchmark::kMillisecond);
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
