#pragma once

// Boost's dijkstra_shortest_paths on an adjacency list built from a GeodesicGraph's edge list:
// the independent oracle for our own shortest-path code.

#include <pcl_isomatch/geodesic_graph.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <limits>
#include <vector>

class BoostDijkstraOracle
{
public:
  explicit BoostDijkstraOracle (const pcl::isomatch::GeodesicGraph &graph) : graph_ (graph.getNumberOfVertices ())
  {
    std::vector<pcl::isomatch::GeodesicGraph::Edge> edges;
    std::vector<float> weights;
    graph.getEdges (edges, weights);
    for (std::size_t e = 0; e < edges.size (); ++e)
      boost::add_edge (edges[e].first, edges[e].second, weights[e], graph_);
  }

  /** Distances from \a source to every vertex, +inf where unreachable. */
  std::vector<float>
  distancesFrom (std::size_t source) const
  {
    std::vector<float> distances (boost::num_vertices (graph_));
    boost::dijkstra_shortest_paths (
        graph_, source,
        boost::distance_map (
            boost::make_iterator_property_map (distances.begin (), boost::get (boost::vertex_index, graph_)))
            .distance_inf (std::numeric_limits<float>::infinity ()));
    return distances;
  }

private:
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, float>>;
  Graph graph_;
};
