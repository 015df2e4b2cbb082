#include <pcl_isomatch/geodesic_graph.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

using pcl::isomatch::GeodesicGraph;

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity ();

// 0 —1— 1 —1— 2 —1— 3, plus a long shortcut 0 —5— 3 and a short one 1 —0.5— 3.
GeodesicGraph
pathWithShortcuts ()
{
  return GeodesicGraph::fromEdges (4, {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {1, 3}}, {1.f, 1.f, 1.f, 5.f, 0.5f});
}
} // namespace

TEST (GeodesicGraph, EmptyByDefault)
{
  const GeodesicGraph graph;
  EXPECT_EQ (graph.getNumberOfVertices (), 0u);
  EXPECT_EQ (graph.getNumberOfEdges (), 0u);
}

TEST (GeodesicGraph, CountsVerticesAndEdges)
{
  const GeodesicGraph graph = pathWithShortcuts ();
  EXPECT_EQ (graph.getNumberOfVertices (), 4u);
  EXPECT_EQ (graph.getNumberOfEdges (), 5u);
}

TEST (GeodesicGraph, DijkstraTakesTheShortestRoute)
{
  const GeodesicGraph graph = pathWithShortcuts ();
  std::vector<float> d;
  graph.singleSourceDistances (0, d);
  ASSERT_EQ (d.size (), 4u);
  EXPECT_EQ (d[0], 0.f);
  EXPECT_EQ (d[1], 1.f);
  EXPECT_EQ (d[2], 2.f);  // 0-1-2 and 0-1-3-2 = 2.5
  EXPECT_EQ (d[3], 1.5f); // 0-1-3 beats 0-3 (5) and 0-1-2-3 (3)

  graph.singleSourceDistances (3, d);
  EXPECT_EQ (d[0], 1.5f);
  EXPECT_EQ (d[1], 0.5f);
  EXPECT_EQ (d[2], 1.f);
}

TEST (GeodesicGraph, EdgesWorkBothWays)
{
  // Listed only as (2, 0): the distance from 0 must use it as well.
  const GeodesicGraph graph = GeodesicGraph::fromEdges (3, {{2, 0}, {2, 1}}, {3.f, 4.f});
  std::vector<float> d;
  graph.singleSourceDistances (0, d);
  EXPECT_EQ (d[2], 3.f);
  EXPECT_EQ (d[1], 7.f);
}

TEST (GeodesicGraph, ParallelEdgesUseTheShortest)
{
  const GeodesicGraph graph = GeodesicGraph::fromEdges (2, {{0, 1}, {1, 0}, {0, 1}}, {3.f, 2.f, 4.f});
  std::vector<float> d;
  graph.singleSourceDistances (1, d);
  EXPECT_EQ (d[0], 2.f);
}

TEST (GeodesicGraph, SelfLoopsAreDropped)
{
  const GeodesicGraph graph = GeodesicGraph::fromEdges (2, {{0, 0}, {0, 1}}, {0.f, 2.f});
  EXPECT_EQ (graph.getNumberOfEdges (), 1u);
  std::vector<float> d;
  graph.singleSourceDistances (0, d);
  EXPECT_EQ (d[1], 2.f);
}

TEST (GeodesicGraph, UnreachedVerticesAreInfinite)
{
  const GeodesicGraph graph = GeodesicGraph::fromEdges (5, {{0, 1}, {2, 3}}, {1.f, 1.f});
  std::vector<float> d;
  graph.singleSourceDistances (0, d);
  EXPECT_EQ (d[1], 1.f);
  EXPECT_EQ (d[2], kInf);
  EXPECT_EQ (d[3], kInf);
  EXPECT_EQ (d[4], kInf);
}

TEST (GeodesicGraph, DijkstraMatchesBellmanFordOnARandomGraph)
{
  // An independent computation: Bellman–Ford relaxation to a fixed point.
  const std::size_t n = 60;
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> weights;
  std::uint32_t state = 12345u;
  const auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int e = 0; e < 200; ++e)
  {
    edges.emplace_back (next () % n, next () % n);
    weights.push_back (static_cast<float> (next () % 1000) / 100.f);
  }
  const GeodesicGraph graph = GeodesicGraph::fromEdges (n, edges, weights);
  for (const pcl::index_t source : {0, 17, 59})
  {
    std::vector<float> expected (n, kInf);
    expected[source] = 0.f;
    for (bool changed = true; changed;)
    {
      changed = false;
      for (std::size_t e = 0; e < edges.size (); ++e)
        for (const auto &[u, v] : {edges[e], GeodesicGraph::Edge (edges[e].second, edges[e].first)})
          if (expected[u] + weights[e] < expected[v])
          {
            expected[v] = expected[u] + weights[e];
            changed = true;
          }
    }
    std::vector<float> d;
    graph.singleSourceDistances (source, d);
    for (std::size_t v = 0; v < n; ++v)
      if (std::isinf (expected[v]))
        EXPECT_TRUE (std::isinf (d[v])) << "vertex " << v;
      else
        EXPECT_NEAR (d[v], expected[v], 1e-4f * (1.f + expected[v])) << "vertex " << v;
  }
}

TEST (GeodesicGraph, ConnectedComponentsInOrderOfSmallestVertex)
{
  // Components {0, 3, 5}, {1, 4}, {2}, {6}: edges given out of order.
  const GeodesicGraph graph = GeodesicGraph::fromEdges (7, {{4, 1}, {5, 3}, {3, 0}}, {1.f, 1.f, 1.f});
  std::vector<GeodesicGraph::Index> labels;
  std::vector<std::size_t> sizes;
  ASSERT_EQ (graph.connectedComponents (labels, sizes), 4u);
  EXPECT_EQ (labels, (std::vector<GeodesicGraph::Index>{0, 1, 2, 0, 1, 0, 3}));
  EXPECT_EQ (sizes, (std::vector<std::size_t>{3, 2, 1, 1}));
}

TEST (GeodesicGraph, GetEdgesReturnsEachEdgeOnce)
{
  const GeodesicGraph graph = pathWithShortcuts ();
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> weights;
  graph.getEdges (edges, weights);
  EXPECT_EQ (edges, (std::vector<GeodesicGraph::Edge>{{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ (weights, (std::vector<float>{1.f, 5.f, 1.f, 0.5f, 1.f}));
}

TEST (GeodesicGraph, InvalidEdgeListsGiveAnEmptyGraph)
{
  EXPECT_EQ (GeodesicGraph::fromEdges (2, {{0, 2}}, {1.f}).getNumberOfVertices (), 0u);
  EXPECT_EQ (GeodesicGraph::fromEdges (2, {{0, 1}}, {-1.f}).getNumberOfVertices (), 0u);
  EXPECT_EQ (GeodesicGraph::fromEdges (2, {{0, 1}}, {std::nanf ("")}).getNumberOfVertices (), 0u);
  EXPECT_EQ (GeodesicGraph::fromEdges (2, {{0, 1}}, {kInf}).getNumberOfVertices (), 0u);
  EXPECT_EQ (GeodesicGraph::fromEdges (2, {{0, 1}}, {}).getNumberOfVertices (), 0u);
}

TEST (GeodesicGraph, InvalidSourceGivesAllInfinite)
{
  const GeodesicGraph graph = pathWithShortcuts ();
  std::vector<float> d;
  graph.singleSourceDistances (4, d);
  EXPECT_EQ (d, std::vector<float> (4, kInf));
  graph.singleSourceDistances (-1, d);
  EXPECT_EQ (d, std::vector<float> (4, kInf));
}

TEST (GeodesicGraph, InducedSubgraphRenumbersAndKeepsInnerEdges)
{
  // Vertices 3, 1, 2 of the path with shortcuts become 0, 1, 2; the edges to vertex 0 go.
  const GeodesicGraph sub = pathWithShortcuts ().inducedSubgraph ({3, 1, 2});
  EXPECT_EQ (sub.getNumberOfVertices (), 3u);
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> weights;
  sub.getEdges (edges, weights);
  // 3–1 (0.5), 3–2 (1) and 1–2 (1), as (0, 1), (0, 2) and (1, 2).
  std::map<GeodesicGraph::Edge, float> lengths;
  for (std::size_t e = 0; e < edges.size (); ++e)
    lengths[edges[e]] = weights[e];
  EXPECT_EQ (lengths, (std::map<GeodesicGraph::Edge, float>{{{0, 1}, 0.5f}, {{0, 2}, 1.f}, {{1, 2}, 1.f}}));
  std::vector<float> d;
  sub.singleSourceDistances (2, d);
  EXPECT_EQ (d, (std::vector<float>{1.f, 1.f, 0.f}));
}

TEST (GeodesicGraph, InducedSubgraphRejectsBadVertexLists)
{
  EXPECT_EQ (pathWithShortcuts ().inducedSubgraph ({0, 4}).getNumberOfVertices (), 0u);
  EXPECT_EQ (pathWithShortcuts ().inducedSubgraph ({1, 2, 1}).getNumberOfVertices (), 0u);
}

TEST (GeodesicGraph, BreadthFirstOrderFollowsTheArcs)
{
  // 0 —— 5, 0 —— 2, 5 —— 1, 2 —— 4, and 3 apart: levels {0}, {5, 2}, {1, 4}.
  const GeodesicGraph graph = GeodesicGraph::fromEdges (6, {{0, 5}, {0, 2}, {5, 1}, {2, 4}}, {1.f, 1.f, 1.f, 1.f});
  EXPECT_EQ (graph.breadthFirstOrder (0), (std::vector<GeodesicGraph::Index>{0, 5, 2, 1, 4}));
  EXPECT_EQ (graph.breadthFirstOrder (3), (std::vector<GeodesicGraph::Index>{3}));
  EXPECT_TRUE (graph.breadthFirstOrder (6).empty ());
}

TEST (GeodesicGraph, LargestComponentInBreadthFirstOrder)
{
  std::vector<GeodesicGraph::Index> labels, vertices;
  std::vector<std::size_t> sizes;
  // {0}, then {1, 2, 3, 4} (1 —— 4, 1 —— 2, 4 —— 3), then {5, 6}: the largest is not the first.
  const GeodesicGraph graph = GeodesicGraph::fromEdges (7, {{1, 4}, {5, 6}, {1, 2}, {4, 3}}, {1.f, 1.f, 1.f, 1.f});
  EXPECT_EQ (graph.largestComponent (labels, sizes, vertices), 1u);
  EXPECT_EQ (vertices, graph.breadthFirstOrder (1));
  EXPECT_EQ (vertices, (std::vector<GeodesicGraph::Index>{1, 4, 2, 3}));
  EXPECT_EQ (sizes, (std::vector<std::size_t>{1, 4, 2}));
  EXPECT_EQ (labels, (std::vector<GeodesicGraph::Index>{0, 1, 1, 1, 1, 2, 2}));
  // Ties go to the component holding the lowest vertex.
  const GeodesicGraph pairs = GeodesicGraph::fromEdges (4, {{2, 3}, {1, 0}}, {1.f, 1.f});
  EXPECT_EQ (pairs.largestComponent (labels, sizes, vertices), 0u);
  EXPECT_EQ (vertices, (std::vector<GeodesicGraph::Index>{0, 1}));
  EXPECT_EQ (GeodesicGraph ().largestComponent (labels, sizes, vertices), 0u);
  EXPECT_TRUE (vertices.empty ());
  EXPECT_TRUE (sizes.empty ());
}

TEST (GeodesicGraph, ComponentsListTheirVerticesInBreadthFirstOrder)
{
  // Components {0, 3, 5, 6, 7}, {1, 4}, {2}: 0 —— 5, 0 —— 3, 5 —— 7, 3 —— 6, and 4 —— 1.
  const GeodesicGraph graph =
      GeodesicGraph::fromEdges (8, {{0, 5}, {4, 1}, {0, 3}, {5, 7}, {3, 6}}, {1.f, 1.f, 1.f, 1.f, 1.f});
  std::vector<GeodesicGraph::Index> labels, order;
  std::vector<std::size_t> sizes;
  ASSERT_EQ (graph.connectedComponents (labels, sizes, order), 3u);
  EXPECT_EQ (labels, (std::vector<GeodesicGraph::Index>{0, 1, 2, 0, 1, 0, 0, 0}));
  EXPECT_EQ (sizes, (std::vector<std::size_t>{5, 2, 1}));
  // Each component as breadthFirstOrder lists it from its smallest vertex, one after another.
  std::vector<GeodesicGraph::Index> expected;
  for (const GeodesicGraph::Index smallest : {0u, 1u, 2u})
  {
    const auto component = graph.breadthFirstOrder (smallest);
    expected.insert (expected.end (), component.begin (), component.end ());
  }
  EXPECT_EQ (expected, (std::vector<GeodesicGraph::Index>{0, 5, 3, 7, 6, 1, 4, 2}));
  EXPECT_EQ (order, expected);

  // The last component has arcs, so its last scans look at vertices already queued after the
  // n-th one (a sanitized build checks they stay in bounds).
  const GeodesicGraph pairs = GeodesicGraph::fromEdges (4, {{2, 3}, {0, 1}}, {1.f, 1.f});
  ASSERT_EQ (pairs.connectedComponents (labels, sizes, order), 2u);
  EXPECT_EQ (order, (std::vector<GeodesicGraph::Index>{0, 1, 2, 3}));
  EXPECT_EQ (sizes, (std::vector<std::size_t>{2, 2}));
}
