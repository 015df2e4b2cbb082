#include <pcl_isomatch/detail/huge_pages.h>
#include <pcl_isomatch/detail/shortest_path_search.h>
#include <pcl_isomatch/geodesic_graph.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl
{
namespace isomatch
{
namespace
{
constexpr GeodesicGraph::Index kUnlisted = std::numeric_limits<GeodesicGraph::Index>::max ();
} // namespace

GeodesicGraph::GeodesicGraph () = default;

GeodesicGraph::GeodesicGraph (std::vector<Index> &&offsets, std::vector<Arc> &&arcs)
    : offsets_ (std::move (offsets)), arcs_ (std::move (arcs))
{}

GeodesicGraph
GeodesicGraph::fromEdges (std::size_t vertices, const std::vector<Edge> &edges, const std::vector<float> &weights)
{
  if (edges.size () != weights.size ())
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicGraph::fromEdges] %zu edges but %zu weights; give one weight per edge.\n",
               edges.size (), weights.size ());
    return {};
  }
  // Both directions of every edge must fit the 32-bit vertex and arc numbers.
  constexpr std::size_t max_index = std::numeric_limits<Index>::max ();
  if (vertices >= max_index || edges.size () > max_index / 2)
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicGraph::fromEdges] %zu vertices and %zu edges exceed the 32-bit index range.\n",
               vertices, edges.size ());
    return {};
  }
  // A counting sort by start vertex: count the arcs of each vertex, then place them, stably.
  std::vector<Index> offsets (vertices + 1, 0);
  for (std::size_t e = 0; e < edges.size (); ++e)
  {
    const auto [u, v] = edges[e];
    if (u >= vertices || v >= vertices)
    {
      PCL_ERROR (
          "[pcl::isomatch::GeodesicGraph::fromEdges] edge %zu (%u, %u) names a vertex beyond the %zu vertices.\n", e, u,
          v, vertices);
      return {};
    }
    // Dijkstra needs non-negative lengths.
    if (!std::isfinite (weights[e]) || weights[e] < 0.f)
    {
      PCL_ERROR ("[pcl::isomatch::GeodesicGraph::fromEdges] edge %zu has length %g; lengths must be finite and "
                 "non-negative.\n",
                 e, weights[e]);
      return {};
    }
    if (u == v)
      continue;
    ++offsets[u + 1];
    ++offsets[v + 1];
  }
  for (std::size_t v = 0; v < vertices; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<Arc> arcs;
  detail::assignOnHugePages (arcs, offsets[vertices], Arc{});
  std::vector<Index> next (offsets.begin (), offsets.end () - 1);
  for (std::size_t e = 0; e < edges.size (); ++e)
  {
    const auto [u, v] = edges[e];
    if (u == v)
      continue;
    arcs[next[u]++] = {v, weights[e]};
    arcs[next[v]++] = {u, weights[e]};
  }
  return GeodesicGraph (std::move (offsets), std::move (arcs));
}

GeodesicGraph
GeodesicGraph::inducedSubgraph (const std::vector<Index> &vertices) const
{
  const std::size_t n = getNumberOfVertices ();
  std::vector<Index> renumbered (n, kUnlisted);
  for (std::size_t i = 0; i < vertices.size (); ++i)
  {
    if (vertices[i] >= n || renumbered[vertices[i]] != kUnlisted)
    {
      PCL_ERROR ("[pcl::isomatch::GeodesicGraph::inducedSubgraph] vertex %u is not one of the %zu vertices or is "
                 "listed twice.\n",
                 vertices[i], n);
      return {};
    }
    renumbered[vertices[i]] = static_cast<Index> (i);
  }
  std::vector<Index> offsets (vertices.size () + 1, 0);
  // Room for every arc of the listed vertices, all kept when they form whole components (the
  // usual case).
  std::size_t degrees = 0;
  for (const Index v : vertices)
    degrees += offsets_[v + 1] - offsets_[v];
  std::vector<Arc> arcs;
  detail::assignOnHugePages (arcs, degrees, Arc{});
  // Every arc is written, and the next one overwrites it unless its target is listed: no branch
  // per arc.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < vertices.size (); ++i)
  {
    for (const Arc *arc = arcsBegin (vertices[i]); arc != arcsEnd (vertices[i]); ++arc)
    {
      const Index target = renumbered[arc->target];
      arcs[kept] = {target, arc->length};
      kept += target != kUnlisted;
    }
    offsets[i + 1] = static_cast<Index> (kept);
  }
  arcs.resize (kept);
  return GeodesicGraph (std::move (offsets), std::move (arcs));
}

void
GeodesicGraph::getEdges (std::vector<Edge> &edges, std::vector<float> &weights) const
{
  edges.clear ();
  weights.clear ();
  edges.reserve (getNumberOfEdges ());
  weights.reserve (getNumberOfEdges ());
  for (Index u = 0; u < getNumberOfVertices (); ++u)
    for (const Arc *arc = arcsBegin (u); arc != arcsEnd (u); ++arc)
      if (u < arc->target)
      {
        edges.emplace_back (u, arc->target);
        weights.push_back (arc->length);
      }
}

std::size_t
GeodesicGraph::connectedComponents (std::vector<Index> &labels, std::vector<std::size_t> &sizes) const
{
  std::vector<Index> order;
  return connectedComponents (labels, sizes, order);
}

std::size_t
GeodesicGraph::connectedComponents (std::vector<Index> &labels, std::vector<std::size_t> &sizes,
                                    std::vector<Index> &order) const
{
  // Breadth-first labelling over the stored adjacency: both directions are stored, so reaching
  // along arcs is undirected reachability. Each component's queue stays in `order`.
  const std::size_t n = getNumberOfVertices ();
  labels.assign (n, kUnlisted);
  sizes.clear ();
  // One spare slot: the last arcs scanned still write past the n-th queued vertex.
  order.resize (n + 1);
  std::size_t queued = 0;
  for (Index seed = 0; seed < n; ++seed)
  {
    if (labels[seed] != kUnlisted)
      continue;
    const auto label = static_cast<Index> (sizes.size ());
    const std::size_t first = queued;
    order[queued++] = seed;
    labels[seed] = label;
    for (std::size_t head = first; head < queued; ++head)
      for (const Arc *arc = arcsBegin (order[head]); arc != arcsEnd (order[head]); ++arc)
      {
        // Without a branch: a neighbour is either new or already in this component, so its
        // label can be written either way, and the queue advances past new ones only.
        const bool is_new = labels[arc->target] == kUnlisted;
        labels[arc->target] = label;
        order[queued] = arc->target;
        queued += is_new;
      }
    sizes.push_back (queued - first);
  }
  order.resize (n);
  return sizes.size ();
}

GeodesicGraph::Index
GeodesicGraph::largestComponent (std::vector<Index> &labels, std::vector<std::size_t> &sizes,
                                 std::vector<Index> &vertices) const
{
  connectedComponents (labels, sizes, vertices);
  if (sizes.empty ())
    return 0;
  const auto largest = static_cast<std::size_t> (std::max_element (sizes.begin (), sizes.end ()) - sizes.begin ());
  // The components lie one after another in the order: keep the largest one's stretch.
  const std::size_t first = std::accumulate (sizes.begin (), sizes.begin () + largest, std::size_t{0});
  vertices.erase (vertices.begin () + first + sizes[largest], vertices.end ());
  vertices.erase (vertices.begin (), vertices.begin () + first);
  return static_cast<Index> (largest);
}

std::vector<GeodesicGraph::Index>
GeodesicGraph::breadthFirstOrder (Index seed) const
{
  std::vector<Index> order;
  if (seed >= getNumberOfVertices ())
    return order;
  std::vector<bool> reached (getNumberOfVertices (), false);
  order.push_back (seed);
  reached[seed] = true;
  for (std::size_t head = 0; head < order.size (); ++head)
    for (const Arc *arc = arcsBegin (order[head]); arc != arcsEnd (order[head]); ++arc)
      if (!reached[arc->target])
      {
        reached[arc->target] = true;
        order.push_back (arc->target);
      }
  return order;
}

void
GeodesicGraph::singleSourceDistances (pcl::index_t source, std::vector<float> &distances) const
{
  const std::size_t n = getNumberOfVertices ();
  if (source < 0 || static_cast<std::size_t> (source) >= n)
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicGraph::singleSourceDistances] source %d is not one of the %zu vertices.\n",
               static_cast<int> (source), n);
    distances.assign (n, std::numeric_limits<float>::infinity ());
    return;
  }
  ShortestPathSearch (*this).distancesFrom (static_cast<Index> (source), distances);
}
} // namespace isomatch
} // namespace pcl
