#include "sampled_surfaces.h"

#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/impl/esig_estimation.hpp>

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>

using pcl::isomatch::ESIGEstimation;
using pcl::isomatch::GeodesicGraph;
using Cloud = pcl::PointCloud<pcl::PointNormal>;
using namespace sampled_surfaces;

namespace
{
using Estimation = ESIGEstimation<pcl::PointNormal, pcl::PointNormal>;

/** The q-quantile of sorted values by linear interpolation between order statistics: the
  * definition, against which the fence's selection is checked. */
float
sortedQuantile (const std::vector<float> &sorted, double q)
{
  const double position = q * static_cast<double> (sorted.size () - 1);
  const auto below = static_cast<std::size_t> (position);
  const double fraction = position - static_cast<double> (below);
  return sorted[below] +
         static_cast<float> (fraction) * (sorted[std::min (below + 1, sorted.size () - 1)] - sorted[below]);
}

/** An estimator of the surfels' eSIG with default settings. */
Estimation
estimationFor (const Cloud::ConstPtr &cloud)
{
  Estimation esig;
  esig.setInputCloud (cloud);
  esig.setInputNormals (cloud);
  return esig;
}

GeodesicGraph
buildESIG (const Cloud::ConstPtr &cloud, float max_normal_angle = pcl::isomatch::kPaperMaxNormalAngle,
           unsigned threads = 0)
{
  Estimation esig = estimationFor (cloud);
  esig.setMaxNormalAngle (max_normal_angle);
  esig.setNumberOfThreads (threads);
  GeodesicGraph graph;
  EXPECT_TRUE (esig.compute (graph));
  return graph;
}

std::size_t
componentCount (const GeodesicGraph &graph)
{
  std::vector<GeodesicGraph::Index> labels;
  std::vector<std::size_t> sizes;
  return graph.connectedComponents (labels, sizes);
}

struct EdgeList
{
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> weights;
};

EdgeList
edgesOf (const GeodesicGraph &graph)
{
  EdgeList list;
  graph.getEdges (list.edges, list.weights);
  return list;
}

struct RelativeError
{
  double mean = 0, max = 0;
};

/** Graph distances against a closed form from 20 sources, over all pairs at least
  * \a min_distance apart (about ten sample spacings: closer pairs are dominated by the
  * zig-zag of a path through a few samples). */
RelativeError
geodesicError (const Cloud &cloud, const GeodesicGraph &graph, double min_distance,
               const std::function<double (const pcl::PointNormal &, const pcl::PointNormal &)> &geodesic)
{
  RelativeError error;
  double error_sum = 0;
  std::size_t pairs = 0;
  std::vector<float> distances;
  for (int s = 0; s < 20; ++s)
  {
    const pcl::index_t source = (s * 7919) % static_cast<int> (cloud.size ());
    graph.singleSourceDistances (source, distances);
    for (std::size_t v = 0; v < cloud.size (); ++v)
    {
      const double truth = geodesic (cloud[source], cloud[v]);
      if (truth < min_distance)
        continue;
      const double relative = std::abs (distances[v] - truth) / truth;
      error_sum += relative;
      error.max = std::max (error.max, relative);
      ++pairs;
    }
  }
  EXPECT_GT (pairs, 0u);
  error.mean = error_sum / static_cast<double> (std::max<std::size_t> (pairs, 1));
  return error;
}

double
planeDistance (const pcl::PointNormal &p, const pcl::PointNormal &q)
{
  return std::hypot (static_cast<double> (p.x) - q.x, static_cast<double> (p.y) - q.y);
}
} // namespace

// Stated accuracy of the default eSIG (k = 6, 60°) on uniform samples with exact normals:
// for pairs at least about ten sample spacings apart, the mean relative error of the graph
// distance is at most 1.5 % and the largest at most 12 %. (The tests print what they measure,
// 0.8–0.9 % and 8–9 %; the error is mostly a uniform stretch of zig-zag paths, which the GDM
// normalisation removes.)
constexpr double kMaxMeanRelativeError = 0.015;
constexpr double kMaxRelativeError = 0.12;

void
expectStatedAccuracy (const RelativeError &error)
{
  std::cout << "relative error of graph distances: mean " << 100 * error.mean << " %, max " << 100 * error.max
            << " %\n";
  EXPECT_LE (error.mean, kMaxMeanRelativeError);
  EXPECT_LE (error.max, kMaxRelativeError);
}

TEST (ESIGEstimation, PlaneDistancesAreEuclidean)
{
  const Cloud::Ptr cloud = samplePlane (10000, 7); // spacing ≈ 0.01
  const GeodesicGraph graph = buildESIG (cloud);
  EXPECT_EQ (componentCount (graph), 1u);
  expectStatedAccuracy (geodesicError (*cloud, graph, 0.1, planeDistance));

  // On a plane no path can be shorter than the straight segment.
  std::vector<float> distances;
  graph.singleSourceDistances (0, distances);
  for (std::size_t v = 0; v < cloud->size (); ++v)
    EXPECT_GE (distances[v], planeDistance ((*cloud)[0], (*cloud)[v]) * (1 - 1e-5)) << "vertex " << v;
}

TEST (ESIGEstimation, MoreNeighboursGiveShorterDetours)
{
  const Cloud::Ptr cloud = samplePlane (10000, 7);
  double previous = std::numeric_limits<double>::infinity ();
  for (const int k : {4, 6, 8})
  {
    Estimation esig = estimationFor (cloud);
    esig.setKSearch (k);
    GeodesicGraph graph;
    ASSERT_TRUE (esig.compute (graph));
    const double mean = geodesicError (*cloud, graph, 0.1, planeDistance).mean;
    EXPECT_LT (mean, previous) << "k = " << k;
    previous = mean;
  }
}

TEST (ESIGEstimation, CylinderDistancesAreUnrolledDistances)
{
  constexpr float radius = 0.25f;
  const Cloud::Ptr cloud = sampleCylinder (15000, radius, 7); // spacing ≈ 0.01
  const GeodesicGraph graph = buildESIG (cloud);
  EXPECT_EQ (componentCount (graph), 1u);
  expectStatedAccuracy (geodesicError (*cloud, graph, 0.1, [] (const pcl::PointNormal &p, const pcl::PointNormal &q) {
    return cylinderGeodesic (p, q, radius);
  }));
}

TEST (ESIGEstimation, SphereDistancesAreGreatCircles)
{
  const Cloud::Ptr cloud = sampleSphere (20000, 7); // spacing ≈ 0.025
  const GeodesicGraph graph = buildESIG (cloud);
  EXPECT_EQ (componentCount (graph), 1u);
  expectStatedAccuracy (geodesicError (*cloud, graph, 0.3, sphereGeodesic));
}

TEST (ESIGEstimation, MatchesBruteForceConstruction)
{
  // Uneven density (a dense patch, a sparse square, a few points hovering above), tilted and
  // randomly flipped normals: all three edge tests matter. The brute force checks every pair.
  std::mt19937 generator (3);
  Cloud::Ptr cloud (new Cloud);
  const auto tiltedNormal = [&] {
    Eigen::Vector3f n (3.f * uniform (generator) - 1.5f, 3.f * uniform (generator) - 1.5f, 1.f);
    n.normalize ();
    return uniform (generator) < 0.5f ? n : Eigen::Vector3f (-n);
  };
  const auto add = [&] (float x, float y, float z) {
    const Eigen::Vector3f n = tiltedNormal ();
    cloud->push_back (surfel (x, y, z, n.x (), n.y (), n.z ()));
  };
  for (int i = 0; i < 400; ++i)
    add (0.3f * uniform (generator), 0.3f * uniform (generator), 0.f);
  for (int i = 0; i < 200; ++i)
    add (uniform (generator), uniform (generator), 0.05f * uniform (generator));
  for (int i = 0; i < 6; ++i)
    add (0.1f + 0.02f * static_cast<float> (i), 0.15f, 0.5f);

  constexpr int k = 6;
  constexpr float max_angle = 0.9f; // about 52°
  const std::size_t n = cloud->size ();
  const auto squared = [&] (std::size_t i, std::size_t j) {
    const Eigen::Vector3f d = (*cloud)[i].getVector3fMap () - (*cloud)[j].getVector3fMap ();
    return d.squaredNorm ();
  };
  std::vector<float> radius (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::vector<float> others;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i)
        others.push_back (squared (i, j));
    std::nth_element (others.begin (), others.begin () + (k - 1), others.end ());
    radius[i] = std::sqrt (others[k - 1]);
  }
  std::vector<std::pair<GeodesicGraph::Edge, float>> candidates;
  std::size_t cut_by_normals = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const float length = std::sqrt (squared (i, j));
      if (length > radius[i] + radius[j])
        continue;
      const float cosine = std::abs (
          (*cloud)[i].getNormalVector3fMap ().normalized ().dot ((*cloud)[j].getNormalVector3fMap ().normalized ()));
      if (cosine < std::cos (max_angle))
      {
        ++cut_by_normals;
        continue;
      }
      candidates.push_back ({{static_cast<GeodesicGraph::Index> (i), static_cast<GeodesicGraph::Index> (j)}, length});
    }
  std::vector<float> lengths;
  for (const auto &c : candidates)
    lengths.push_back (c.second);
  std::sort (lengths.begin (), lengths.end ());
  const float q3 = sortedQuantile (lengths, 0.75);
  const float fence = q3 + 1.5f * (q3 - sortedQuantile (lengths, 0.25));
  EdgeList expected;
  for (const auto &c : candidates)
    if (c.second <= fence)
    {
      expected.edges.push_back (c.first);
      expected.weights.push_back (c.second);
    }
  ASSERT_GT (cut_by_normals, 0u);
  ASSERT_LT (expected.edges.size (), candidates.size ()) << "the fence should prune the hovering points' edges";

  Estimation esig = estimationFor (cloud);
  esig.setKSearch (k);
  esig.setMaxNormalAngle (max_angle);
  GeodesicGraph graph;
  ASSERT_TRUE (esig.compute (graph));
  EdgeList actual = edgesOf (graph);
  std::vector<std::pair<GeodesicGraph::Edge, float>> sorted;
  for (std::size_t e = 0; e < actual.edges.size (); ++e)
    sorted.push_back ({actual.edges[e], actual.weights[e]});
  std::sort (sorted.begin (), sorted.end ());
  ASSERT_EQ (sorted.size (), expected.edges.size ());
  for (std::size_t e = 0; e < sorted.size (); ++e)
  {
    EXPECT_EQ (sorted[e].first, expected.edges[e]);
    EXPECT_NEAR (sorted[e].second, expected.weights[e], 1e-6f);
  }
}

TEST (ESIGEstimation, FenceQuartilesAreTheSortedOrderStatistics)
{
  // Lengths of every magnitude, with zeros of both signs and repeats, so buckets of the
  // selection hold one, many or all values.
  std::mt19937 generator (3);
  for (const std::size_t size : {1u, 2u, 3u, 4u, 5u, 17u, 1000u, 20001u})
    for (const int repeats : {1, 50})
    {
      std::vector<float> values;
      while (values.size () < size)
      {
        const float exponent = static_cast<float> (generator () % 60) - 30.f;
        const float zero = generator () % 2 == 0 ? 0.f : -0.f;
        const float value = generator () % 11 == 0 ? zero : uniform (generator) * std::pow (10.f, exponent);
        for (int r = 0; r < repeats && values.size () < size; ++r)
          values.push_back (value);
      }
      std::shuffle (values.begin (), values.end (), generator);
      const auto [q1, q3] = pcl::isomatch::detail::quantiles (values, 0.25, 0.75);
      std::sort (values.begin (), values.end ());
      EXPECT_EQ (q1, sortedQuantile (values, 0.25)) << size << " values, repeats " << repeats;
      EXPECT_EQ (q3, sortedQuantile (values, 0.75)) << size << " values, repeats " << repeats;
    }
}

TEST (ESIGEstimation, NormalCheckCutsPerpendicularSheets)
{
  // An L-shaped fold with a gap smaller than the spheres of influence: without the normal test
  // the two sheets are joined across it, with it they are not.
  std::mt19937 generator (5);
  Cloud::Ptr cloud (new Cloud);
  constexpr int per_sheet = 4000; // spacing ≈ 0.016, sphere radius ≈ 0.02
  for (int i = 0; i < per_sheet; ++i)
    cloud->push_back (surfel (0.01f + uniform (generator), uniform (generator), 0.f, 0.f, 0.f, 1.f));
  for (int i = 0; i < per_sheet; ++i)
    cloud->push_back (surfel (0.f, uniform (generator), 0.01f + uniform (generator), 1.f, 0.f, 0.f));
  const auto crossingEdges = [] (const GeodesicGraph &graph) {
    std::size_t crossing = 0;
    for (const auto &[u, v] : edgesOf (graph).edges)
      crossing += (u < per_sheet) != (v < per_sheet);
    return crossing;
  };

  const GeodesicGraph with_check = buildESIG (cloud);
  EXPECT_EQ (crossingEdges (with_check), 0u);
  EXPECT_EQ (componentCount (with_check), 2u);

  const GeodesicGraph without_check = buildESIG (cloud, static_cast<float> (M_PI / 2));
  EXPECT_GT (crossingEdges (without_check), 0u);
  EXPECT_EQ (componentCount (without_check), 1u);
}

TEST (ESIGEstimation, FlippedNormalsDoNotCutEdges)
{
  const Cloud::Ptr cloud = samplePlane (3000, 11);
  Cloud::Ptr flipped (new Cloud (*cloud));
  std::mt19937 generator (2);
  for (auto &p : *flipped)
    if (uniform (generator) < 0.5f)
      p.getNormalVector3fMap () *= -1.f;
  const EdgeList original = edgesOf (buildESIG (cloud));
  const EdgeList with_flips = edgesOf (buildESIG (flipped));
  EXPECT_EQ (with_flips.edges, original.edges);
  EXPECT_EQ (with_flips.weights, original.weights);
}

TEST (ESIGEstimation, SameGraphForAnyThreadCount)
{
  const Cloud::Ptr cloud = sampleSphere (5000, 13);
  const EdgeList one = edgesOf (buildESIG (cloud, pcl::isomatch::kPaperMaxNormalAngle, 1));
  const EdgeList three = edgesOf (buildESIG (cloud, pcl::isomatch::kPaperMaxNormalAngle, 3));
  EXPECT_EQ (one.edges, three.edges);
  EXPECT_EQ (one.weights, three.weights);
}

TEST (ESIGEstimation, IndicesSelectTheVertices)
{
  // The graph of every second point equals the graph of the cloud made of those points.
  const Cloud::Ptr cloud = samplePlane (4000, 17);
  pcl::IndicesPtr every_second (new pcl::Indices);
  Cloud::Ptr subset (new Cloud);
  for (std::size_t i = 0; i < cloud->size (); i += 2)
  {
    every_second->push_back (static_cast<pcl::index_t> (i));
    subset->push_back ((*cloud)[i]);
  }
  Estimation esig = estimationFor (cloud);
  esig.setIndices (every_second);
  GeodesicGraph graph;
  ASSERT_TRUE (esig.compute (graph));
  EXPECT_EQ (graph.getNumberOfVertices (), subset->size ());
  const EdgeList from_indices = edgesOf (graph);
  const EdgeList from_subset = edgesOf (buildESIG (subset));
  EXPECT_EQ (from_indices.edges, from_subset.edges);
  EXPECT_EQ (from_indices.weights, from_subset.weights);
}

TEST (ESIGEstimation, ReusesAGivenSearchTree)
{
  const Cloud::Ptr cloud = samplePlane (2000, 19);
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree (new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud (cloud);
  Estimation esig = estimationFor (cloud);
  esig.setSearchMethod (tree);
  GeodesicGraph graph;
  ASSERT_TRUE (esig.compute (graph));
  EXPECT_EQ (esig.getSearchMethod (), tree);
  EXPECT_EQ (edgesOf (graph).edges, edgesOf (buildESIG (cloud)).edges);
}

TEST (ESIGEstimation, GridAndKdTreeGiveTheSameGraph)
{
  // Without a search method the eSIG searches its own grid; a pcl::search::KdTree is the
  // oracle, and the graphs must agree bit for bit: on uneven density with points hovering far
  // above, with unusable and coincident points, on a subset given by indices, and with a
  // cluster so far away that the grid's cell coordinates are clamped.
  std::mt19937 generator (8);
  Cloud::Ptr cloud = sampleSphere (5000, 41);
  for (int i = 0; i < 1500; ++i)
    cloud->push_back (surfel (0.2f * uniform (generator), 0.2f * uniform (generator), 1.2f, 0.f, 0.f, 1.f));
  for (int i = 0; i < 8; ++i)
    cloud->push_back (
        surfel (uniform (generator), uniform (generator), 3.f + 4.f * uniform (generator), 0.f, 0.f, 1.f));
  for (int copy = 0; copy < 9; ++copy)
    cloud->push_back ((*cloud)[5]);
  const Cloud::Ptr far = samplePlane (800, 43);
  for (auto &p : *far)
    p.x += 1e7f;
  *cloud += *far;
  (*cloud)[10].y = std::numeric_limits<float>::quiet_NaN ();
  (*cloud)[11].getNormalVector3fMap () = Eigen::Vector3f::Zero ();
  cloud->is_dense = false;
  pcl::IndicesPtr every_third (new pcl::Indices);
  for (std::size_t i = 0; i < cloud->size (); i += 3)
    every_third->push_back (static_cast<pcl::index_t> (i));

  for (const pcl::IndicesPtr &indices : {pcl::IndicesPtr (), every_third})
  {
    const auto graphWith = [&] (const Estimation::KdTreePtr &tree) {
      Estimation esig = estimationFor (cloud);
      if (indices)
        esig.setIndices (indices);
      esig.setSearchMethod (tree);
      esig.setNumberOfThreads (2);
      GeodesicGraph graph;
      EXPECT_TRUE (esig.compute (graph));
      return edgesOf (graph);
    };
    const EdgeList grid = graphWith (nullptr);
    const EdgeList tree = graphWith (Estimation::KdTreePtr (new pcl::search::KdTree<pcl::PointNormal>));
    EXPECT_GT (grid.edges.size (), 10000u);
    EXPECT_EQ (grid.edges, tree.edges) << (indices ? "every third point" : "all points");
    EXPECT_EQ (grid.weights, tree.weights) << (indices ? "every third point" : "all points");
  }
}

TEST (ESIGEstimation, UnusablePointsBecomeIsolatedVertices)
{
  Cloud::Ptr cloud = samplePlane (2000, 23);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  (*cloud)[10].x = nan;
  (*cloud)[20].getNormalVector3fMap () = Eigen::Vector3f::Zero ();
  (*cloud)[30].normal_y = nan;
  cloud->is_dense = false;
  const GeodesicGraph graph = buildESIG (cloud);
  ASSERT_EQ (graph.getNumberOfVertices (), cloud->size ());
  std::vector<GeodesicGraph::Index> labels;
  std::vector<std::size_t> sizes;
  graph.connectedComponents (labels, sizes);
  for (const std::size_t isolated : {10, 20, 30})
    EXPECT_EQ (sizes[labels[isolated]], 1u) << "point " << isolated;
  EXPECT_EQ (*std::max_element (sizes.begin (), sizes.end ()), cloud->size () - 3);
}

TEST (ESIGEstimation, CoincidentPointsAreAtDistanceZero)
{
  // Ten copies of one point: more than k + 1, so their spheres have radius 0.
  Cloud::Ptr cloud = samplePlane (2000, 37);
  for (int copy = 0; copy < 9; ++copy)
    cloud->push_back ((*cloud)[0]);
  const GeodesicGraph graph = buildESIG (cloud);
  EXPECT_EQ (componentCount (graph), 1u);
  std::vector<float> distances;
  graph.singleSourceDistances (0, distances);
  for (std::size_t copy = 2000; copy < cloud->size (); ++copy)
    EXPECT_EQ (distances[copy], 0.f) << "copy " << copy;
}

TEST (ESIGEstimation, RejectsInvalidInput)
{
  const Cloud::Ptr cloud = samplePlane (100, 29);
  GeodesicGraph graph = GeodesicGraph::fromEdges (1, {}, {});
  const auto fails = [&graph] (Estimation &esig) {
    return !esig.compute (graph) && graph.getNumberOfVertices () == 1; // untouched
  };
  {
    Estimation no_input;
    EXPECT_TRUE (fails (no_input));
  }
  {
    Estimation empty;
    empty.setInputCloud (Cloud::Ptr (new Cloud));
    empty.setInputNormals (Cloud::Ptr (new Cloud));
    EXPECT_TRUE (fails (empty));
  }
  Estimation esig;
  esig.setInputCloud (cloud);
  EXPECT_TRUE (fails (esig)); // no normals
  esig.setInputNormals (samplePlane (99, 29));
  EXPECT_TRUE (fails (esig)); // one normal short
  esig.setInputNormals (cloud);
  esig.setKSearch (100);
  EXPECT_TRUE (fails (esig)); // k must be below the number of points
  esig.setKSearch (0);
  EXPECT_TRUE (fails (esig));
  esig.setKSearch (99);
  EXPECT_TRUE (esig.compute (graph)); // the largest valid k
  esig.setMaxNormalAngle (-0.1f);
  EXPECT_FALSE (esig.compute (graph));
  esig.setMaxNormalAngle (1.f);
  esig.setFenceFactor (-1.f);
  EXPECT_FALSE (esig.compute (graph));
  esig.setFenceFactor (std::numeric_limits<float>::infinity ());
  EXPECT_TRUE (esig.compute (graph));
}

// Squared float distances underflow on a surface 1e-22 across and overflow on one 1e25 across,
// and every sphere of influence meets every other when all points coincide: such clouds are
// refused, rather than turned into a graph of wrong or quadratically many edges.
TEST (ESIGEstimation, RefusesSurfacesFloatDistancesCannotMeasure)
{
  const auto buildsAt = [] (float scale, GeodesicGraph &graph) {
    const Cloud::Ptr cloud = samplePlane (100, 29);
    for (auto &p : *cloud)
      p.getVector3fMap () *= scale;
    Estimation esig;
    esig.setInputCloud (cloud);
    esig.setInputNormals (cloud);
    return esig.compute (graph);
  };
  for (const float scale : {1e-22f, 0.f, 1e25f})
  {
    GeodesicGraph graph = GeodesicGraph::fromEdges (1, {}, {});
    EXPECT_FALSE (buildsAt (scale, graph)) << "scale " << scale;
    EXPECT_EQ (graph.getNumberOfVertices (), 1u) << "scale " << scale;
  }
  // The ends of the range still measure.
  for (const float scale : {1e-14f, 1e14f})
  {
    GeodesicGraph graph;
    EXPECT_TRUE (buildsAt (scale, graph)) << "scale " << scale;
  }
}

TEST (ESIGEstimation, WorksWithSeparateNormals)
{
  const Cloud::Ptr surfels = samplePlane (1000, 31);
  pcl::PointCloud<pcl::PointXYZ>::Ptr points (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  for (const auto &s : *surfels)
  {
    points->push_back (pcl::PointXYZ (s.x, s.y, s.z));
    normals->push_back (pcl::Normal (s.normal_x, s.normal_y, s.normal_z));
  }
  ESIGEstimation<pcl::PointXYZ, pcl::Normal> esig;
  esig.setInputCloud (points);
  esig.setInputNormals (normals);
  GeodesicGraph graph;
  ASSERT_TRUE (esig.compute (graph));
  EXPECT_EQ (edgesOf (graph).edges, edgesOf (buildESIG (surfels)).edges);
}
