#pragma once

#include <pcl_isomatch/detail/uniform_grid.h>
#include <pcl_isomatch/poisson_disk_thinning.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
template <typename PointT>
std::uint64_t
PoissonDiskThinning<PointT>::coordinateHash (const Eigen::Vector3f &position)
{
  // splitmix64's finaliser, applied to the bit patterns of the coordinates.
  const auto mix = [] (std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  std::uint32_t bits[3];
  std::memcpy (bits, position.data (), sizeof (bits));
  return mix (mix ((static_cast<std::uint64_t> (bits[0]) << 32) | bits[1]) ^ bits[2]);
}

template <typename PointT>
void
PoissonDiskThinning<PointT>::thin (const std::vector<Eigen::Vector3f> &points, const std::vector<std::uint32_t> &order,
                                   float radius, std::vector<std::uint32_t> &kept)
{
  // Cells a little larger than the radius: any two points that conflict lie in touching cells.
  const UniformGrid grid (points, static_cast<double> (radius) * (1.0 + 1e-4));
  const float squared_radius = radius * radius;
  std::vector<std::uint32_t> first_kept (grid.getNumberOfCells (), UniformGrid::kNone);
  std::vector<std::uint32_t> next_kept (points.size (), UniformGrid::kNone);
  kept.clear ();
  for (const std::uint32_t i : order)
  {
    const std::uint32_t cell = grid.cellOf (i);
    bool conflict = false;
    for (const std::uint32_t *c = grid.touchingBegin (cell); c != grid.touchingEnd (cell) && !conflict; ++c)
      for (std::uint32_t j = first_kept[*c]; j != UniformGrid::kNone && !conflict; j = next_kept[j])
        conflict = (points[i] - points[j]).squaredNorm () < squared_radius;
    if (conflict)
      continue;
    next_kept[i] = first_kept[cell];
    first_kept[cell] = i;
    kept.push_back (i);
  }
}

template <typename PointT>
void
PoissonDiskThinning<PointT>::applyFilter (pcl::Indices &indices)
{
  pcl::Indices kept;
  if (!choose (kept))
  {
    indices.clear ();
    removed_indices_->clear ();
    return;
  }
  // kept follows the order of the input indices, so one pass over them finds the rest.
  pcl::Indices left_out;
  std::size_t k = 0;
  for (const pcl::index_t index : *indices_)
    if (k < kept.size () && index == kept[k])
      ++k;
    else
      left_out.push_back (index);
  if (extract_removed_indices_)
    *removed_indices_ = negative_ ? kept : left_out;
  indices = negative_ ? std::move (left_out) : std::move (kept);
}

template <typename PointT>
bool
PoissonDiskThinning<PointT>::choose (pcl::Indices &kept)
{
  if (max_points_ == 0)
  {
    PCL_ERROR ("[pcl::isomatch::PoissonDiskThinning::filter] at most 0 points asked for; set a maximum of at least "
               "1.\n");
    return false;
  }
  radius_ = 0.f;
  std::vector<pcl::index_t> finite_indices;
  std::vector<Eigen::Vector3f> points;
  for (const pcl::index_t index : *indices_)
    if (pcl::isFinite ((*input_)[index]))
    {
      finite_indices.push_back (index);
      points.push_back ((*input_)[index].getVector3fMap ());
    }
  if (points.size () <= max_points_)
  {
    kept = std::move (finite_indices);
    return true;
  }
  Eigen::Vector3f bounds_min = points.front (), bounds_max = points.front ();
  for (const Eigen::Vector3f &p : points)
  {
    bounds_min = bounds_min.cwiseMin (p);
    bounds_max = bounds_max.cwiseMax (p);
  }
  const float extent = (bounds_max - bounds_min).maxCoeff ();
  // The visiting order: by coordinate hash, then by position (only coincident points tie).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
    keyed[i] = {coordinateHash (points[i]), static_cast<std::uint32_t> (i)};
  std::sort (keyed.begin (), keyed.end ());
  std::vector<std::uint32_t> order (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
    order[i] = keyed[i].second;

  // On a surface the greedy sample's size falls as 1/ρ² once ρ exceeds the spacing, so each
  // pass rescales ρ towards 0.95·M; a pass ending in [0.9·M, M] is taken. The first guess,
  // extent/√M, is right within a small factor for compact shapes.
  const auto max_points = static_cast<double> (max_points_);
  float radius = extent > 0.f ? extent / static_cast<float> (std::sqrt (max_points)) : 1.f;
  std::vector<std::uint32_t> sample, best;
  float best_radius = 0.f;
  for (int pass = 0;; ++pass)
  {
    thin (points, order, radius, sample);
    const auto size = static_cast<double> (sample.size ());
    if (size <= max_points && sample.size () > best.size ())
    {
      best.swap (sample);
      best_radius = radius;
      if (size >= 0.9 * max_points)
        break;
    }
    // After a dozen passes, only grow ρ until the sample fits (a single point always does).
    if (pass >= 12 && !best.empty ())
      break;
    double factor = std::sqrt (size / (0.95 * max_points));
    if (size > max_points || pass >= 12)
      factor = std::max (factor, 1.05);
    else
      factor = std::min (factor, 0.98);
    radius = static_cast<float> (radius * factor);
  }
  std::sort (best.begin (), best.end ());
  kept.resize (best.size ());
  for (std::size_t i = 0; i < best.size (); ++i)
    kept[i] = finite_indices[best[i]];
  radius_ = best_radius;
  return true;
}
} // namespace isomatch
} // namespace pcl
