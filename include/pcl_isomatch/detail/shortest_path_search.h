#pragma once

#include <pcl_isomatch/detail/indexed_heap.h>
#include <pcl_isomatch/geodesic_graph.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Dijkstra's shortest paths on a GeodesicGraph, with buffers reused from run to run.
  *
  * One object serves any number of runs from different sources on one graph without allocating
  * memory after the first; it is not thread-safe, so give each thread its own. The graph must
  * outlive the object.
  *
  * A distance is the float sum of the edge lengths along a path, added from the source outwards,
  * minimised over all paths. That value does not depend on the order in which a run settles
  * vertices with equal labels, so every run gives the distances Boost's
  * dijkstra_shortest_paths gives, bit for bit (test_shortest_path_search checks it). The queue
  * is an 8-ary heap with decrease-key (detail::IndexedHeap); a vertex's arcs are
  * scanned without branching on each one, and they are prefetched whenever its label drops.
  */
class ShortestPathSearch
{
public:
  using Index = GeodesicGraph::Index;

  /** \brief Prepare runs on \a graph.
      * \param[in] graph the graph; it must outlive this object
      */
  explicit ShortestPathSearch (const GeodesicGraph &graph);

  /** \brief Distances from one vertex to all.
      * \param[in] source the start vertex
      * \param[out] distances resized to the number of vertices; +inf where \a source cannot reach
      * \return false (after a PCL_ERROR, \a distances untouched) if \a source is not a vertex
      */
  bool
  distancesFrom (Index source, std::vector<float> &distances);

  /** \brief Lower a distance field by one more source: field[v] becomes
      * min (field[v], d (source, v)), bit for bit as from a full run and a minimum.
      *
      * The run enters only vertices that \a source reaches strictly closer than the field says,
      * so it costs the size of that region instead of the whole graph (the update of farthest
      * point sampling). This is exact when the field is +inf everywhere, the distances of a
      * full run, or a minimum of such fields: then field[v] ≤ field[u] + w (float sum) along
      * every arc, so a shortest path into the lowered region never leaves it.
      * \param[in] source the new source
      * \param[in,out] field one value per vertex, as described above
      * \return the number of vertices lowered; 0 (after a PCL_ERROR, \a field untouched) if
      * \a source is not a vertex or the field has the wrong size
      */
  std::size_t
  lowerDistanceField (Index source, std::vector<float> &field);

  /** \brief Distances from one vertex to a few: the run stops as soon as every target is
      * settled, so near targets cost less than a full run.
      * \param[in] source the start vertex
      * \param[in] targets the vertices whose distances are wanted (repeats allowed)
      * \param[out] distances d (source, targets[i]) for each i, +inf where unreachable
      * \return false (after a PCL_ERROR, \a distances untouched) if \a source or a target is
      * not a vertex
      */
  bool
  distancesTo (Index source, const std::vector<Index> &targets, std::vector<float> &distances);

private:
  /** \brief Settle vertices from \a source in order of distance, on \a labels (the tentative
      * distances, initialised by the caller), until the queue is empty or \a settled (v)
      * returns true; return the number of vertices settled. */
  template <typename SettledCallback>
  std::size_t
  run (Index source, float *labels, SettledCallback &&settled);

  bool
  checkVertex (Index vertex, const char *method) const;

  const GeodesicGraph &graph_;
  detail::IndexedHeap queue_;
  /** Tentative distances of distancesTo. */
  std::vector<float> labels_;
  /** Marks the targets of distancesTo. */
  std::vector<std::uint8_t> is_target_;
};
} // namespace isomatch
} // namespace pcl
