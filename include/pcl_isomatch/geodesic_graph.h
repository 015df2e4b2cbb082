#pragma once

#include <pcl/types.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief A fixed, weighted, undirected graph whose shortest-path lengths approximate geodesic
  * distances on a point set surface (Ruggeri & Saupe 2008, §3).
  *
  * The graph is stored in compressed sparse row form holding both directions of every edge, as
  * one contiguous array of arcs (target vertex and float length, 8 bytes each) and one offset per
  * vertex: cheap to traverse from many sources. It is built once from an edge list and never
  * modified. Shortest paths are computed by ShortestPathSearch.
  */
class GeodesicGraph
{
public:
  using Ptr = std::shared_ptr<GeodesicGraph>;
  using ConstPtr = std::shared_ptr<const GeodesicGraph>;
  /** \brief A vertex number, 0 … getNumberOfVertices () − 1. */
  using Index = std::uint32_t;
  /** \brief An undirected edge given by its two end vertices. */
  using Edge = std::pair<Index, Index>;
  /** \brief One direction of an edge, as stored in the adjacency of its start vertex. */
  struct Arc
  {
    Index target;
    float length;
  };

  /** \brief An empty graph (no vertices). */
  GeodesicGraph ();

  /** \brief Build a graph from an undirected edge list.
      *
      * Parallel edges are kept (shortest paths use the shortest); self-loops are dropped, since
      * they never shorten a path. The arcs of a vertex keep the order of the edge list.
      * \param[in] vertices the number of vertices
      * \param[in] edges the undirected edges, each listed once, end vertices below \a vertices
      * \param[in] weights the length of each edge, finite and non-negative, one per edge
      * \return the graph; an empty graph (after a PCL_ERROR) if an edge names a vertex out of
      * range, a weight is negative or not finite, or the two lists differ in size
      */
  static GeodesicGraph
  fromEdges (std::size_t vertices, const std::vector<Edge> &edges, const std::vector<float> &weights);

  /** \brief The subgraph induced by some vertices, renumbered: vertex i of the result is
      * vertices[i], and only the edges between listed vertices are kept.
      *
      * Listing a connected component in breadth-first order (breadthFirstOrder) gives a graph
      * whose neighbouring vertices lie close in memory, which speeds up shortest paths.
      * \param[in] vertices distinct vertices of this graph
      * \return the subgraph; an empty graph (after a PCL_ERROR) if a vertex is out of range or
      * listed twice
      */
  GeodesicGraph
  inducedSubgraph (const std::vector<Index> &vertices) const;

  /** \brief The number of vertices. */
  std::size_t
  getNumberOfVertices () const
  {
    return offsets_.empty () ? 0 : offsets_.size () - 1;
  }

  /** \brief The number of undirected edges, self-loops excluded (each is stored twice). */
  std::size_t
  getNumberOfEdges () const
  {
    return arcs_.size () / 2;
  }

  /** \brief The first arc leaving vertex \a v; its arcs are [arcsBegin (v), arcsEnd (v)).
      * \param[in] v a vertex
      */
  const Arc *
  arcsBegin (Index v) const
  {
    return arcs_.data () + offsets_[v];
  }

  /** \brief One past the last arc leaving vertex \a v.
      * \param[in] v a vertex
      */
  const Arc *
  arcsEnd (Index v) const
  {
    return arcs_.data () + offsets_[v + 1];
  }

  /** \brief Every undirected edge once, as (smaller vertex, larger vertex), ordered by the
      * smaller vertex, with its length.
      * \param[out] edges the edges
      * \param[out] weights the length of each edge
      */
  void
  getEdges (std::vector<Edge> &edges, std::vector<float> &weights) const;

  /** \brief Label the connected components.
      *
      * Components are numbered in the order of their smallest vertex, so vertex 0 lies in
      * component 0 and the labelling does not depend on the edge order.
      * \param[out] labels the component of each vertex
      * \param[out] sizes the number of vertices of each component
      * \return the number of components
      */
  std::size_t
  connectedComponents (std::vector<Index> &labels, std::vector<std::size_t> &sizes) const;

  /** \brief Label the connected components, as above, and list their vertices.
      * \param[out] labels the component of each vertex
      * \param[out] sizes the number of vertices of each component
      * \param[out] order every vertex, component after component in label order, each
      * component as breadthFirstOrder () from its smallest vertex lists it
      * \return the number of components
      */
  std::size_t
  connectedComponents (std::vector<Index> &labels, std::vector<std::size_t> &sizes, std::vector<Index> &order) const;

  /** \brief The largest connected component (ties: the one holding the lowest vertex).
      * \param[out] labels the component of each vertex, as connectedComponents () numbers them
      * \param[out] sizes the number of vertices of each component
      * \param[out] vertices the largest component's vertices, as breadthFirstOrder () from its
      * lowest vertex lists them
      * \return the label of that component; 0, with all outputs empty, for a graph without vertices
      */
  Index
  largestComponent (std::vector<Index> &labels, std::vector<std::size_t> &sizes, std::vector<Index> &vertices) const;

  /** \brief The vertices reachable from \a seed, in breadth-first order (arcs in stored
      * order), starting with \a seed; empty if \a seed is not a vertex.
      * \param[in] seed the start vertex
      */
  std::vector<Index>
  breadthFirstOrder (Index seed) const;

  /** \brief Shortest-path lengths from one vertex to all (Dijkstra's algorithm, as
      * ShortestPathSearch::distancesFrom; use that class for many runs).
      * \param[in] source the start vertex
      * \param[out] distances resized to the number of vertices; +inf where \a source cannot
      * reach; all +inf (after a PCL_ERROR) if \a source is not a vertex
      */
  void
  singleSourceDistances (pcl::index_t source, std::vector<float> &distances) const;

private:
  GeodesicGraph (std::vector<Index> &&offsets, std::vector<Arc> &&arcs);

  /** Arcs of vertex v: arcs_[offsets_[v]] … arcs_[offsets_[v + 1] − 1]; empty for no vertex. */
  std::vector<Index> offsets_;
  std::vector<Arc> arcs_;
};
} // namespace isomatch
} // namespace pcl
