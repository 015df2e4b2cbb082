#include "batched_shortest_paths.h"

#include "sweep_kernels.h"

#include <pcl/console/print.h>

namespace pcl
{
namespace isomatch
{
static_assert (BatchedShortestPaths::kSources == detail::kSweepLanes, "one label lane per source");

BatchedShortestPaths::BatchedShortestPaths (const GeodesicGraph &graph) : graph_ (graph) {}

bool
BatchedShortestPaths::compute (const std::vector<Index> &sources)
{
  if (sources.empty () || sources.size () > static_cast<std::size_t> (kSources))
  {
    PCL_ERROR ("[pcl::isomatch::BatchedShortestPaths::compute] %zu sources given; give 1 to %d.\n", sources.size (),
               kSources);
    return false;
  }
  for (const Index source : sources)
    if (source >= graph_.getNumberOfVertices ())
    {
      PCL_ERROR ("[pcl::isomatch::BatchedShortestPaths::compute] source %u is not one of the %zu vertices.\n", source,
                 graph_.getNumberOfVertices ());
      return false;
    }
  sweeps_ = detail::sweepShortestPaths (graph_, sources, labels_, stale_, detail::bestInstructionSet ());
  return true;
}
} // namespace isomatch
} // namespace pcl
