#include "boost_dijkstra_oracle.h"
#include "instruction_set_test.h"
#include "sampled_surfaces.h"

#include "../src/batched_shortest_paths.h"
#include "../src/sweep_kernels.h"

#include <pcl_isomatch/detail/shortest_path_search.h>
#include <pcl_isomatch/esig_estimation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

using pcl::isomatch::BatchedShortestPaths;
using pcl::isomatch::GeodesicGraph;
using pcl::isomatch::ShortestPathSearch;
using Index = GeodesicGraph::Index;

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity ();

/** Equal bit for bit (so +inf equals +inf, and a one-ulp difference fails). */
::testing::AssertionResult
sameBits (const std::vector<float> &a, const std::vector<float> &b)
{
  if (a.size () != b.size ())
    return ::testing::AssertionFailure () << "sizes " << a.size () << " and " << b.size ();
  for (std::size_t v = 0; v < a.size (); ++v)
    if (std::memcmp (&a[v], &b[v], sizeof (float)) != 0)
      return ::testing::AssertionFailure () << "entry " << v << ": " << a[v] << " vs " << b[v];
  return ::testing::AssertionSuccess ();
}

/** A random graph with parallel edges, zero lengths, lengths of mixed magnitudes (so sums
  * round) and, for sparse ones, several components. */
GeodesicGraph
randomGraph (std::size_t vertices, std::size_t edges, unsigned seed)
{
  std::mt19937 generator (seed);
  std::vector<GeodesicGraph::Edge> list;
  std::vector<float> weights;
  for (std::size_t e = 0; e < edges; ++e)
  {
    list.emplace_back (generator () % vertices, generator () % vertices);
    const float u = sampled_surfaces::uniform (generator);
    weights.push_back (e % 17 == 0 ? 0.f : u * u * (e % 3 == 0 ? 100.f : 0.37f));
  }
  return GeodesicGraph::fromEdges (vertices, list, weights);
}

/** The eSIG of a uniform sample of the unit sphere. */
GeodesicGraph
sphereESIG (int points)
{
  const auto cloud = sampled_surfaces::sampleSphere (points, 11);
  pcl::isomatch::ESIGEstimation<pcl::PointNormal, pcl::PointNormal> esig;
  esig.setInputCloud (cloud);
  esig.setInputNormals (cloud);
  GeodesicGraph graph;
  EXPECT_TRUE (esig.compute (graph));
  return graph;
}
} // namespace

TEST (ShortestPathSearch, MatchesBoostOnRandomGraphs)
{
  for (const auto &[vertices, edges] : {std::pair<std::size_t, std::size_t>{50, 40}, {300, 1500}, {2000, 30000}})
  {
    const GeodesicGraph graph = randomGraph (vertices, edges, static_cast<unsigned> (vertices));
    const BoostDijkstraOracle oracle (graph);
    ShortestPathSearch search (graph);
    std::vector<float> distances;
    for (Index source = 0; source < vertices; source += static_cast<Index> (vertices / 7))
    {
      ASSERT_TRUE (search.distancesFrom (source, distances));
      EXPECT_TRUE (sameBits (distances, oracle.distancesFrom (source))) << vertices << " vertices, source " << source;
    }
  }
}

TEST (ShortestPathSearch, MatchesBoostOnAnESIG)
{
  const GeodesicGraph graph = sphereESIG (6000);
  const BoostDijkstraOracle oracle (graph);
  ShortestPathSearch search (graph);
  std::vector<float> distances, reference;
  for (const Index source : {0u, 1234u, 5999u})
  {
    ASSERT_TRUE (search.distancesFrom (source, distances));
    EXPECT_TRUE (sameBits (distances, oracle.distancesFrom (source))) << "source " << source;
    graph.singleSourceDistances (source, reference);
    EXPECT_TRUE (sameBits (distances, reference)) << "source " << source;
  }
}

TEST (ShortestPathSearch, LoweredFieldIsTheMinimumOfFullRuns)
{
  for (const bool esig : {false, true})
  {
    const GeodesicGraph graph = esig ? sphereESIG (6000) : randomGraph (3000, 20000, 5);
    const std::size_t n = graph.getNumberOfVertices ();
    const BoostDijkstraOracle oracle (graph);
    ShortestPathSearch search (graph);
    std::vector<float> field (n, kInf), expected (n, kInf);
    for (const Index source : {17u, 2500u, 40u, 1999u, 2000u, 1u})
    {
      const std::vector<float> full = oracle.distancesFrom (source);
      std::size_t lowered = 0;
      for (std::size_t v = 0; v < n; ++v)
        lowered += full[v] < expected[v];
      const bool source_was_zero = expected[source] == 0.f;
      for (std::size_t v = 0; v < n; ++v)
        expected[v] = std::min (expected[v], full[v]);
      // The run settles exactly the lowered vertices (and the source): it does not search the
      // whole graph once the field is low.
      EXPECT_EQ (search.lowerDistanceField (source, field), lowered + source_was_zero) << "source " << source;
      EXPECT_TRUE (sameBits (field, expected)) << (esig ? "eSIG" : "random graph") << ", source " << source;
    }
  }
}

TEST (ShortestPathSearch, LoweringPrunesTheSearch)
{
  // On a path 0 — 1 — … — 99 with unit edges, a field from vertex 0 lowered from vertex 99 changes
  // only the far half: 50 vertices (50 … 99) are strictly closer to 99.
  std::vector<GeodesicGraph::Edge> edges;
  for (Index v = 0; v + 1 < 100; ++v)
    edges.emplace_back (v, v + 1);
  const GeodesicGraph path = GeodesicGraph::fromEdges (100, edges, std::vector<float> (edges.size (), 1.f));
  ShortestPathSearch search (path);
  std::vector<float> field (100, kInf);
  EXPECT_EQ (search.lowerDistanceField (0, field), 100u);
  EXPECT_EQ (search.lowerDistanceField (99, field), 50u);
  for (Index v = 0; v < 100; ++v)
    EXPECT_EQ (field[v], static_cast<float> (std::min (v, 99 - v))) << v;
}

TEST (ShortestPathSearch, DistancesToTargetsMatchFullRuns)
{
  const GeodesicGraph graph = randomGraph (3000, 3600, 9); // sparse: some targets unreachable
  const BoostDijkstraOracle oracle (graph);
  ShortestPathSearch search (graph);
  std::mt19937 generator (4);
  std::vector<float> distances;
  bool saw_unreachable = false;
  for (int trial = 0; trial < 20; ++trial)
  {
    const Index source = generator () % 3000;
    std::vector<Index> targets;
    for (int t = 0; t < 1 + trial * 3; ++t)
      targets.push_back (generator () % 3000);
    targets.push_back (targets.front ()); // a repeat
    targets.push_back (source);
    ASSERT_TRUE (search.distancesTo (source, targets, distances));
    const std::vector<float> full = oracle.distancesFrom (source);
    std::vector<float> expected;
    for (const Index t : targets)
    {
      expected.push_back (full[t]);
      saw_unreachable |= std::isinf (full[t]);
    }
    EXPECT_TRUE (sameBits (distances, expected)) << "trial " << trial;
  }
  EXPECT_TRUE (saw_unreachable);
  // No targets: nothing to compute.
  ASSERT_TRUE (search.distancesTo (5, {}, distances));
  EXPECT_TRUE (distances.empty ());
}

TEST (ShortestPathSearch, RunsReuseTheirBuffersCleanly)
{
  // Interleaving the three kinds of runs, including ones stopped early, must not leak state
  // from one run into the next.
  const GeodesicGraph graph = sphereESIG (3000);
  const BoostDijkstraOracle oracle (graph);
  ShortestPathSearch search (graph);
  std::vector<float> distances, field (graph.getNumberOfVertices (), kInf);
  for (const Index source : {3u, 2999u, 1500u})
  {
    ASSERT_TRUE (search.distancesTo (source, {source + 1u - 2u * (source == 2999u)}, distances));
    search.lowerDistanceField (source, field);
    ASSERT_TRUE (search.distancesFrom (source, distances));
    EXPECT_TRUE (sameBits (distances, oracle.distancesFrom (source))) << "source " << source;
  }
}

TEST (ShortestPathSearch, RejectsVerticesOutOfRange)
{
  const GeodesicGraph graph = randomGraph (10, 20, 1);
  ShortestPathSearch search (graph);
  std::vector<float> distances{42.f}, field (10, kInf), short_field (9, kInf);
  EXPECT_FALSE (search.distancesFrom (10, distances));
  EXPECT_FALSE (search.distancesTo (10, {1}, distances));
  EXPECT_FALSE (search.distancesTo (1, {3, 10}, distances));
  EXPECT_EQ (distances, std::vector<float>{42.f});
  EXPECT_EQ (search.lowerDistanceField (10, field), 0u);
  EXPECT_EQ (search.lowerDistanceField (1, short_field), 0u);
  EXPECT_EQ (field, std::vector<float> (10, kInf));
  // The search still works after refusing.
  EXPECT_TRUE (search.distancesFrom (1, distances));
  EXPECT_EQ (distances[1], 0.f);
}

TEST (ShortestPathSearch, EmptyGraph)
{
  const GeodesicGraph graph;
  ShortestPathSearch search (graph);
  std::vector<float> distances;
  EXPECT_FALSE (search.distancesFrom (0, distances));
}

class BatchedShortestPathSweep : public EveryInstructionSet
{};
PCL_ISOMATCH_ON_EVERY_INSTRUCTION_SET (BatchedShortestPathSweep);

TEST_P (BatchedShortestPathSweep, EveryLaneMatchesBoost)
{
  // Random graphs: parallel edges, zero lengths, rounding sums and, for the sparse one, vertices
  // no source reaches. Full and partial batches, with a repeated source.
  using namespace pcl::isomatch::detail;
  const InstructionSet set = GetParam ();
  for (const auto &[vertices, edges] : {std::pair<std::size_t, std::size_t>{50, 40}, {300, 1500}, {2000, 30000}})
  {
    const GeodesicGraph graph = randomGraph (vertices, edges, static_cast<unsigned> (vertices) + 1);
    const BoostDijkstraOracle oracle (graph);
    for (const std::size_t count : {1u, 5u, 16u})
    {
      std::vector<Index> sources;
      for (std::size_t lane = 0; lane < count; ++lane)
        sources.push_back (static_cast<Index> ((lane * 7919 + count) % vertices));
      if (count == 5)
        sources[3] = sources[1];
      std::vector<float> labels;
      std::vector<std::uint8_t> stale;
      EXPECT_GE (sweepShortestPaths (graph, sources, labels, stale, set), 1u);
      ASSERT_EQ (labels.size (), vertices * kSweepLanes);
      for (int lane = 0; lane < kSweepLanes; ++lane)
      {
        std::vector<float> distances (vertices);
        for (std::size_t v = 0; v < vertices; ++v)
          distances[v] = labels[v * kSweepLanes + lane];
        const std::vector<float> expected = static_cast<std::size_t> (lane) < count
                                                ? oracle.distancesFrom (sources[lane])
                                                : std::vector<float> (vertices, kInf);
        EXPECT_TRUE (sameBits (distances, expected)) << vertices << " vertices, " << count << " sources, lane " << lane;
      }
    }
  }
}

TEST (BatchedShortestPaths, MatchesBoostOnAnESIGAndRunsAgain)
{
  // One object, two batches: the second must not see the first's labels.
  const GeodesicGraph graph = sphereESIG (6000);
  const BoostDijkstraOracle oracle (graph);
  BatchedShortestPaths batch (graph);
  for (const Index first : {0u, 3001u})
  {
    std::vector<Index> sources;
    for (Index lane = 0; lane < BatchedShortestPaths::kSources; ++lane)
      sources.push_back ((first + lane * 373) % 6000);
    ASSERT_TRUE (batch.compute (sources));
    EXPECT_GE (batch.getNumberOfSweeps (), 2u);
    for (int lane = 0; lane < BatchedShortestPaths::kSources; ++lane)
    {
      std::vector<float> distances (6000);
      for (Index v = 0; v < 6000; ++v)
        distances[v] = batch.distance (lane, v);
      EXPECT_TRUE (sameBits (distances, oracle.distancesFrom (sources[static_cast<std::size_t> (lane)])))
          << "batch from " << first << ", lane " << lane;
    }
  }
}

TEST (BatchedShortestPaths, RefusesBadSourcesAndKeepsTheLastDistances)
{
  const GeodesicGraph graph = randomGraph (300, 1500, 3);
  BatchedShortestPaths batch (graph);
  ASSERT_TRUE (batch.compute ({7}));
  const float kept = batch.distance (0, 100);
  EXPECT_FALSE (batch.compute ({}));
  EXPECT_FALSE (batch.compute (std::vector<Index> (BatchedShortestPaths::kSources + 1, 0)));
  EXPECT_FALSE (batch.compute ({1, 300}));
  EXPECT_EQ (batch.distance (0, 100), kept);
  EXPECT_EQ (batch.distance (0, 7), 0.f);
}
