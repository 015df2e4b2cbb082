// BM_FenceQuantiles and BM_NthElementQuantiles: the quartiles of the eSIG's outlier fence, by the
// eSIG's own selection (detail::quantiles: values counted by their top bits, each order
// statistic selected within its bucket) and by the plain library way (std::nth_element on a
// copy), on the edge lengths of the eSIG of the 30k-point signature surface, one thread each.
#include "benchmark_cases.h"

#include <pcl_isomatch/impl/esig_estimation.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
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
constexpr double kLowQuartile = 0.25, kHighQuartile = 0.75;

struct QuantileInput
{
  std::vector<float> lengths;
  std::string error;
};

/** The edge lengths of the eSIG with the default parameters; built once, on first use. */
const QuantileInput &
quantileInput (BenchmarkInputs &inputs)
{
  static const std::unique_ptr<QuantileInput> input = [&inputs] {
    auto built = std::make_unique<QuantileInput> ();
    GeodesicGraph graph;
    if (!inputs.signatureESIG (kSurfacePoints, graph, built->error))
      return built;
    std::vector<GeodesicGraph::Edge> edges;
    graph.getEdges (edges, built->lengths);
    return built;
  }();
  return *input;
}

// The plain way: each order statistic by std::nth_element on a copy, interpolated as the eSIG's.
std::pair<float, float>
nthElementQuantiles (std::vector<float> values, double q_low, double q_high)
{
  const auto interpolate = [&values] (double q) {
    const double position = q * static_cast<double> (values.size () - 1);
    const auto below = static_cast<std::size_t> (position);
    const auto rank = values.begin () + static_cast<std::ptrdiff_t> (below);
    std::nth_element (values.begin (), rank, values.end ());
    const float low = *rank;
    if (below + 1 == values.size ())
      return low;
    const float high = *std::min_element (rank + 1, values.end ());
    return low + static_cast<float> (position - static_cast<double> (below)) * (high - low);
  };
  const float low = interpolate (q_low);
  return {low, interpolate (q_high)};
}

template <typename Quantiles>
void
measure (benchmark::State &state, BenchmarkInputs &inputs, const Quantiles &quantiles)
{
  const QuantileInput &input = quantileInput (inputs);
  if (!input.error.empty ())
  {
    state.SkipWithError (input.error.c_str ());
    return;
  }
  for (auto _ : state)
  {
    const std::pair<float, float> quartiles = quantiles (input.lengths);
    benchmark::DoNotOptimize (quartiles);
  }
  // Outside the timing: both ways give the same quartiles, bit for bit.
  const auto ours = detail::quantiles (input.lengths, kLowQuartile, kHighQuartile);
  const auto plain = nthElementQuantiles (input.lengths, kLowQuartile, kHighQuartile);
  state.counters["values"] = static_cast<double> (input.lengths.size ());
  state.counters["same_bits"] = std::memcmp (&ours.first, &plain.first, sizeof (float)) == 0 &&
                                        std::memcmp (&ours.second, &plain.second, sizeof (float)) == 0
                                    ? 1
                                    : 0;
}
} // namespace

void
registerQuantileBenchmarks (BenchmarkInputs &inputs)
{
  benchmark::RegisterBenchmark ("BM_FenceQuantiles", [&inputs] (benchmark::State &state) {
    measure (state, inputs, [] (const std::vector<float> &lengths) {
      return detail::quantiles (lengths, kLowQuartile, kHighQuartile);
    });
  })->Unit (benchmark::kMillisecond);
  benchmark::RegisterBenchmark ("BM_NthElementQuantiles", [&inputs] (benchmark::State &state) {
    measure (state, inputs, [] (const std::vector<float> &lengths) {
      return nthElementQuantiles (lengths, kLowQuartile, kHighQuartile);
    });
  })->Unit (benchmark::kMillisecond);
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
