#pragma once

#include <pcl_isomatch/geodesic_graph.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The distances from up to 16 sources to every vertex of a GeodesicGraph in one
  * computation, bit for bit those of ShortestPathSearch::distancesFrom for each source.
  *
  * Every vertex holds the 16 sources' labels side by side, so one vector instruction relaxes an
  * arc for all of them. The labels are corrected by sweeps over the vertices, alternately in
  * increasing and decreasing order: a vertex whose neighbour's labels dropped takes, lane by
  * lane, the minimum over its arcs of neighbour label + length (as floats, the sum Dijkstra
  * forms), until a sweep changes nothing. That fixed point is, for every source, the minimum over
  * all paths of the float sum of their lengths added from the source outwards, the value Dijkstra
  * settles too, whatever the order of the corrections. Sweeps in the breadth-first numbering
  * GeodesicFPS gives its component keep the neighbours' labels close in memory; sources close
  * to one another need fewer sweeps.
  *
  * One object serves any number of computations on one graph without allocating after the
  * first; it is not thread-safe, so give each thread its own. The graph must outlive it.
  */
class BatchedShortestPaths
{
public:
  using Index = GeodesicGraph::Index;
  /** \brief The most sources of one computation. */
  static constexpr int kSources = 16;

  /** \brief Prepare computations on \a graph.
      * \param[in] graph the graph; it must outlive this object
      */
  explicit BatchedShortestPaths (const GeodesicGraph &graph);

  /** \brief Distances from every source to all vertices.
      * \param[in] sources 1 … kSources vertices (repeats allowed)
      * \return false (after a PCL_ERROR, the earlier distances kept) if there are none or too
      * many sources, or one is not a vertex
      */
  bool
  compute (const std::vector<Index> &sources);

  /** \brief The distance from sources[\a source] of the last compute () to \a vertex; +inf
      * where it cannot reach. */
  float
  distance (int source, Index vertex) const
  {
    return labels_[static_cast<std::size_t> (vertex) * kSources + static_cast<std::size_t> (source)];
  }

  /** \brief The sweeps the last compute () took, the last one changing nothing. */
  std::size_t
  getNumberOfSweeps () const
  {
    return sweeps_;
  }

private:
  const GeodesicGraph &graph_;
  /** kSources labels per vertex, vertex after vertex; lanes past the sources stay +inf. */
  std::vector<float> labels_;
  /** Whether a neighbour's labels dropped since the vertex was last corrected. */
  std::vector<std::uint8_t> stale_;
  std::size_t sweeps_ = 0;
};
} // namespace isomatch
} // namespace pcl
