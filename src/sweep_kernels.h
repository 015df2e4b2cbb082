#pragma once

#include "vector_blocks.h"

#include <pcl_isomatch/geodesic_graph.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** The lanes of one vertex's labels: BatchedShortestPaths::kSources. */
constexpr int kSweepLanes = 16;

/** The labels of BatchedShortestPaths::compute: \a labels and \a stale are resized to the
  * graph, lane l starts from sources[l] (at most kSweepLanes valid vertices; lanes past them
  * stay +inf) and the sweeps run until one changes nothing; returns the number of sweeps.
  * Compiled for each instruction set; every set gives the same bits. */
std::size_t
sweepShortestPaths (const GeodesicGraph &graph, const std::vector<GeodesicGraph::Index> &sources,
                    std::vector<float> &labels, std::vector<std::uint8_t> &stale, InstructionSet set);
} // namespace detail
} // namespace isomatch
} // namespace pcl
