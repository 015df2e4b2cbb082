#include "sweep_kernels.h"

#include <pcl_isomatch/detail/huge_pages.h>

#include <algorithm>
#include <cstring>
#include <limits>

#pragma GCC diagnostic ignored "-Wpsabi" // blocks stay inside inlined helpers; see vector_blocks.h

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
using Index = GeodesicGraph::Index;
using Arc = GeodesicGraph::Arc;

/** Sweeps in increasing, then decreasing vertex order until one changes nothing. A stale vertex
  * takes, lane by lane, the minimum of its labels and of every neighbour's labels plus the arc's
  * length; when that lowers any lane its neighbours become stale. Within a sweep a vertex already
  * sees the labels its predecessors lowered (Gauss–Seidel), so distances travel along the sweep's
  * direction in one pass. */
template <int Bytes>
inline __attribute__ ((always_inline)) std::size_t
sweepUntilStable (const GeodesicGraph &graph, float *labels, std::uint8_t *stale)
{
  using Values = Block<float, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  constexpr int blocks = kSweepLanes / lanes;
  const Values zero = broadcast<Values> (0.f);
  const auto vertices = static_cast<std::ptrdiff_t> (graph.getNumberOfVertices ());
  const auto labelsOf = [labels] (Index v) { return labels + static_cast<std::ptrdiff_t> (v) * kSweepLanes; };
  std::size_t sweeps = 0;
  for (bool changed = true; changed; ++sweeps)
  {
    changed = false;
    const bool increasing = sweeps % 2 == 0;
    for (std::ptrdiff_t i = 0; i < vertices; ++i)
    {
      const auto v = static_cast<Index> (increasing ? i : vertices - 1 - i);
      if (!stale[v])
        continue;
      stale[v] = 0;
      float *const own = labelsOf (v);
      Values current[blocks], lowest[blocks];
      for (int b = 0; b < blocks; ++b)
        current[b] = lowest[b] = loadBlock<Values> (own + b * lanes);
      const Arc *const end = graph.arcsEnd (v);
      for (const Arc *arc = graph.arcsBegin (v); arc != end; ++arc)
      {
        const float *const theirs = labelsOf (arc->target);
        // A scalar minus a block broadcasts it (see broadcast ()).
        const Values length = arc->length - zero;
        for (int b = 0; b < blocks; ++b)
        {
          // The sum Dijkstra forms: the neighbour's label plus the length.
          const Values candidate = loadBlock<Values> (theirs + b * lanes) + length;
          lowest[b] = candidate < lowest[b] ? candidate : lowest[b];
        }
      }
      // Labels only fall, so any change is a lower lane; labels are never −0 (sums of +0 and
      // lengths ≥ 0), so comparing bits is comparing values.
      if (std::memcmp (current, lowest, sizeof (current)) == 0)
        continue;
      for (int b = 0; b < blocks; ++b)
        storeBlock (own + b * lanes, lowest[b]);
      for (const Arc *arc = graph.arcsBegin (v); arc != end; ++arc)
        stale[arc->target] = 1;
      changed = true;
    }
  }
  return sweeps;
}

std::size_t
sweepBaseline (const GeodesicGraph &graph, float *labels, std::uint8_t *stale)
{
  return sweepUntilStable<16> (graph, labels, stale);
}

#ifdef PCL_ISOMATCH_X86_DISPATCH
PCL_ISOMATCH_TARGET_AVX2 std::size_t
sweepAvx2 (const GeodesicGraph &graph, float *labels, std::uint8_t *stale)
{
  return sweepUntilStable<32> (graph, labels, stale);
}

PCL_ISOMATCH_TARGET_AVX512 std::size_t
sweepAvx512 (const GeodesicGraph &graph, float *labels, std::uint8_t *stale)
{
  return sweepUntilStable<64> (graph, labels, stale);
}
#endif
} // namespace

std::size_t
sweepShortestPaths (const GeodesicGraph &graph, const std::vector<Index> &sources, std::vector<float> &labels,
                    std::vector<std::uint8_t> &stale, InstructionSet set)
{
  const std::size_t vertices = graph.getNumberOfVertices ();
  assignOnHugePages (labels, vertices * kSweepLanes, std::numeric_limits<float>::infinity ());
  stale.assign (vertices, 0);
  for (std::size_t lane = 0; lane < sources.size (); ++lane)
  {
    const Index source = sources[lane];
    labels[static_cast<std::size_t> (source) * kSweepLanes + lane] = 0.f;
    for (const Arc *arc = graph.arcsBegin (source); arc != graph.arcsEnd (source); ++arc)
      stale[arc->target] = 1;
  }
#ifdef PCL_ISOMATCH_X86_DISPATCH
  if (set == InstructionSet::kAvx512)
    return sweepAvx512 (graph, labels.data (), stale.data ());
  if (set == InstructionSet::kAvx2)
    return sweepAvx2 (graph, labels.data (), stale.data ());
#else
  (void)set;
#endif
  return sweepBaseline (graph, labels.data (), stale.data ());
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
