#pragma once

#include <pcl_isomatch/detail/huge_pages.h>
#include <pcl_isomatch/detail/uniform_grid.h>
#include <pcl_isomatch/esig_estimation.h>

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
namespace detail
{
/** \brief The quantiles q_low ≤ q_high of \a values, which are ≥ 0 and not NaN, by linear
  * interpolation between order statistics.
  *
  * Non-negative floats order as their bit patterns (−0 counted as +0), so the values are first
  * counted by their top 16 bits; each order statistic is then selected among the few values of
  * its bucket alone.
  */
inline std::pair<float, float>
quantiles (const std::vector<float> &values, double q_low, double q_high)
{
  constexpr int kBucketShift = 16;
  const auto bucketOf = [] (float value) {
    // + 0 turns −0 into +0, whose bits order with the positive values.
    const float positive = value + 0.f;
    std::uint32_t bits;
    std::memcpy (&bits, &positive, sizeof (bits));
    return bits >> kBucketShift;
  };
  // first[b]: how many values lie in the buckets below b.
  std::vector<std::size_t> first ((std::size_t{1} << (32 - kBucketShift)) + 1, 0);
  for (const float value : values)
    ++first[bucketOf (value) + 1];
  for (std::size_t b = 1; b < first.size (); ++b)
    first[b] += first[b - 1];
  std::vector<float> bucket;
  const auto orderStatistic = [&] (std::size_t k) {
    const auto b = static_cast<std::uint32_t> (std::upper_bound (first.begin (), first.end (), k) - first.begin () - 1);
    bucket.clear ();
    for (const float value : values)
      if (bucketOf (value) == b)
        bucket.push_back (value);
    const auto rank = bucket.begin () + static_cast<std::ptrdiff_t> (k - first[b]);
    std::nth_element (bucket.begin (), rank, bucket.end ());
    return *rank;
  };
  const auto interpolate = [&] (double q) {
    const double position = q * static_cast<double> (values.size () - 1);
    const auto below = static_cast<std::size_t> (position);
    const float low = orderStatistic (below);
    if (below + 1 == values.size ())
      return low;
    const float high = orderStatistic (below + 1);
    return low + static_cast<float> (position - static_cast<double> (below)) * (high - low);
  };
  return {interpolate (q_low), interpolate (q_high)};
}

/** \brief Tukey's upper fence Q3 + factor·(Q3 − Q1) of the edge lengths; +inf disables it. */
inline float
upperFence (const std::vector<CandidateEdge> &edges, float factor)
{
  if (edges.empty () || std::isinf (factor))
    return std::numeric_limits<float>::infinity ();
  std::vector<float> lengths (edges.size ());
  for (std::size_t e = 0; e < edges.size (); ++e)
    lengths[e] = edges[e].length;
  const auto [q1, q3] = quantiles (lengths, 0.25, 0.75);
  return q3 + factor * (q3 - q1);
}
} // namespace detail

template <typename PointInT, typename PointNT>
bool
ESIGEstimation<PointInT, PointNT>::checkParameters () const
{
  if (!normals_)
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] no normals given; call setInputNormals () first.\n",
               getClassName ().c_str ());
    return false;
  }
  if (normals_->size () != input_->size ())
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the cloud has %zu points but %zu normals; give one normal per point.\n",
               getClassName ().c_str (), input_->size (), normals_->size ());
    return false;
  }
  if (!(max_normal_angle_ >= 0.f))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the maximal normal angle %g is not an angle ≥ 0 radians.\n",
               getClassName ().c_str (), max_normal_angle_);
    return false;
  }
  if (!(fence_factor_ >= 0.f))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the fence factor %g must be ≥ 0 (+inf disables the pruning).\n",
               getClassName ().c_str (), fence_factor_);
    return false;
  }
  return true;
}

template <typename PointInT, typename PointNT>
void
ESIGEstimation<PointInT, PointNT>::prepareSearch (const std::vector<bool> &searchable)
{
  if (tree_)
  {
    // Reuse a structure that already searches exactly our points (e.g. a pcl::Feature's tree).
    const pcl::IndicesConstPtr wanted = fake_indices_ ? pcl::IndicesConstPtr () : indices_;
    if (tree_->getInputCloud () != input_ || tree_->getIndices () != wanted)
      tree_->setInputCloud (input_, wanted);
    return;
  }
  // The grid holds the searchable vertices, as the k-d tree would.
  std::vector<Eigen::Vector3f> positions;
  point_of_vertex_.assign (searchable.size (), UniformGrid::kNone);
  vertex_of_point_.clear ();
  for (std::size_t v = 0; v < searchable.size (); ++v)
    if (searchable[v])
    {
      point_of_vertex_[v] = static_cast<UniformGrid::Index> (positions.size ());
      vertex_of_point_.push_back (static_cast<GeodesicGraph::Index> (v));
      positions.push_back ((*input_)[(*indices_)[v]].getVector3fMap ());
    }
  // About 8 points per cell: with k = 6 a cell is then about 2.5 sphere radii wide, so most
  // queries of both kinds stay within the cells touching the query's own (the fastest choice
  // measured on sampled TOSCA meshes).
  grid_ = UniformGrid::forSurface (positions, 8.0);
}

template <typename PointInT, typename PointNT>
std::size_t
ESIGEstimation<PointInT, PointNT>::prepareVertices (std::vector<Eigen::Vector3f> &unit_normal,
                                                    std::vector<bool> &searchable, double &extent) const
{
  // Contiguous per-vertex copies: the unit normal (zero when unusable) and whether the position
  // is finite, as the k-d tree leaves out the others.
  const std::size_t n = indices_->size ();
  unit_normal.assign (n, Eigen::Vector3f::Zero ());
  searchable.assign (n, false);
  std::size_t finite_points = 0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d high = -low;
  for (std::size_t v = 0; v < n; ++v)
  {
    const auto index = (*indices_)[v];
    if (!pcl::isFinite ((*input_)[index]))
      continue;
    searchable[v] = true;
    ++finite_points;
    const Eigen::Vector3d position = (*input_)[index].getVector3fMap ().template cast<double> ();
    low = low.cwiseMin (position);
    high = high.cwiseMax (position);
    const Eigen::Vector3f normal = (*normals_)[index].getNormalVector3fMap ();
    const float norm = normal.norm ();
    if (std::isfinite (norm) && norm > 0.f)
      unit_normal[v] = normal / norm;
  }
  extent = finite_points > 0 ? (high - low).norm () : 0.0;
  return finite_points;
}

template <typename PointInT, typename PointNT>
std::vector<float>
ESIGEstimation<PointInT, PointNT>::computeSphereRadii (const std::vector<bool> &searchable) const
{
  // The k+1 nearest points include the point itself (or a copy at distance 0), so the largest
  // of them is the k-th nearest other point.
  const std::size_t n = indices_->size ();
  std::vector<float> radius (n, 0.f);
#pragma omp parallel num_threads(threads_)
  {
    pcl::Indices neighbours;
    std::vector<float> squared_distances;
    std::vector<UniformGrid::Index> cells;
#pragma omp for schedule(static)
    for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t> (n); ++v)
    {
      if (!searchable[v])
        continue;
      if (tree_)
      {
        tree_->nearestKSearch ((*input_)[(*indices_)[v]], k_ + 1, neighbours, squared_distances);
        radius[v] = std::sqrt (*std::max_element (squared_distances.begin (), squared_distances.end ()));
      }
      else
        radius[v] = std::sqrt (grid_.nearestSquaredDistance (point_of_vertex_[v], k_ + 1, cells, squared_distances));
    }
  }
  return radius;
}

template <typename PointInT, typename PointNT>
std::vector<detail::CandidateEdge>
ESIGEstimation<PointInT, PointNT>::findIntersectingSpheres (const std::vector<Eigen::Vector3f> &unit_normal,
                                                            const std::vector<float> &radius) const
{
  using Index = GeodesicGraph::Index;
  using detail::CandidateEdge;
  const std::size_t n = indices_->size ();
  // k-d tree searches return cloud indices; map them to vertices.
  std::vector<Index> vertex_of;
  if (tree_ && !fake_indices_)
  {
    vertex_of.assign (input_->size (), std::numeric_limits<Index>::max ());
    for (std::size_t v = 0; v < n; ++v)
      vertex_of[(*indices_)[v]] = static_cast<Index> (v);
  }
  const auto vertexOf = [&] (pcl::index_t cloud_index) {
    return fake_indices_ ? static_cast<Index> (cloud_index) : vertex_of[cloud_index];
  };

  // The spheres of i and j intersect when d ≤ r_i + r_j, which implies d ≤ 2·max (r_i, r_j):
  // a radius search of 2·r_i around every i therefore finds each edge from its endpoint with
  // the larger sphere. This is exact, and unlike a search of r_i + r_max its cost stays local
  // (about 4k points per query) when a few outliers have huge spheres. Each edge is kept only
  // from that endpoint (ties: the lower vertex), so it appears once.
  // Every thread scans a contiguous block of vertices; joining the blocks in order gives the
  // same edge list for any number of threads.
  const float min_normal_cosine = std::cos (max_normal_angle_);
  // The search keeps only points strictly inside its radius: widen it slightly so that pairs at
  // exactly 2·r_i are found, and keep it above 0 so that coincident points (r_i = 0) are too.
  const auto searchRadius = [] (float r) {
    return std::max (2.f * r * (1.f + 1e-4f), std::sqrt (std::numeric_limits<float>::min ()));
  };
  std::vector<std::vector<CandidateEdge>> block_edges (threads_);
#pragma omp parallel num_threads(threads_)
  {
#ifdef _OPENMP
    const std::size_t block = static_cast<std::size_t> (omp_get_thread_num ());
    const std::size_t blocks = static_cast<std::size_t> (omp_get_num_threads ());
#else
    const std::size_t block = 0, blocks = 1;
#endif
    pcl::Indices cloud_neighbours;
    std::vector<UniformGrid::Index> grid_neighbours, cells;
    std::vector<Index> neighbours;
    std::vector<float> squared_distances;
    std::vector<CandidateEdge> &found = block_edges[block];
    // About half an eSIG vertex's 20-odd arcs are found from it: room for that many at once.
    detail::reserveOnHugePages (found, 12 * (n / blocks + 1));
    for (std::size_t i = n * block / blocks; i < n * (block + 1) / blocks; ++i)
    {
      // Unsearchable points keep a zero normal, so this skips them too.
      if (unit_normal[i].isZero ())
        continue;
      const float r_i = radius[i];
      const std::size_t first_of_i = found.size ();
      neighbours.clear ();
      if (tree_)
      {
        tree_->radiusSearch ((*input_)[(*indices_)[i]], searchRadius (r_i), cloud_neighbours, squared_distances);
        for (const pcl::index_t cloud_index : cloud_neighbours)
          neighbours.push_back (vertexOf (cloud_index));
      }
      else
      {
        grid_.radiusSearch (point_of_vertex_[i], searchRadius (r_i), grid_neighbours, squared_distances, cells);
        for (const UniformGrid::Index point : grid_neighbours)
          neighbours.push_back (vertex_of_point_[point]);
      }
      for (std::size_t c = 0; c < neighbours.size (); ++c)
      {
        const Index j = neighbours[c];
        const float r_j = radius[j];
        const bool found_from_larger_sphere = r_i > r_j || (r_i == r_j && i < j);
        if (!found_from_larger_sphere)
          continue;
        const float length = std::sqrt (squared_distances[c]);
        if (length > r_i + r_j)
          continue;
        if (unit_normal[j].isZero () || std::abs (unit_normal[i].dot (unit_normal[j])) < min_normal_cosine)
          continue;
        found.push_back ({static_cast<Index> (i), j, length});
      }
      // Search structures differ in the order they report neighbours; sorting makes the graph,
      // and every shortest-path tie it breaks, depend on the points alone.
      std::sort (found.begin () + first_of_i, found.end (),
                 [] (const CandidateEdge &a, const CandidateEdge &b) { return a.to < b.to; });
    }
  }
  std::size_t total = 0;
  for (const auto &found : block_edges)
    total += found.size ();
  std::vector<CandidateEdge> candidates;
  detail::reserveOnHugePages (candidates, total);
  for (const auto &found : block_edges)
    candidates.insert (candidates.end (), found.begin (), found.end ());
  return candidates;
}

template <typename PointInT, typename PointNT>
bool
ESIGEstimation<PointInT, PointNT>::compute (GeodesicGraph &graph)
{
  if (!pcl::PCLBase<PointInT>::initCompute ())
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] no input cloud; call setInputCloud () first.\n", getClassName ().c_str ());
    return false;
  }
  if (indices_->empty ())
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the input cloud is empty.\n", getClassName ().c_str ());
    return false;
  }
  if (!checkParameters ())
    return false;
  std::vector<Eigen::Vector3f> unit_normal;
  std::vector<bool> searchable;
  double extent = 0.0;
  const std::size_t finite_points = prepareVertices (unit_normal, searchable, extent);
  if (k_ < 1 || static_cast<std::size_t> (k_) >= finite_points)
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] k = %d, but it must be at least 1 and below the %zu finite points.\n",
               getClassName ().c_str (), k_, finite_points);
    return false;
  }
  if (!(extent >= kSmallestSurfaceExtent && extent <= kLargestSurfaceExtent))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the finite points' bounding box diagonal is %g units, outside the "
               "%g to %g that float distances measure; rescale the cloud.\n",
               getClassName ().c_str (), extent, kSmallestSurfaceExtent, kLargestSurfaceExtent);
    return false;
  }

  prepareSearch (searchable);
  const std::vector<detail::CandidateEdge> candidates =
      findIntersectingSpheres (unit_normal, computeSphereRadii (searchable));
  grid_ = UniformGrid ();
  point_of_vertex_.clear ();
  vertex_of_point_.clear ();
  const float fence = detail::upperFence (candidates, fence_factor_);
  std::vector<GeodesicGraph::Edge> edges;
  std::vector<float> lengths;
  detail::reserveOnHugePages (edges, candidates.size ());
  detail::reserveOnHugePages (lengths, candidates.size ());
  for (const detail::CandidateEdge &edge : candidates)
    if (edge.length <= fence)
    {
      edges.emplace_back (edge.from, edge.to);
      lengths.push_back (edge.length);
    }
  graph = GeodesicGraph::fromEdges (indices_->size (), edges, lengths);
  return true;
}

} // namespace isomatch
} // namespace pcl
