#include <pcl_isomatch/detail/shortest_path_search.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cstdint>
#include <limits>

namespace pcl
{
namespace isomatch
{
namespace
{
using Index = ShortestPathSearch::Index;
using Arc = GeodesicGraph::Arc;

constexpr float kUnreached = std::numeric_limits<float>::infinity ();

/** \brief Ask for the first arcs of a vertex to be loaded into the cache: a vertex is settled a
  * while after its label drops, so its arcs arrive in time instead of stalling the scan.
  * Three cache lines hold 24 arcs, about the degree of an eSIG vertex; a prefetch past the
  * last arc is harmless (addresses are computed as integers, not as pointers past the array). */
inline void
prefetchArcs (const Arc *first)
{
#if defined(__GNUC__)
  const auto address = reinterpret_cast<std::uintptr_t> (first);
  for (std::uintptr_t line = 0; line < 3; ++line)
    __builtin_prefetch (reinterpret_cast<const void *> (address + 64 * line));
#else
  (void)first;
#endif
}
} // namespace

ShortestPathSearch::ShortestPathSearch (const GeodesicGraph &graph)
    : graph_ (graph), queue_ (graph.getNumberOfVertices ()), labels_ (graph.getNumberOfVertices (), kUnreached),
      is_target_ (graph.getNumberOfVertices (), 0)
{}

bool
ShortestPathSearch::checkVertex (Index vertex, const char *method) const
{
  if (vertex < graph_.getNumberOfVertices ())
    return true;
  PCL_ERROR ("[pcl::isomatch::ShortestPathSearch::%s] vertex %u is not one of the %zu vertices.\n", method, vertex,
             graph_.getNumberOfVertices ());
  return false;
}

bool
ShortestPathSearch::distancesFrom (Index source, std::vector<float> &distances)
{
  if (!checkVertex (source, "distancesFrom"))
    return false;
  distances.assign (graph_.getNumberOfVertices (), kUnreached);
  run (source, distances.data (), [] (Index) { return false; });
  return true;
}

std::size_t
ShortestPathSearch::lowerDistanceField (Index source, std::vector<float> &field)
{
  if (!checkVertex (source, "lowerDistanceField"))
    return 0;
  if (field.size () != graph_.getNumberOfVertices ())
  {
    PCL_ERROR ("[pcl::isomatch::ShortestPathSearch::lowerDistanceField] the field has %zu values for %zu vertices.\n",
               field.size (), graph_.getNumberOfVertices ());
    return 0;
  }
  // The field's values act as the initial labels: a vertex enters the queue only when the new
  // source beats them.
  return run (source, field.data (), [] (Index) { return false; });
}

bool
ShortestPathSearch::distancesTo (Index source, const std::vector<Index> &targets, std::vector<float> &distances)
{
  if (!checkVertex (source, "distancesTo"))
    return false;
  for (const Index target : targets)
    if (!checkVertex (target, "distancesTo"))
      return false;
  std::size_t remaining = 0;
  for (const Index target : targets)
    if (!is_target_[target])
    {
      is_target_[target] = 1;
      ++remaining;
    }
  std::fill (labels_.begin (), labels_.end (), kUnreached);
  if (remaining > 0)
    run (source, labels_.data (), [&] (Index v) { return is_target_[v] && --remaining == 0; });
  distances.resize (targets.size ());
  for (std::size_t i = 0; i < targets.size (); ++i)
  {
    distances[i] = labels_[targets[i]];
    is_target_[targets[i]] = 0;
  }
  return true;
}

template <typename SettledCallback>
std::size_t
ShortestPathSearch::run (Index source, float *labels, SettledCallback &&settled)
{
  labels[source] = 0.f;
  queue_.insertOrDecrease (source, 0.f);
  std::size_t settled_count = 0;
  // Most arcs lead to vertices already settled or labelled shorter, unpredictably: the arcs
  // that improve a label are first collected without a branch per arc, then handled.
  constexpr std::ptrdiff_t chunk = 64;
  const Arc *improving[chunk];
  while (!queue_.empty ())
  {
    const auto nearest = queue_.popMinimum ();
    ++settled_count;
    if (settled (nearest.vertex))
      break;
    const Arc *arc = graph_.arcsBegin (nearest.vertex);
    const Arc *const end = graph_.arcsEnd (nearest.vertex);
    while (arc != end)
    {
      const Arc *const chunk_end = end - arc > chunk ? arc + chunk : end;
      std::ptrdiff_t found = 0;
      for (; arc != chunk_end; ++arc)
      {
        improving[found] = arc;
        found += nearest.key + arc->length < labels[arc->target];
      }
      for (std::ptrdiff_t i = 0; i < found; ++i)
      {
        const Index v = improving[i]->target;
        const float candidate = nearest.key + improving[i]->length;
        // A parallel arc earlier in the chunk may have lowered the label further.
        if (!(candidate < labels[v]))
          continue;
        // Every time, not only when v is first reached: that test would be an unpredictable
        // branch, and a repeated prefetch costs less.
        prefetchArcs (graph_.arcsBegin (v));
        labels[v] = candidate;
        queue_.insertOrDecrease (v, candidate);
      }
    }
  }
  queue_.clear ();
  return settled_count;
}
} // namespace isomatch
} // namespace pcl
