#include <pcl_isomatch/detail/huge_pages.h>
#include <pcl_isomatch/detail/shortest_path_search.h>
#include <pcl_isomatch/geodesic_fps.h>

#include "batched_shortest_paths.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <utility>

namespace pcl
{
namespace isomatch
{
namespace
{
using Index = GeodesicGraph::Index;

/** \brief An integer uniform in [0, bound), bound > 0: the modulo of a 32-bit draw, rejecting
  * draws from the incomplete last block of the range. Unlike std::uniform_int_distribution, the
  * result is the same with every standard library.
  */
std::uint32_t
drawBelow (std::mt19937 &generator, std::uint32_t bound)
{
  const std::uint32_t incomplete_block = (0u - bound) % bound; // 2^32 mod bound
  for (;;)
  {
    const auto draw = static_cast<std::uint32_t> (generator ());
    if (draw >= incomplete_block)
      return draw % bound;
  }
}

/** \brief The vertex with the largest \a field value that is not \a picked; ties go to the
  * lowest vertex of the input graph, \a vertex_of[v], so the numbering of the component does not
  * change the choice.
  */
Index
farthest (const std::vector<float> &field, const std::vector<bool> &picked, const std::vector<Index> &vertex_of)
{
  Index best = std::numeric_limits<Index>::max ();
  float best_value = -std::numeric_limits<float>::infinity ();
  for (Index v = 0; v < field.size (); ++v)
  {
    // Most values fall short of the best so far: test that first.
    if (field[v] < best_value || picked[v])
      continue;
    if (best == std::numeric_limits<Index>::max () || field[v] > best_value || vertex_of[v] < vertex_of[best])
    {
      best = v;
      best_value = field[v];
    }
  }
  return best;
}

/** \brief The reference points (indices into \a chosen) in batches of up to
  * BatchedShortestPaths::kSources that lie near one another: its sweeps settle sooner when the
  * sources' distance fields are alike. Every vertex goes to the point the fewest arcs away (one
  * breadth-first search from all points at once); a batch grows breadth-first from the lowest
  * point not yet batched through points whose regions touch, and takes the next lowest when
  * that runs out. Only the speed depends on the grouping, never a distance.
  */
std::vector<std::vector<Index>>
nearbyBatches (const GeodesicGraph &graph, const std::vector<Index> &chosen)
{
  constexpr Index kNoPoint = std::numeric_limits<Index>::max ();
  const std::size_t points = chosen.size ();
  std::vector<Index> region (graph.getNumberOfVertices (), kNoPoint), queue;
  for (std::size_t i = 0; i < points; ++i)
    if (region[chosen[i]] == kNoPoint)
    {
      region[chosen[i]] = static_cast<Index> (i);
      queue.push_back (chosen[i]);
    }
  for (std::size_t head = 0; head < queue.size (); ++head)
    for (auto arc = graph.arcsBegin (queue[head]); arc != graph.arcsEnd (queue[head]); ++arc)
      if (region[arc->target] == kNoPoint)
      {
        region[arc->target] = region[queue[head]];
        queue.push_back (arc->target);
      }
  // Which regions touch: the vertices region by region (a counting sort), each neighbouring
  // region listed once per region thanks to a stamp, so the cost follows the arcs, not N².
  std::vector<std::size_t> first (points + 1, 0);
  for (const Index v : queue)
    ++first[region[v] + 1];
  std::partial_sum (first.begin (), first.end (), first.begin ());
  std::vector<Index> by_region (queue.size ());
  std::vector<std::size_t> next (first.begin (), first.end () - 1);
  for (const Index v : queue)
    by_region[next[region[v]]++] = v;
  std::vector<std::vector<Index>> touching (points);
  std::vector<Index> listed_for (points, kNoPoint);
  for (Index p = 0; p < points; ++p)
  {
    listed_for[p] = p;
    for (std::size_t k = first[p]; k < first[p + 1]; ++k)
      for (auto arc = graph.arcsBegin (by_region[k]); arc != graph.arcsEnd (by_region[k]); ++arc)
      {
        const Index q = region[arc->target];
        if (listed_for[q] != p)
        {
          listed_for[q] = p;
          touching[p].push_back (q);
        }
      }
    std::sort (touching[p].begin (), touching[p].end ());
  }

  std::vector<std::vector<Index>> batches;
  std::vector<bool> batched (points, false);
  // The batch that last queued each point, so that a batch queues a point once.
  std::vector<std::size_t> queued_by (points, std::numeric_limits<std::size_t>::max ());
  std::size_t remaining = points, lowest = 0;
  while (remaining > 0)
  {
    const std::size_t id = batches.size ();
    std::vector<Index> batch, frontier;
    for (std::size_t head = 0;
         batch.size () < static_cast<std::size_t> (BatchedShortestPaths::kSources) && remaining > 0;)
    {
      if (head == frontier.size ())
      {
        while (batched[lowest])
          ++lowest;
        frontier.push_back (static_cast<Index> (lowest));
        queued_by[lowest] = id;
      }
      const Index point = frontier[head++];
      batched[point] = true;
      --remaining;
      batch.push_back (point);
      for (const Index neighbour : touching[point])
        if (!batched[neighbour] && queued_by[neighbour] != id)
        {
          queued_by[neighbour] = id;
          frontier.push_back (neighbour);
        }
    }
    batches.push_back (std::move (batch));
  }
  return batches;
}
} // namespace

bool
GeodesicFPS::compute (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm)
{
  return computeRows (reference_indices, gdm, nullptr);
}

bool
GeodesicFPS::compute (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm,
                      RowMajorMatrixXf &surface_distances)
{
  return computeRows (reference_indices, gdm, &surface_distances);
}

bool
GeodesicFPS::computeRows (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm,
                          RowMajorMatrixXf *surface_distances)
{
  if (!graph_ || graph_->getNumberOfVertices () == 0)
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicFPS::compute] no graph, or an empty one; call setInputGraph () with the eSIG "
               "first.\n");
    return false;
  }
  if (reference_points_ < 1)
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicFPS::compute] %d reference points requested; ask for at least 1.\n",
               reference_points_);
    return false;
  }

  // The runs work on the largest component alone, numbered in breadth-first order from its
  // lowest vertex: neighbours then lie close in memory, and the first vertex stays first.
  std::vector<Index> labels, vertex_of;
  std::vector<std::size_t> sizes;
  const Index largest = graph_->largestComponent (labels, sizes, vertex_of);
  const std::size_t vertices = graph_->getNumberOfVertices ();
  dropped_vertices_ = vertices - sizes[largest];
  if (sizes[largest] < static_cast<std::size_t> (reference_points_))
  {
    PCL_ERROR ("[pcl::isomatch::GeodesicFPS::compute] %d reference points requested, but the largest connected "
               "component has only %zu vertices; ask for fewer or sample the surface more densely.\n",
               reference_points_, sizes[largest]);
    return false;
  }
  if (dropped_vertices_ > 0)
    PCL_WARN ("[pcl::isomatch::GeodesicFPS::compute] the graph has %zu connected components; sampling the largest (%zu "
              "vertices) and dropping %zu vertices.\n",
              sizes.size (), sizes[largest], dropped_vertices_);

  const GeodesicGraph component = graph_->inducedSubgraph (vertex_of);
  std::vector<Index> chosen (reference_points_);
  // The rows fill the columns of the component's vertices; no pass over the whole matrix
  // before them, which would also take its page faults on this thread alone.
  if (surface_distances)
  {
    surface_distances->resize (reference_points_, static_cast<Eigen::Index> (vertices));
    detail::adviseHugePages (surface_distances->data (),
                             sizeof (float) * static_cast<std::size_t> (surface_distances->size ()));
  }
  gdm = sampleWithGDM (component, vertex_of, chosen, surface_distances);
  // Vertices of the other components stay unreachable.
  if (surface_distances && dropped_vertices_ > 0)
    for (Index v = 0; v < vertices; ++v)
      if (labels[v] != largest)
        surface_distances->col (v).setConstant (std::numeric_limits<float>::infinity ());
  reference_indices.resize (chosen.size ());
  for (std::size_t i = 0; i < chosen.size (); ++i)
    reference_indices[i] = static_cast<pcl::index_t> (vertex_of[chosen[i]]);
  return true;
}

Eigen::MatrixXf
GeodesicFPS::sampleWithGDM (const GeodesicGraph &component, const std::vector<Index> &vertex_of,
                            std::vector<Index> &chosen, RowMajorMatrixXf *surface_distances) const
{
  const auto n = static_cast<Eigen::Index> (chosen.size ());
  // Every row runs to the end, 16 at a time: BatchedShortestPaths gives Dijkstra's distances
  // bit for bit, and costs less per row than a Dijkstra run stopped once the row's points are
  // settled. row_distances (i, t) is the distance from point i to point t; rows 0 and 1 set the
  // row order.
  RowMajorMatrixXf row_distances (n, n);
  std::vector<std::vector<Index>> batches;
  std::vector<Index> order;
  Eigen::MatrixXf gdm (n, n);
#pragma omp parallel num_threads(threads_)
  {
#pragma omp single
    {
      if (method_ == SamplingMethod::FARTHEST_POINT)
      {
        ShortestPathSearch search (component);
        farthestPointSampling (search, vertex_of, chosen);
      }
      else
        uniformSampling (vertex_of, chosen);
      // The batches group nearby points, so they wait for the choice of all of them.
      batches = nearbyBatches (component, chosen);
    }
    BatchedShortestPaths batch (component);
    std::vector<Index> sources;
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t> (batches.size ()); ++b)
    {
      const std::vector<Index> &rows = batches[static_cast<std::size_t> (b)];
      sources.clear ();
      for (const Index i : rows)
        sources.push_back (chosen[i]);
      batch.compute (sources);
      for (std::size_t lane = 0; lane < rows.size (); ++lane)
      {
        const auto distanceTo = [&batch, lane] (Index v) { return batch.distance (static_cast<int> (lane), v); };
        for (Eigen::Index t = 0; t < n; ++t)
          row_distances (rows[lane], t) = distanceTo (chosen[t]);
        if (surface_distances)
        {
          // Back to the input graph's numbering.
          float *surface_row = surface_distances->row (rows[lane]).data ();
          for (Index v = 0; v < vertex_of.size (); ++v)
            surface_row[vertex_of[v]] = distanceTo (v);
        }
      }
    }
#pragma omp single
    order = rowOrder (row_distances);
    // Entry (s, t) and (t, s) from the row of whichever of s and t comes first in the order.
#pragma omp for schedule(dynamic, 8)
    for (Eigen::Index k = 0; k < n; ++k)
    {
      const Index s = order[k];
      gdm (s, s) = 0.f;
      for (Eigen::Index l = k + 1; l < n; ++l)
        gdm (s, order[l]) = gdm (order[l], s) = row_distances (s, order[l]);
    }
  }
  return gdm;
}

std::vector<GeodesicFPS::Index>
GeodesicFPS::rowOrder (const RowMajorMatrixXf &row_distances)
{
  std::vector<Index> order (static_cast<std::size_t> (row_distances.rows ()));
  std::iota (order.begin (), order.end (), Index{0});
  if (order.size () <= 2)
    return order;
  const auto key = [&] (Index s) { return std::max (row_distances (0, s), row_distances (1, s)); };
  std::sort (order.begin () + 2, order.end (), [&] (Index a, Index b) {
    const float key_a = key (a), key_b = key (b);
    return key_a > key_b || (key_a == key_b && a < b);
  });
  return order;
}

void
GeodesicFPS::farthestPointSampling (ShortestPathSearch &search, const std::vector<Index> &vertex_of,
                                    std::vector<Index> &chosen) const
{
  std::vector<bool> picked (vertex_of.size (), false);
  std::vector<float> field;
  // Double sweep: the farthest vertex from an arbitrary one is an end of a long geodesic; the
  // farthest from it, picked below as the second point, is the other end.
  search.distancesFrom (0, field);
  chosen[0] = farthest (field, picked, vertex_of);
  field.assign (vertex_of.size (), std::numeric_limits<float>::infinity ());
  for (std::size_t m = 1; m < chosen.size (); ++m)
  {
    search.lowerDistanceField (chosen[m - 1], field);
    // Never pick a point twice, even where coincident samples are at distance 0.
    picked[chosen[m - 1]] = true;
    chosen[m] = farthest (field, picked, vertex_of);
  }
}

void
GeodesicFPS::uniformSampling (const std::vector<Index> &vertex_of, std::vector<Index> &chosen) const
{
  // The draw runs over the component's vertices in increasing order, as the input graph numbers
  // them; the draws are then mapped to component numbers.
  std::vector<Index> position (vertex_of.size ());
  for (Index v = 0; v < position.size (); ++v)
    position[v] = v;
  std::sort (position.begin (), position.end (), [&] (Index a, Index b) { return vertex_of[a] < vertex_of[b]; });
  // A partial Fisher–Yates shuffle: the first N entries become a uniform draw without repetition.
  std::mt19937 generator (seed_);
  for (std::size_t i = 0; i < chosen.size (); ++i)
  {
    const std::size_t pick = i + drawBelow (generator, static_cast<std::uint32_t> (position.size () - i));
    std::swap (position[i], position[pick]);
    chosen[i] = position[i];
  }
}
} // namespace isomatch
} // namespace pcl
