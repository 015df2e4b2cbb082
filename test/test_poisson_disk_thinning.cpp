#include "sampled_surfaces.h"

#include <pcl_isomatch/poisson_disk_thinning.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

using pcl::isomatch::PoissonDiskThinning;
using Cloud = pcl::PointCloud<pcl::PointNormal>;
using namespace sampled_surfaces;

namespace
{
struct Thinned
{
  pcl::Indices kept;
  float radius = 0.f;
};

Thinned
thin (const Cloud::ConstPtr &cloud, std::size_t max_points, const pcl::IndicesPtr &indices = nullptr)
{
  PoissonDiskThinning<pcl::PointNormal> thinning;
  thinning.setInputCloud (cloud);
  if (indices)
    thinning.setIndices (indices);
  thinning.setMaxPoints (max_points);
  Thinned result;
  thinning.filter (result.kept);
  result.radius = thinning.getRadius ();
  return result;
}

/** The greedy sample by brute force: the candidates in the documented order (coordinate hash,
  * then position), each against every point kept so far; returned in candidate order. */
pcl::Indices
bruteForceThinning (const Cloud &cloud, const pcl::Indices &candidates, float radius)
{
  std::vector<std::tuple<std::uint64_t, std::size_t, pcl::index_t>> order;
  for (std::size_t position = 0; position < candidates.size (); ++position)
    order.emplace_back (
        PoissonDiskThinning<pcl::PointNormal>::coordinateHash (cloud[candidates[position]].getVector3fMap ()), position,
        candidates[position]);
  std::sort (order.begin (), order.end ());
  std::vector<std::pair<std::size_t, pcl::index_t>> kept_positions;
  pcl::Indices kept;
  for (const auto &[hash, position, i] : order)
  {
    if (!pcl::isFinite (cloud[i]))
      continue;
    bool conflict = false;
    for (const pcl::index_t j : kept)
      conflict |= (cloud[i].getVector3fMap () - cloud[j].getVector3fMap ()).squaredNorm () < radius * radius;
    if (!conflict)
    {
      kept.push_back (i);
      kept_positions.emplace_back (position, i);
    }
  }
  std::sort (kept_positions.begin (), kept_positions.end ());
  kept.clear ();
  for (const auto &[position, i] : kept_positions)
    kept.push_back (i);
  return kept;
}

pcl::Indices
allIndices (const Cloud &cloud)
{
  pcl::Indices all (cloud.size ());
  for (std::size_t i = 0; i < cloud.size (); ++i)
    all[i] = static_cast<pcl::index_t> (i);
  return all;
}
} // namespace

TEST (PoissonDiskThinning, MatchesTheBruteForceGreedySample)
{
  const Cloud::Ptr cloud = sampleSphere (6000, 5);
  const Thinned t = thin (cloud, 1000);
  ASSERT_GT (t.radius, 0.f);
  EXPECT_EQ (t.kept, bruteForceThinning (*cloud, allIndices (*cloud), t.radius));
}

TEST (PoissonDiskThinning, KeepsBetweenNinetyPercentAndAllOfTheMaximum)
{
  const Cloud::Ptr cloud = sampleCylinder (20000, 0.3f, 2);
  for (const std::size_t max_points : {500u, 3000u, 12000u})
  {
    const Thinned t = thin (cloud, max_points);
    EXPECT_LE (t.kept.size (), max_points);
    EXPECT_GE (t.kept.size (), 0.9 * max_points) << "M = " << max_points;
  }
}

TEST (PoissonDiskThinning, KeptPointsAreSeparatedAndCoverTheCloud)
{
  // Separated: no two kept points closer than ρ. Covering: every point within ρ of a kept one.
  const Cloud::Ptr cloud = samplePlane (5000, 8);
  const Thinned t = thin (cloud, 700);
  for (std::size_t a = 0; a < t.kept.size (); ++a)
    for (std::size_t b = a + 1; b < t.kept.size (); ++b)
      ASSERT_GE ((cloud->at (t.kept[a]).getVector3fMap () - cloud->at (t.kept[b]).getVector3fMap ()).norm (),
                 t.radius * (1 - 1e-6f));
  for (const auto &p : *cloud)
  {
    float nearest = std::numeric_limits<float>::infinity ();
    for (const pcl::index_t k : t.kept)
      nearest = std::min (nearest, (p.getVector3fMap () - cloud->at (k).getVector3fMap ()).norm ());
    ASSERT_LE (nearest, t.radius * (1 + 1e-6f));
  }
}

TEST (PoissonDiskThinning, EvensOutTheDensity)
{
  // The left half of the square holds nine times the points of the right half; after thinning
  // the halves differ by less than a third (a greedy sample fills up more slowly where it has
  // fewer candidates, here about 30 per disc of radius ρ on the right).
  std::mt19937 generator (4);
  Cloud::Ptr cloud (new Cloud);
  for (int i = 0; i < 20000; ++i)
  {
    const float x = uniform (generator) < 0.9f ? 0.5f * uniform (generator) : 0.5f + 0.5f * uniform (generator);
    cloud->push_back (surfel (x, uniform (generator), 0.f, 0.f, 0.f, 1.f));
  }
  const Thinned t = thin (cloud, 300);
  std::size_t left = 0;
  for (const pcl::index_t k : t.kept)
    left += (*cloud)[k].x < 0.5f;
  const double right = static_cast<double> (t.kept.size () - left);
  EXPECT_GT (static_cast<double> (left) / right, 0.8) << left << " left, " << right << " right";
  EXPECT_LT (static_cast<double> (left) / right, 1.3) << left << " left, " << right << " right";
}

TEST (PoissonDiskThinning, SmallCloudsAreKeptWhole)
{
  Cloud::Ptr cloud = samplePlane (100, 1);
  (*cloud)[7].x = std::numeric_limits<float>::quiet_NaN ();
  const Thinned t = thin (cloud, 99); // 99 finite points: none need to go
  pcl::Indices expected = allIndices (*cloud);
  expected.erase (expected.begin () + 7);
  EXPECT_EQ (t.kept, expected);
  EXPECT_EQ (t.radius, 0.f);
}

TEST (PoissonDiskThinning, IndicesSelectTheCandidates)
{
  // Every other point, with NaNs among the rest: the result is the greedy sample of the
  // candidates, in their order.
  Cloud::Ptr cloud = sampleSphere (8000, 3);
  pcl::IndicesPtr even (new pcl::Indices);
  for (pcl::index_t i = 0; i < 8000; i += 2)
    even->push_back (i);
  (*cloud)[10].z = std::numeric_limits<float>::infinity ();
  const Thinned t = thin (cloud, 800, even);
  ASSERT_GT (t.radius, 0.f);
  EXPECT_EQ (t.kept, bruteForceThinning (*cloud, *even, t.radius));
  for (const pcl::index_t k : t.kept)
    EXPECT_EQ (k % 2, 0);
}

TEST (PoissonDiskThinning, FarApartClustersStayExact)
{
  // A cluster 10^7 away: cell coordinates overflow their 21 bits and are clamped, which must not
  // lose a conflict.
  Cloud::Ptr cloud = samplePlane (3000, 6);
  const Cloud::Ptr far = samplePlane (3000, 7);
  for (auto &p : *far)
    p.x += 1e7f;
  *cloud += *far;
  const Thinned t = thin (cloud, 1000);
  ASSERT_GT (t.radius, 0.f);
  EXPECT_LE (t.kept.size (), 1000u);
  EXPECT_EQ (t.kept, bruteForceThinning (*cloud, allIndices (*cloud), t.radius));
}

TEST (PoissonDiskThinning, KeptPointsDoNotDependOnTheInputOrder)
{
  const Cloud::Ptr cloud = sampleSphere (5000, 12);
  std::vector<pcl::index_t> order = allIndices (*cloud);
  std::mt19937 generator (3);
  std::shuffle (order.begin (), order.end (), generator);
  Cloud::Ptr shuffled (new Cloud);
  for (const pcl::index_t i : order)
    shuffled->push_back ((*cloud)[i]);
  const Thinned original = thin (cloud, 600), reordered = thin (shuffled, 600);
  EXPECT_EQ (original.radius, reordered.radius);
  std::set<std::tuple<float, float, float>> a, b;
  for (const pcl::index_t k : original.kept)
    a.emplace ((*cloud)[k].x, (*cloud)[k].y, (*cloud)[k].z);
  for (const pcl::index_t k : reordered.kept)
    b.emplace ((*shuffled)[k].x, (*shuffled)[k].y, (*shuffled)[k].z);
  EXPECT_EQ (a, b);
  EXPECT_TRUE (std::is_sorted (reordered.kept.begin (), reordered.kept.end ()));
}

TEST (PoissonDiskThinning, CoincidentPointsLeaveOne)
{
  Cloud::Ptr cloud (new Cloud);
  for (int i = 0; i < 50; ++i)
    cloud->push_back (surfel (1.f, 2.f, 3.f, 0.f, 0.f, 1.f));
  EXPECT_EQ (thin (cloud, 10).kept, pcl::Indices{0});
}

TEST (PoissonDiskThinning, LeavesTheOutputWithoutInputAndGivesNothingForAMaximumOfZero)
{
  PoissonDiskThinning<pcl::PointNormal> thinning;
  pcl::Indices kept{42};
  thinning.filter (kept);
  EXPECT_EQ (kept, pcl::Indices{42});
  thinning.setInputCloud (samplePlane (10, 1));
  thinning.setMaxPoints (0);
  thinning.filter (kept);
  EXPECT_TRUE (kept.empty ());
}

TEST (PoissonDiskThinning, IsAFilterWhoseNegativeAndRemovedIndicesAreTheRest)
{
  const Cloud::ConstPtr cloud = samplePlane (2000, 3);
  PoissonDiskThinning<pcl::PointNormal> thinning (true);
  thinning.setInputCloud (cloud);
  thinning.setMaxPoints (300);
  pcl::Indices kept;
  thinning.filter (kept);
  const pcl::Indices removed = *thinning.getRemovedIndices ();
  ASSERT_FALSE (kept.empty ());
  EXPECT_LE (kept.size (), 300u);
  EXPECT_EQ (kept.size () + removed.size (), cloud->size ());
  pcl::Indices all = kept;
  all.insert (all.end (), removed.begin (), removed.end ());
  std::sort (all.begin (), all.end ());
  for (std::size_t i = 0; i < all.size (); ++i)
    ASSERT_EQ (all[i], static_cast<pcl::index_t> (i));

  thinning.setNegative (true);
  pcl::Indices left_out;
  thinning.filter (left_out);
  EXPECT_EQ (left_out, removed);
  EXPECT_EQ (*thinning.getRemovedIndices (), kept);

  // filter (cloud) gives the kept points themselves.
  thinning.setNegative (false);
  Cloud points;
  thinning.filter (points);
  ASSERT_EQ (points.size (), kept.size ());
  for (std::size_t i = 0; i < kept.size (); ++i)
    EXPECT_EQ ((*cloud)[kept[i]].getVector3fMap (), points[i].getVector3fMap ());
}
