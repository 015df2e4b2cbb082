#include <pcl_isomatch/detail/uniform_grid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

using pcl::isomatch::UniformGrid;
using Index = UniformGrid::Index;

namespace
{
/** Points on a wavy sheet, a few outliers far off, and a cluster 10^7 away (cell coordinates
  * beyond 21 bits, clamped). */
std::vector<Eigen::Vector3f>
testPoints ()
{
  std::mt19937 generator (1);
  std::uniform_real_distribution<float> unit (0.f, 1.f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i)
  {
    const float x = unit (generator), y = unit (generator);
    points.emplace_back (x, y, 0.1f * std::sin (6.f * x));
  }
  for (int i = 0; i < 5; ++i)
    points.emplace_back (unit (generator), unit (generator), 3.f + 5.f * unit (generator));
  for (int i = 0; i < 200; ++i)
    points.emplace_back (1e7f + unit (generator), unit (generator), 0.f);
  return points;
}

std::set<Index>
pointsOfCells (const UniformGrid &grid, const Index *first, const Index *last)
{
  std::set<Index> points;
  for (; first != last; ++first)
    points.insert (grid.pointsBegin (*first), grid.pointsEnd (*first));
  return points;
}
} // namespace

TEST (UniformGrid, CellsPartitionThePoints)
{
  const std::vector<Eigen::Vector3f> points = testPoints ();
  const UniformGrid grid (points, 0.05);
  std::vector<int> seen (points.size (), 0);
  for (Index cell = 0; cell < grid.getNumberOfCells (); ++cell)
  {
    ASSERT_TRUE (std::is_sorted (grid.pointsBegin (cell), grid.pointsEnd (cell)));
    ASSERT_NE (grid.pointsBegin (cell), grid.pointsEnd (cell)); // only non-empty cells
    for (const Index *p = grid.pointsBegin (cell); p != grid.pointsEnd (cell); ++p)
    {
      ++seen[*p];
      EXPECT_EQ (grid.cellOf (*p), cell);
    }
  }
  EXPECT_EQ (std::count (seen.begin (), seen.end (), 1), static_cast<std::ptrdiff_t> (points.size ()));
}

TEST (UniformGrid, TouchingCellsHoldEveryPointCloserThanTheCellSize)
{
  const std::vector<Eigen::Vector3f> points = testPoints ();
  const double cell_size = 0.04;
  const UniformGrid grid (points, cell_size);
  for (Index i = 0; i < points.size (); i += 7)
  {
    const Index cell = grid.cellOf (i);
    const std::set<Index> near = pointsOfCells (grid, grid.touchingBegin (cell), grid.touchingEnd (cell));
    for (Index j = 0; j < points.size (); ++j)
      if ((points[i] - points[j]).norm () < cell_size)
      {
        ASSERT_TRUE (near.count (j)) << i << " and " << j;
      }
    // And the covered radius says how far that reaches from the point itself: at least the
    // cell size, except in clamped cells (the far cluster), where it is conservatively less.
    const double covered = grid.coveredRadius (points[i]);
    if (points[i].x () < 2.f)
    {
      EXPECT_GE (covered, cell_size * (1 - 1e-5));
    }
    for (Index j = 0; j < points.size (); ++j)
      if ((points[i] - points[j]).norm () <= covered)
      {
        ASSERT_TRUE (near.count (j)) << i << " and " << j << " within " << covered;
      }
  }
}

TEST (UniformGrid, CellsNearHoldEveryPointWithinTheRadius)
{
  const std::vector<Eigen::Vector3f> points = testPoints ();
  const UniformGrid grid (points, 0.03);
  std::mt19937 generator (2);
  std::vector<Index> cells;
  for (const double radius : {0.0, 0.01, 0.07, 0.5, 4.0, 2e7})
    for (Index i = 0; i < points.size (); i += 53)
    {
      grid.cellsNear (points[i], radius, cells);
      const std::set<Index> near = pointsOfCells (grid, cells.data (), cells.data () + cells.size ());
      EXPECT_EQ (std::set<Index> (cells.begin (), cells.end ()).size (), cells.size ()); // each once
      for (Index j = 0; j < points.size (); ++j)
        if ((points[i] - points[j]).norm () <= radius)
        {
          ASSERT_TRUE (near.count (j)) << "radius " << radius << ", " << i << " and " << j;
        }
    }
}

TEST (UniformGrid, NearestSquaredDistancesMatchBruteForce)
{
  // Including the outliers, whose neighbours are far beyond the first cells searched, and a
  // count beyond the number of points.
  const std::vector<Eigen::Vector3f> points = testPoints ();
  const UniformGrid grid = UniformGrid::forSurface (points, 20.0);
  std::vector<Index> cells;
  std::vector<float> nearest;
  for (Index i = 0; i < points.size (); i += (i >= 2990 && i < 3010) ? 1 : 37)
  {
    std::vector<float> all;
    for (const Eigen::Vector3f &q : points)
      all.push_back (UniformGrid::squaredDistance (points[i], q));
    std::sort (all.begin (), all.end ());
    for (const std::size_t count : {1u, 2u, 7u, 40u})
      ASSERT_EQ (grid.nearestSquaredDistance (i, count, cells, nearest), all[count - 1]) << i << ", count " << count;
  }
  EXPECT_EQ (grid.nearestSquaredDistance (0, points.size () + 1, cells, nearest),
             std::numeric_limits<float>::infinity ());
}

TEST (UniformGrid, RadiusSearchMatchesBruteForce)
{
  const std::vector<Eigen::Vector3f> points = testPoints ();
  const UniformGrid grid = UniformGrid::forSurface (points, 20.0);
  std::vector<Index> cells, neighbours;
  std::vector<float> squared;
  for (const double radius : {0.0, 0.02, 0.09, 3.0})
    for (Index i = 0; i < points.size (); i += 41)
    {
      grid.radiusSearch (i, radius, neighbours, squared, cells);
      std::set<Index> expected;
      for (Index j = 0; j < points.size (); ++j)
        if (UniformGrid::squaredDistance (points[i], points[j]) <= static_cast<float> (radius * radius))
          expected.insert (j);
      ASSERT_EQ (std::set<Index> (neighbours.begin (), neighbours.end ()), expected) << i << ", radius " << radius;
      ASSERT_EQ (neighbours.size (), expected.size ());
      for (std::size_t n = 0; n < neighbours.size (); ++n)
        ASSERT_EQ (squared[n], UniformGrid::squaredDistance (points[i], points[neighbours[n]]));
    }
}

TEST (UniformGrid, EmptyGrid)
{
  const UniformGrid grid (std::vector<Eigen::Vector3f> (), 1.0);
  EXPECT_EQ (grid.getNumberOfCells (), 0u);
  std::vector<Index> cells{7};
  grid.cellsNear (Eigen::Vector3f::Zero (), 1.0, cells);
  EXPECT_TRUE (cells.empty ());
}
