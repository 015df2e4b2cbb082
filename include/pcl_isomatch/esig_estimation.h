#pragma once

#include <pcl_isomatch/detail/thread_count.h>
#include <pcl_isomatch/detail/uniform_grid.h>
#include <pcl_isomatch/geodesic_graph.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The smallest and largest bounding box diagonals, in units, of a surface whose point
  * spacings float distances measure: below, squared distances between neighbours underflow; above,
  * they overflow, and every sphere of influence would meet every other. ESIGEstimation,
  * computeSignature and loadSurface refuse surfaces outside this range; the signature is scale
  * invariant, so a rescaled surface loses nothing.
  */
constexpr double kSmallestSurfaceExtent = 1e-15, kLargestSurfaceExtent = 1e15;

namespace detail
{
/** \brief An edge found by the sphere test, before the outlier pruning. */
struct CandidateEdge
{
  GeodesicGraph::Index from, to;
  float length;
};
} // namespace detail

/** \brief The default k of the eSIG: each sphere of influence reaches the 6th nearest neighbour.
  *
  * Two spheres of radius r_k intersect when their centres are up to 2·r_k apart, a disc holding
  * about 4k samples on a uniformly sampled surface, so a vertex gets about 4k − 1 edges (23 for
  * k = 6). k = 1 is the plain SIG, which falls apart into clusters (the paper's reason for
  * k > 1). The error of a graph path is mostly the zig-zag of its edges, which shrinks as the
  * edges point in more directions, while the cost of every Dijkstra run grows with the edge
  * count. With k = 6, test_esig_estimation checks that on uniform samples of a plane, a cylinder
  * and a sphere the mean relative error over pairs ten or more spacings apart stays below 1.5 %,
  * under a quarter of the bin width of a 16-bin GDM histogram, and that the error grows as k
  * shrinks.
  */
constexpr int kDefaultESIGNeighbours = 6;

/** \brief The paper's largest angle between the unsigned surfel normals of an eSIG edge: 60°.
  *
  * Neighbouring surfels of a smooth, densely sampled surface differ by a few degrees; faces of a
  * coarse mesh meeting at a crease by up to a few tens. 60° keeps those edges, yet cuts edges
  * between nearly perpendicular sheets that pass close to each other (a hand touching a hip).
  */
constexpr float kPaperMaxNormalAngle = static_cast<float> (M_PI / 3.0);

/** \brief The default largest angle between the unsigned surfel normals of an eSIG edge: 30°,
  * stricter than the paper's kPaperMaxNormalAngle. On TOSCA-76 it cuts more of the edges that
  * join touching parts of a shape (docs/PARAMETER_STUDY.md). Every class and app shares it. (It
  * replaces kDefaultMaxNormalAngle, which was 60°: the new name makes old uses fail to compile
  * rather than change their graph.)
  */
constexpr float kSignatureMaxNormalAngle = static_cast<float> (30.0 * M_PI / 180.0);

/** \brief The default fence factor of the edge-length outlier test: Tukey's 1.5. */
constexpr float kDefaultFenceFactor = 1.5f;

/** \brief Build the extended sphere-of-influence graph (eSIG) of an oriented point cloud
  * (Ruggeri & Saupe 2008, §3, after Klein & Zachmann 2004).
  *
  * Every point p_i gets a sphere of influence of radius r_i, the distance to its k-th nearest
  * neighbour. Two points are joined by an edge weighted with their Euclidean distance when
  * - their spheres intersect: ‖p_i − p_j‖ ≤ r_i + r_j;
  * - their normals agree: the unsigned angle, acos |n_i · n_j|, is at most the maximal normal
  *   angle. The sign of a normal is ignored, so normals flipped by a mesh's inconsistent winding
  *   or an unoriented normal estimate do not cut the graph; the price is that two parallel
  *   sheets facing each other (the two sides of a thin plate) are not told apart;
  * - their length is not an outlier: edges longer than Q3 + f·(Q3 − Q1) of the lengths of the
  *   edges that passed the two tests above (quartiles by linear interpolation) are pruned.
  *
  * Graph vertex v is the point (*indices)[v] (the v-th point when no indices are given); its
  * normal is the normal with the same cloud index. Points with a non-finite position or normal,
  * or a zero normal, become isolated vertices.
  */
template <typename PointInT, typename PointNT>
class ESIGEstimation : public pcl::PCLBase<PointInT>
{
public:
  using Ptr = shared_ptr<ESIGEstimation<PointInT, PointNT>>;
  using ConstPtr = shared_ptr<const ESIGEstimation<PointInT, PointNT>>;
  using PointCloudIn = pcl::PointCloud<PointInT>;
  using PointCloudN = pcl::PointCloud<PointNT>;
  using PointCloudNConstPtr = typename PointCloudN::ConstPtr;
  using KdTree = pcl::search::Search<PointInT>;
  using KdTreePtr = typename KdTree::Ptr;

  ESIGEstimation () = default;

  /** \brief Give the normals, one per point of the input cloud (same cloud indices).
      * \param[in] normals the surfel normals; need not be unit length nor consistently oriented
      */
  void
  setInputNormals (const PointCloudNConstPtr &normals)
  {
    normals_ = normals;
  }

  /** \brief The normals given with setInputNormals (). */
  PointCloudNConstPtr
  getInputNormals () const
  {
    return normals_;
  }

  /** \brief Give a search structure for the neighbour queries.
      *
      * It is (re)built on the input cloud and indices unless it already searches exactly those.
      * Without one, the queries go to a UniformGrid of the points, which finds the same
      * neighbours and distances as a pcl::search::KdTree, bit for bit, in a fraction of the time.
      * \param[in] tree the search structure, or null for the grid
      */
  void
  setSearchMethod (const KdTreePtr &tree)
  {
    tree_ = tree;
  }

  /** \brief The search structure given, if any. */
  KdTreePtr
  getSearchMethod () const
  {
    return tree_;
  }

  /** \brief Set k: the sphere of influence of a point reaches its k-th nearest neighbour.
      * \param[in] k at least 1 and below the number of points (default kDefaultESIGNeighbours)
      */
  void
  setKSearch (int k)
  {
    k_ = k;
  }

  /** \brief The k of the spheres of influence. */
  int
  getKSearch () const
  {
    return k_;
  }

  /** \brief Set the largest unsigned angle between the normals of two joined points.
      * \param[in] radians from 0; π/2 or more disables the test (default kSignatureMaxNormalAngle, 30°;
      * SignatureParameters::validate () asks for (0, π])
      */
  void
  setMaxNormalAngle (float radians)
  {
    max_normal_angle_ = radians;
  }

  /** \brief The largest unsigned angle between the normals of two joined points, in radians. */
  float
  getMaxNormalAngle () const
  {
    return max_normal_angle_;
  }

  /** \brief Set the fence factor f: edges longer than Q3 + f·IQR of all edge lengths go.
      * \param[in] factor from 0; +inf disables the pruning (default kDefaultFenceFactor)
      */
  void
  setFenceFactor (float factor)
  {
    fence_factor_ = factor;
  }

  /** \brief The fence factor of the edge-length outlier test. */
  float
  getFenceFactor () const
  {
    return fence_factor_;
  }

  /** \brief Set the number of threads of the neighbour searches; the graph is the same for
      * any number.
      * \param[in] nr_threads the number of threads, 0 for one per processor (default)
      */
  void
  setNumberOfThreads (unsigned int nr_threads = 0)
  {
    threads_ = resolveThreadCount (nr_threads);
  }

  /** \brief Build the eSIG of the input cloud (restricted to the indices, if any).
      * \param[out] graph the eSIG, one vertex per point
      * \return false (after a PCL_ERROR, leaving \a graph untouched) when the input is empty,
      * the normals are missing or differ in number from the cloud, k is not in [1, number of
      * finite points − 1], the finite points' bounding box diagonal is outside
      * [kSmallestSurfaceExtent, kLargestSurfaceExtent], or the normal angle or fence factor is
      * negative or NaN
      */
  bool
  compute (GeodesicGraph &graph);

protected:
  /** \brief The class name used in messages. */
  const std::string &
  getClassName () const
  {
    return class_name_;
  }

  using pcl::PCLBase<PointInT>::input_;
  using pcl::PCLBase<PointInT>::indices_;
  using pcl::PCLBase<PointInT>::fake_indices_;

private:
  bool
  checkParameters () const;

  /** \brief Build the grid, or prepare the given search structure. */
  void
  prepareSearch (const std::vector<bool> &searchable);

  /** \brief Unit normals (zero where unusable) and finiteness per vertex, and the bounding box
      * diagonal of the finite points; returns the number of finite points. */
  std::size_t
  prepareVertices (std::vector<Eigen::Vector3f> &unit_normal, std::vector<bool> &searchable, double &extent) const;

  /** \brief The radius of every vertex's sphere of influence (0 for unsearchable ones). */
  std::vector<float>
  computeSphereRadii (const std::vector<bool> &searchable) const;

  /** \brief The pairs whose spheres intersect and whose normals agree, each once. */
  std::vector<detail::CandidateEdge>
  findIntersectingSpheres (const std::vector<Eigen::Vector3f> &unit_normal, const std::vector<float> &radius) const;

  PointCloudNConstPtr normals_;
  KdTreePtr tree_;
  /** The searchable vertices when no search structure is given, and their numbering there. */
  UniformGrid grid_;
  std::vector<UniformGrid::Index> point_of_vertex_;
  std::vector<GeodesicGraph::Index> vertex_of_point_;
  int k_ = kDefaultESIGNeighbours;
  float max_normal_angle_ = kSignatureMaxNormalAngle;
  float fence_factor_ = kDefaultFenceFactor;
  unsigned int threads_ = resolveThreadCount (0);
  std::string class_name_ = "ESIGEstimation";
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/esig_estimation.hpp>
#endif
