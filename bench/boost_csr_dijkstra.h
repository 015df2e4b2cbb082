#pragma once

// Boost's Dijkstra used the efficient way, the plain-library peer of ShortestPathSearch: a
// compressed sparse row graph, dijkstra_shortest_paths_no_color_map_no_init (a 4-ary
// d_ary_heap_indirect) and a distance buffer kept from run to run.

#include <pcl_isomatch/geodesic_graph.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace bench
{
class BoostCSRDijkstra
{
public:
  explicit BoostCSRDijkstra (const GeodesicGraph &graph)
  {
    std::vector<GeodesicGraph::Edge> edges;
    std::vector<float> weights;
    graph.getEdges (edges, weights);
    // Both directions of every undirected edge.
    std::vector<std::pair<GeodesicGraph::Index, GeodesicGraph::Index>> arcs;
    std::vector<Weight> arc_weights;
    for (std::size_t e = 0; e < edges.size (); ++e)
    {
      arcs.emplace_back (edges[e].first, edges[e].second);
      arcs.emplace_back (edges[e].second, edges[e].first);
      arc_weights.push_back ({weights[e]});
      arc_weights.push_back ({weights[e]});
    }
    graph_ = Graph (boost::edges_are_unsorted_multi_pass, arcs.begin (), arcs.end (), arc_weights.begin (),
                    graph.getNumberOfVertices ());
    distances_.resize (graph.getNumberOfVertices ());
  }

  /** Distances from \a source to every vertex, +inf where unreachable. */
  const std::vector<float> &
  distancesFrom (GeodesicGraph::Index source)
  {
    constexpr float kInfinity = std::numeric_limits<float>::infinity ();
    std::fill (distances_.begin (), distances_.end (), kInfinity);
    distances_[source] = 0.f;
    boost::dijkstra_shortest_paths_no_color_map_no_init (
        graph_, source, boost::dummy_property_map (),
        boost::make_iterator_property_map (distances_.begin (), boost::get (boost::vertex_index, graph_)),
        boost::get (&Weight::value, graph_), boost::get (boost::vertex_index, graph_), std::less<float> (),
        std::plus<float> (), kInfinity, 0.f, boost::default_dijkstra_visitor ());
    return distances_;
  }

private:
  struct Weight
  {
    float value;
  };
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Weight>;
  Graph graph_;
  std::vector<float> distances_;
};
} // namespace bench
} // namespace isomatch
} // namespace pcl
