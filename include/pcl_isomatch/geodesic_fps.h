#pragma once

#include <pcl_isomatch/detail/shortest_path_search.h>
#include <pcl_isomatch/detail/thread_count.h>
#include <pcl_isomatch/geodesic_graph.h>
#include <pcl_isomatch/row_major_matrix.h>

#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief How the reference points of a GDM are chosen (Ruggeri & Saupe 2008, §4, §6). */
enum class SamplingMethod
{
  /** Farthest point sampling: evenly spread points, "FPS" in the paper. */
  FARTHEST_POINT,
  /** Distinct vertices drawn uniformly at random, "US" in the paper. */
  UNIFORM
};

/** \brief Choose N reference points on a geodesic graph and compute their N×N geodesic
  * distance matrix (GDM) (Ruggeri & Saupe 2008, §4–§5).
  *
  * FARTHEST_POINT starts from the two points at maximal geodesic distance, approximated by the
  * standard double sweep (the exact diameter needs all pairs): a is the vertex farthest from the
  * component's first vertex, b the vertex farthest from a. Then it repeatedly adds the vertex
  * farthest from all chosen ones (ties: the lowest vertex), keeping a running field of the
  * distance to the nearest chosen point. Each new point lowers that field with a Dijkstra run
  * that enters only the region the point is closest to (ShortestPathSearch::lowerDistanceField,
  * exact), so choosing all N points costs a few full runs. It uses no randomness.
  *
  * UNIFORM draws N distinct vertices with equal probability, seeded (std::mt19937 with its own
  * integer-range conversion, so every platform draws the same points).
  *
  * Once every point is chosen, the distances from each reference point to every vertex are
  * computed 16 points at a time by BatchedShortestPaths, for batches of points that lie near one
  * another; its distances are Dijkstra's bit for bit, and the rows run in parallel. Entry (i, j)
  * is the distance found from whichever of i and j comes first in the row order, points 0 and 1
  * then the others by decreasing max (d (0, ·), d (1, ·)) (ties: the lower point), and (j, i) is
  * the same value: the two float sums d (i → j) and d (j → i) may differ in the last bit, and
  * the rule picks one. The matrix is exactly symmetric with a zero diagonal, in the units of the
  * graph's edge lengths, and the same bit for bit for any number of threads. Row i belongs to
  * reference point i, in the order of selection.
  *
  * On request (the overload of compute () with surface distances) the distances from each
  * reference point to every vertex are returned too: the distribution of the geodesic distances
  * from a point to the whole surface, not only to the other reference points. The GDM is the
  * same bit for bit either way.
  *
  * Geodesics are finite only within a connected component: when the graph has several, the
  * largest one (ties: the one holding the lowest vertex) is sampled, the others are dropped
  * with a PCL_WARN, and getNumberOfDroppedVertices () says how many vertices that left out. The
  * runs work on a copy of that component numbered in breadth-first order, which keeps
  * neighbouring vertices close in memory.
  */
class GeodesicFPS
{
public:
  /** \brief The sampling method type, also reachable as pcl::isomatch::SamplingMethod. */
  using SamplingMethod = pcl::isomatch::SamplingMethod;

  /** \brief The default number of reference points, the paper's N. */
  static constexpr int kDefaultReferencePoints = 256;

  GeodesicFPS () = default;

  /** \brief Give the graph to sample.
      * \param[in] graph a geodesic graph, e.g. from ESIGEstimation
      */
  void
  setInputGraph (const GeodesicGraph::ConstPtr &graph)
  {
    graph_ = graph;
  }

  /** \brief The graph given with setInputGraph (). */
  GeodesicGraph::ConstPtr
  getInputGraph () const
  {
    return graph_;
  }

  /** \brief Set the number N of reference points.
      * \param[in] n at least 1 and at most the size of the largest component (default 256)
      */
  void
  setNumberOfReferencePoints (int n)
  {
    reference_points_ = n;
  }

  /** \brief The number N of reference points. */
  int
  getNumberOfReferencePoints () const
  {
    return reference_points_;
  }

  /** \brief Choose farthest point or uniform sampling.
      * \param[in] method the sampling method (default SamplingMethod::FARTHEST_POINT)
      */
  void
  setSamplingMethod (SamplingMethod method)
  {
    method_ = method;
  }

  /** \brief The sampling method. */
  SamplingMethod
  getSamplingMethod () const
  {
    return method_;
  }

  /** \brief Set the seed of uniform sampling; farthest point sampling ignores it.
      * \param[in] seed the seed of the std::mt19937 (default 0)
      */
  void
  setSeed (unsigned seed)
  {
    seed_ = seed;
  }

  /** \brief The seed of uniform sampling. */
  unsigned
  getSeed () const
  {
    return seed_;
  }

  /** \brief Set the number of threads of the GDM rows (the choice of farthest points is
      * sequential by nature); results do not depend on it.
      * \param[in] nr_threads the number of threads, 0 for one per processor (default)
      */
  void
  setNumberOfThreads (unsigned int nr_threads = 0)
  {
    threads_ = resolveThreadCount (nr_threads);
  }

  /** \brief Choose the reference points and compute their GDM.
      * \param[out] reference_indices the N graph vertices, in the order of selection
      * \param[out] gdm the N×N geodesic distances between them
      * \return false (after a PCL_ERROR, outputs untouched) when no graph or an empty one is
      * given, N < 1, or N exceeds the number of vertices of the largest component
      */
  bool
  compute (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm);

  /** \brief Choose the reference points, compute their GDM, and the distances from each of
      * them to every vertex of the graph.
      * \param[out] reference_indices the N graph vertices, in the order of selection
      * \param[out] gdm the N×N geodesic distances between them
      * \param[out] surface_distances N × (vertices of the input graph): entry (i, v) is the
      * geodesic distance from reference point i to vertex v, +inf for the vertices outside the
      * largest component
      * \return false as compute () without surface distances, outputs untouched
      */
  bool
  compute (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm, RowMajorMatrixXf &surface_distances);

  /** \brief The number of vertices outside the largest component in the last compute (). */
  std::size_t
  getNumberOfDroppedVertices () const
  {
    return dropped_vertices_;
  }

private:
  using Index = GeodesicGraph::Index;

  /** \brief Choose the points (component numbers) and compute their GDM, both on
      * \a component, numbered 0 … m − 1 in \a vertex_of order; \a chosen is sized N. When
      * \a surface_distances (N × input vertices) is given, fill its rows too. */
  Eigen::MatrixXf
  sampleWithGDM (const GeodesicGraph &component, const std::vector<Index> &vertex_of, std::vector<Index> &chosen,
                 RowMajorMatrixXf *surface_distances) const;

  /** \brief The row order: points 0 and 1, then the others by decreasing max (d (0, ·),
      * d (1, ·)) (ties: the lower point), from \a row_distances (i, t), the distance from point
      * i to point t. */
  static std::vector<Index>
  rowOrder (const RowMajorMatrixXf &row_distances);

  /** \brief compute () with or without the surface distances. */
  bool
  computeRows (std::vector<pcl::index_t> &reference_indices, Eigen::MatrixXf &gdm, RowMajorMatrixXf *surface_distances);

  /** \brief Farthest points, ties broken by the lowest vertex of the input graph. */
  void
  farthestPointSampling (ShortestPathSearch &search, const std::vector<Index> &vertex_of,
                         std::vector<Index> &chosen) const;

  /** \brief A uniform draw of distinct vertices of the component. */
  void
  uniformSampling (const std::vector<Index> &vertex_of, std::vector<Index> &chosen) const;

  GeodesicGraph::ConstPtr graph_;
  int reference_points_ = kDefaultReferencePoints;
  SamplingMethod method_ = SamplingMethod::FARTHEST_POINT;
  unsigned seed_ = 0;
  unsigned int threads_ = resolveThreadCount (0);
  std::size_t dropped_vertices_ = 0;
};
} // namespace isomatch
} // namespace pcl
