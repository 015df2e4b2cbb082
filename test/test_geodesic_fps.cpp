#include "boost_dijkstra_oracle.h"
#include "sampled_surfaces.h"

#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/geodesic_fps.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <set>

using pcl::isomatch::GeodesicFPS;
using pcl::isomatch::GeodesicGraph;
using pcl::isomatch::SamplingMethod;

namespace
{
// A W×H grid with unit edges to the 4 neighbours: the geodesic distance is the Manhattan
// distance, a closed form every result can be checked against. Vertex v is at (v % W, v / W).
constexpr int kWidth = 40;
constexpr int kHeight = 25;

GeodesicGraph::ConstPtr
gridGraph (int width = kWidth, int height = kHeight, GeodesicGraph::Index first_vertex = 0,
           std::size_t extra_vertices = 0)
{
  std::vector<GeodesicGraph::Edge> edges;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const GeodesicGraph::Index v = first_vertex + y * width + x;
      if (x + 1 < width)
        edges.emplace_back (v, v + 1);
      if (y + 1 < height)
        edges.emplace_back (v, v + width);
    }
  const std::size_t vertices = first_vertex + width * height + extra_vertices;
  return std::make_shared<GeodesicGraph> (
      GeodesicGraph::fromEdges (vertices, edges, std::vector<float> (edges.size (), 1.f)));
}

float
manhattan (pcl::index_t a, pcl::index_t b)
{
  return static_cast<float> (std::abs (a % kWidth - b % kWidth) + std::abs (a / kWidth - b / kWidth));
}

/** The largest distance from a grid vertex to its nearest reference point. */
float
coveringRadius (const std::vector<pcl::index_t> &references)
{
  float radius = 0.f;
  for (pcl::index_t v = 0; v < kWidth * kHeight; ++v)
  {
    float nearest = std::numeric_limits<float>::infinity ();
    for (const pcl::index_t r : references)
      nearest = std::min (nearest, manhattan (v, r));
    radius = std::max (radius, nearest);
  }
  return radius;
}

struct Sample
{
  std::vector<pcl::index_t> references;
  Eigen::MatrixXf gdm;
};

Sample
sample (const GeodesicGraph::ConstPtr &graph, int n, SamplingMethod method = SamplingMethod::FARTHEST_POINT,
        unsigned seed = 0, unsigned threads = 0)
{
  GeodesicFPS fps;
  fps.setInputGraph (graph);
  fps.setNumberOfReferencePoints (n);
  fps.setSamplingMethod (method);
  fps.setSeed (seed);
  fps.setNumberOfThreads (threads);
  Sample result;
  EXPECT_TRUE (fps.compute (result.references, result.gdm));
  return result;
}

/** The eSIG of an ellipsoid sample (no symmetric ties; points in random order, so the
  * breadth-first renumbering differs from the input's) beside a small separate patch. */
GeodesicGraph::ConstPtr
surfaceGraph ()
{
  static const GeodesicGraph::ConstPtr graph = [] {
    const auto cloud = sampled_surfaces::sampleSphere (5000, 3);
    for (auto &p : *cloud)
    {
      p.getVector3fMap () = p.getVector3fMap ().cwiseProduct (Eigen::Vector3f (1.f, 0.7f, 0.4f));
      p.getNormalVector3fMap () =
          p.getNormalVector3fMap ().cwiseQuotient (Eigen::Vector3f (1.f, 0.7f, 0.4f)).normalized ();
    }
    const auto patch = sampled_surfaces::samplePlane (300, 4);
    for (auto &p : *patch)
      p.x += 3.f;
    *cloud += *patch;
    pcl::isomatch::ESIGEstimation<pcl::PointNormal, pcl::PointNormal> esig;
    esig.setInputCloud (cloud);
    esig.setInputNormals (cloud);
    auto result = std::make_shared<GeodesicGraph> ();
    EXPECT_TRUE (esig.compute (*result));
    return result;
  }();
  return graph;
}

/** The GDM as documented, from full Boost runs: entry (i, j) from the run of whichever of i and
  * j comes first in the row order, which is points 0 and 1, then the others by decreasing
  * max (d (0, ·), d (1, ·)), ties to the lower point. */
Eigen::MatrixXf
gdmFromFullRuns (const BoostDijkstraOracle &oracle, const std::vector<pcl::index_t> &references)
{
  const auto n = static_cast<int> (references.size ());
  std::vector<std::vector<float>> runs;
  for (const pcl::index_t r : references)
    runs.push_back (oracle.distancesFrom (static_cast<GeodesicGraph::Index> (r)));
  std::vector<int> order (n);
  std::iota (order.begin (), order.end (), 0);
  const auto key = [&] (int s) { return std::max (runs[0][references[s]], runs[1][references[s]]); };
  if (n > 2)
    std::stable_sort (order.begin () + 2, order.end (), [&] (int a, int b) { return key (a) > key (b); });
  std::vector<int> position (n);
  for (int k = 0; k < n; ++k)
    position[order[k]] = k;
  Eigen::MatrixXf gdm = Eigen::MatrixXf::Zero (n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        gdm (i, j) = position[i] < position[j] ? runs[i][references[j]] : runs[j][references[i]];
  return gdm;
}

/** Farthest point sampling as first written, with Boost's Dijkstra: a full run from every
  * point, the field as the minimum of full runs, chosen points marked −inf, ties to the first
  * vertex; the GDM from full runs as documented (gdmFromFullRuns). */
Sample
naiveFarthestPointSampling (const GeodesicGraph &graph, int n)
{
  std::vector<GeodesicGraph::Index> labels;
  std::vector<std::size_t> sizes;
  graph.connectedComponents (labels, sizes);
  const auto largest =
      static_cast<GeodesicGraph::Index> (std::max_element (sizes.begin (), sizes.end ()) - sizes.begin ());
  std::vector<pcl::index_t> component;
  for (std::size_t v = 0; v < labels.size (); ++v)
    if (labels[v] == largest)
      component.push_back (static_cast<pcl::index_t> (v));
  const auto farthest = [&] (const std::vector<float> &field) {
    pcl::index_t best = component.front ();
    for (const pcl::index_t v : component)
      if (field[v] > field[best])
        best = v;
    return best;
  };
  const BoostDijkstraOracle oracle (graph);
  Sample s;
  s.references.push_back (farthest (oracle.distancesFrom (component.front ())));
  std::vector<float> nearest (graph.getNumberOfVertices (), std::numeric_limits<float>::infinity ());
  for (int j = 0; j + 1 < n; ++j)
  {
    const std::vector<float> distances = oracle.distancesFrom (s.references[j]);
    for (std::size_t v = 0; v < nearest.size (); ++v)
      nearest[v] = std::min (nearest[v], distances[v]);
    nearest[s.references[j]] = -std::numeric_limits<float>::infinity ();
    s.references.push_back (farthest (nearest));
  }
  s.gdm = gdmFromFullRuns (oracle, s.references);
  return s;
}

bool
sameBits (const Eigen::MatrixXf &a, const Eigen::MatrixXf &b)
{
  return a.rows () == b.rows () && a.cols () == b.cols () &&
         std::memcmp (a.data (), b.data (), sizeof (float) * a.size ()) == 0;
}

void
expectGridGDM (const Sample &s)
{
  const auto n = static_cast<Eigen::Index> (s.references.size ());
  ASSERT_EQ (s.gdm.rows (), n);
  ASSERT_EQ (s.gdm.cols (), n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      EXPECT_EQ (s.gdm (i, j), manhattan (s.references[i], s.references[j])) << i << ", " << j;
}

bool
distinct (const std::vector<pcl::index_t> &references)
{
  return std::set<pcl::index_t> (references.begin (), references.end ()).size () == references.size ();
}
} // namespace

TEST (GeodesicFPS, StartsFromTheDiameterPair)
{
  // The double sweep from vertex 0 (a corner) finds the opposite corner, then vertex 0 again.
  const Sample s = sample (gridGraph (), 2);
  EXPECT_EQ (s.references, (std::vector<pcl::index_t>{kWidth * kHeight - 1, 0}));
  EXPECT_EQ (s.gdm (0, 1), static_cast<float> (kWidth - 1 + kHeight - 1));
}

TEST (GeodesicFPS, GDMIsTheGeodesicDistanceMatrix)
{
  const Sample s = sample (gridGraph (), 30);
  expectGridGDM (s); // symmetric with a zero diagonal, as the closed form is
  EXPECT_TRUE (distinct (s.references));
}

TEST (GeodesicFPS, EachPointIsTheFarthestFromTheEarlierOnes)
{
  const Sample s = sample (gridGraph (), 24);
  for (std::size_t m = 2; m < s.references.size (); ++m)
  {
    const std::vector<pcl::index_t> earlier (s.references.begin (), s.references.begin () + m);
    float distance_of_new = std::numeric_limits<float>::infinity ();
    for (const pcl::index_t r : earlier)
      distance_of_new = std::min (distance_of_new, manhattan (s.references[m], r));
    EXPECT_EQ (distance_of_new, coveringRadius (earlier)) << "point " << m;
  }
}

TEST (GeodesicFPS, CoveringRadiusShrinksAsNGrows)
{
  const Sample all = sample (gridGraph (), 64);
  float previous = std::numeric_limits<float>::infinity ();
  for (const int n : {2, 3, 4, 8, 16, 32, 64})
  {
    const Sample s = sample (gridGraph (), n);
    // FPS is incremental: the first n points do not depend on how many follow.
    EXPECT_TRUE (std::equal (s.references.begin (), s.references.end (), all.references.begin ()));
    const float radius = coveringRadius (s.references);
    EXPECT_LE (radius, previous) << "n = " << n;
    previous = radius;
  }
  EXPECT_LE (previous, 6.f); // 64 points spread over a 40×25 grid
}

TEST (GeodesicFPS, PointsAreSeparatedByAtLeastTheCoveringRadius)
{
  // Each point was at the covering radius of the earlier ones when added, and that radius only
  // shrinks: so no two points are closer than the final covering radius.
  for (const int n : {5, 17, 50})
  {
    const Sample s = sample (gridGraph (), n);
    EXPECT_TRUE (distinct (s.references));
    float closest = std::numeric_limits<float>::infinity ();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        closest = std::min (closest, s.gdm (i, j));
    EXPECT_GE (closest, coveringRadius (s.references)) << "n = " << n;
  }
}

TEST (GeodesicFPS, CoincidentVerticesArePickedOnce)
{
  // Five vertices at distance 0 from each other: FPS must still return five different ones.
  const auto graph = std::make_shared<GeodesicGraph> (
      GeodesicGraph::fromEdges (5, {{0, 1}, {1, 2}, {2, 3}, {3, 4}}, {0.f, 0.f, 0.f, 0.f}));
  const Sample s = sample (graph, 5);
  EXPECT_TRUE (distinct (s.references));
  EXPECT_TRUE (s.gdm.isZero ());
}

/** A cycle of \a n unit edges whose breadth-first order from vertex 0 is 0, n−1, 1, n−2, 2, …:
  * not the vertex order, so any tie the sampling breaks by the wrong order shows. */
GeodesicGraph::ConstPtr
zigZagCycle (GeodesicGraph::Index n)
{
  std::vector<GeodesicGraph::Edge> edges{{0, n - 1}};
  for (GeodesicGraph::Index v = 0; v + 1 < n; ++v)
    edges.emplace_back (v, v + 1);
  return std::make_shared<GeodesicGraph> (GeodesicGraph::fromEdges (n, edges, std::vector<float> (edges.size (), 1.f)));
}

TEST (GeodesicFPS, TiesGoToTheLowestVertex)
{
  // On the 8-cycle: 4 is farthest from 0, then 0 from 4; 2 and 6 tie, then 1, 3, 5, 7.
  EXPECT_EQ (sample (zigZagCycle (8), 8).references, (std::vector<pcl::index_t>{4, 0, 2, 6, 1, 3, 5, 7}));
}

TEST (GeodesicFPS, UniformSamplingDrawsAsDocumented)
{
  // A partial Fisher–Yates shuffle of the vertices in increasing order, each draw the modulo of
  // a 32-bit std::mt19937 output with the incomplete last block rejected.
  constexpr std::uint32_t n = 50;
  std::vector<pcl::index_t> vertices (n);
  for (std::uint32_t v = 0; v < n; ++v)
    vertices[v] = static_cast<pcl::index_t> (v);
  std::mt19937 generator (11);
  for (std::uint32_t i = 0; i < 10; ++i)
  {
    const std::uint32_t bound = n - i;
    std::uint32_t draw;
    do
      draw = static_cast<std::uint32_t> (generator ());
    while (draw < (0u - bound) % bound);
    std::swap (vertices[i], vertices[i + draw % bound]);
  }
  vertices.resize (10);
  EXPECT_EQ (sample (zigZagCycle (n), 10, SamplingMethod::UNIFORM, 11).references, vertices);
}

TEST (GeodesicFPS, UniformSamplingIsSeededAndDistinct)
{
  const auto graph = gridGraph ();
  const Sample a = sample (graph, 40, SamplingMethod::UNIFORM, 7);
  const Sample b = sample (graph, 40, SamplingMethod::UNIFORM, 7);
  const Sample c = sample (graph, 40, SamplingMethod::UNIFORM, 8);
  EXPECT_EQ (a.references, b.references);
  EXPECT_NE (a.references, c.references);
  EXPECT_TRUE (distinct (a.references));
  expectGridGDM (a);
}

TEST (GeodesicFPS, UniformSamplingIsUnbiased)
{
  // 500 seeds × 10 of 50 path vertices: each vertex is expected 100 times (sd ≈ 9).
  std::vector<GeodesicGraph::Edge> edges;
  for (GeodesicGraph::Index v = 0; v + 1 < 50; ++v)
    edges.emplace_back (v, v + 1);
  const auto path =
      std::make_shared<GeodesicGraph> (GeodesicGraph::fromEdges (50, edges, std::vector<float> (edges.size (), 1.f)));
  std::vector<int> counts (50, 0);
  for (unsigned seed = 0; seed < 500; ++seed)
    for (const pcl::index_t v : sample (path, 10, SamplingMethod::UNIFORM, seed).references)
      ++counts[v];
  for (int v = 0; v < 50; ++v)
  {
    EXPECT_GE (counts[v], 60) << "vertex " << v;
    EXPECT_LE (counts[v], 140) << "vertex " << v;
  }
}

TEST (GeodesicFPS, MatchesFullRunFarthestPointSamplingOnAnESIG)
{
  // Pruned field updates, batched rows and the renumbered component must change nothing:
  // the same points and the same GDM, bit for bit, as full Boost runs.
  testing::internal::CaptureStderr (); // the patch is dropped with a warning
  const Sample fast = sample (surfaceGraph (), 60);
  testing::internal::GetCapturedStderr ();
  const Sample naive = naiveFarthestPointSampling (*surfaceGraph (), 60);
  EXPECT_EQ (fast.references, naive.references);
  EXPECT_TRUE (sameBits (fast.gdm, naive.gdm));
}

TEST (GeodesicFPS, UniformGDMMatchesFullRuns)
{
  testing::internal::CaptureStderr ();
  const Sample s = sample (surfaceGraph (), 40, SamplingMethod::UNIFORM, 9);
  testing::internal::GetCapturedStderr ();
  EXPECT_TRUE (sameBits (s.gdm, gdmFromFullRuns (BoostDijkstraOracle (*surfaceGraph ()), s.references)));
  for (const pcl::index_t r : s.references)
    EXPECT_LT (r, 5000); // in the ellipsoid, the largest component
}

TEST (GeodesicFPS, FewPointsFollowTheRowOrderToo)
{
  // N = 1, 2 and 3: no row to order, one pair, one point after the two full rows; both sampling
  // methods, with and without surface distances.
  testing::internal::CaptureStderr ();
  const BoostDijkstraOracle oracle (*surfaceGraph ());
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
    for (const int n : {1, 2, 3})
    {
      const Sample s = sample (surfaceGraph (), n, method, 7, 2);
      ASSERT_EQ (s.references.size (), static_cast<std::size_t> (n));
      EXPECT_TRUE (sameBits (s.gdm, gdmFromFullRuns (oracle, s.references))) << n << " points";
      GeodesicFPS fps;
      fps.setInputGraph (surfaceGraph ());
      fps.setNumberOfReferencePoints (n);
      fps.setSamplingMethod (method);
      fps.setSeed (7);
      std::vector<pcl::index_t> references;
      Eigen::MatrixXf gdm;
      pcl::isomatch::RowMajorMatrixXf surface;
      ASSERT_TRUE (fps.compute (references, gdm, surface));
      EXPECT_EQ (references, s.references) << n << " points";
      EXPECT_TRUE (sameBits (gdm, s.gdm)) << n << " points";
    }
  testing::internal::GetCapturedStderr ();
}

TEST (GeodesicFPS, GDMIsExactOnAGridForAnyThreadCount)
{
  // On a 200×150 grid, 160 points make 10 batches of rows, shared among the threads, and 37 points
  // a last batch of 5. Every entry must be the Manhattan distance, with and without surface
  // distances, on 1 to 3 threads.
  constexpr int width = 200, height = 150;
  const auto graph = gridGraph (width, height);
  for (const int points : {160, 37})
    for (const bool with_surface_distances : {false, true})
      for (const unsigned threads : {1u, 2u, 3u})
      {
        GeodesicFPS fps;
        fps.setInputGraph (graph);
        fps.setNumberOfReferencePoints (points);
        fps.setNumberOfThreads (threads);
        std::vector<pcl::index_t> r;
        Eigen::MatrixXf gdm;
        pcl::isomatch::RowMajorMatrixXf surface;
        ASSERT_TRUE (with_surface_distances ? fps.compute (r, gdm, surface) : fps.compute (r, gdm));
        int wrong = 0;
        for (int i = 0; i < points; ++i)
          for (int j = 0; j < points; ++j)
            wrong += gdm (i, j) != static_cast<float> (std::abs (r[i] % width - r[j] % width) +
                                                       std::abs (r[i] / width - r[j] / width));
        EXPECT_EQ (wrong, 0) << points << " points, " << threads << " threads, surface distances "
                             << with_surface_distances;
      }
}

TEST (GeodesicFPS, ResultsAreTheSameForAnyThreadCount)
{
  testing::internal::CaptureStderr ();
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    const Sample one = sample (surfaceGraph (), 50, method, 3, 1);
    for (const unsigned threads : {2u, 3u})
    {
      const Sample more = sample (surfaceGraph (), 50, method, 3, threads);
      EXPECT_EQ (one.references, more.references) << threads << " threads";
      EXPECT_TRUE (sameBits (one.gdm, more.gdm)) << threads << " threads";
    }
  }
  testing::internal::GetCapturedStderr ();
}

TEST (GeodesicFPS, SamplesTheLargestComponent)
{
  // A 4×4 grid (vertices 0–15) and then the 40×25 grid (16–1015), plus 3 isolated vertices.
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> weights;
  for (const auto &part : {gridGraph (4, 4), gridGraph (kWidth, kHeight, 16, 3)})
  {
    std::vector<GeodesicGraph::Edge> part_edges;
    std::vector<float> part_weights;
    part->getEdges (part_edges, part_weights);
    edges.insert (edges.end (), part_edges.begin (), part_edges.end ());
    weights.insert (weights.end (), part_weights.begin (), part_weights.end ());
  }
  const auto graph = std::make_shared<GeodesicGraph> (GeodesicGraph::fromEdges (16 + 1000 + 3, edges, weights));
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    GeodesicFPS fps;
    fps.setInputGraph (graph);
    fps.setNumberOfReferencePoints (20);
    fps.setSamplingMethod (method);
    std::vector<pcl::index_t> references;
    Eigen::MatrixXf gdm;
    testing::internal::CaptureStderr ();
    ASSERT_TRUE (fps.compute (references, gdm));
    EXPECT_NE (testing::internal::GetCapturedStderr ().find ("dropping 19 vertices"), std::string::npos);
    EXPECT_EQ (fps.getNumberOfDroppedVertices (), 19u);
    for (const pcl::index_t r : references)
      EXPECT_TRUE (r >= 16 && r < 1016) << r;
    EXPECT_TRUE (gdm.allFinite ());
  }
}

TEST (GeodesicFPS, RejectsImpossibleRequests)
{
  std::vector<pcl::index_t> references{42};
  Eigen::MatrixXf gdm = Eigen::MatrixXf::Constant (1, 1, 42.f);
  const auto untouched = [&] { return references == std::vector<pcl::index_t>{42} && gdm (0, 0) == 42.f; };

  GeodesicFPS fps;
  EXPECT_FALSE (fps.compute (references, gdm)); // no graph
  fps.setInputGraph (std::make_shared<GeodesicGraph> ());
  EXPECT_FALSE (fps.compute (references, gdm)); // empty graph
  fps.setInputGraph (gridGraph (4, 4, 0, 10));  // largest component: 16 of 26 vertices
  fps.setNumberOfReferencePoints (17);
  EXPECT_FALSE (fps.compute (references, gdm));
  fps.setNumberOfReferencePoints (0);
  EXPECT_FALSE (fps.compute (references, gdm));
  EXPECT_TRUE (untouched ());
  fps.setNumberOfReferencePoints (16);
  EXPECT_TRUE (fps.compute (references, gdm));
  EXPECT_TRUE (distinct (references));
}

TEST (GeodesicFPS, SurfaceDistancesAreFullRunsFromEachReferencePoint)
{
  // Row i holds the distance from reference point i to every vertex of the input graph, as a
  // full Boost run finds it, and +inf for the dropped patch; the points and the GDM are the same
  // bits as without the surface distances, for any thread count.
  testing::internal::CaptureStderr ();
  const BoostDijkstraOracle oracle (*surfaceGraph ());
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
    for (const unsigned threads : {1u, 2u})
    {
      GeodesicFPS fps;
      fps.setInputGraph (surfaceGraph ());
      fps.setNumberOfReferencePoints (30);
      fps.setSamplingMethod (method);
      fps.setSeed (4);
      fps.setNumberOfThreads (threads);
      std::vector<pcl::index_t> references;
      Eigen::MatrixXf gdm;
      pcl::isomatch::RowMajorMatrixXf surface;
      ASSERT_TRUE (fps.compute (references, gdm, surface));
      const Sample without = sample (surfaceGraph (), 30, method, 4, threads);
      EXPECT_EQ (references, without.references);
      EXPECT_TRUE (sameBits (gdm, without.gdm));
      ASSERT_EQ (surface.rows (), 30);
      ASSERT_EQ (surface.cols (), static_cast<Eigen::Index> (surfaceGraph ()->getNumberOfVertices ()));
      for (int i = 0; i < 30; ++i)
      {
        const std::vector<float> expected = oracle.distancesFrom (references[i]);
        for (Eigen::Index v = 0; v < surface.cols (); ++v)
          ASSERT_EQ (surface (i, v), expected[static_cast<std::size_t> (v)]) << "row " << i << ", vertex " << v;
      }
      EXPECT_TRUE (std::isinf (surface (0, 5000))); // the patch
    }
  testing::internal::GetCapturedStderr ();
}
