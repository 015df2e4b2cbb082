#include <pcl_isomatch/cloud_smoothing.h>
#include <pcl_isomatch/detail/thread_count.h>

#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace
{
/** The median over the points of the distance to their k-th nearest neighbour. */
double
medianNeighbourDistance (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr &cloud, int k)
{
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  std::vector<float> distances (cloud->size ());
  pcl::Indices indices;
  std::vector<float> squared;
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    tree.nearestKSearch ((*cloud)[i], k + 1, indices, squared); // the point itself comes first
    distances[i] = std::sqrt (squared.back ());
  }
  const auto middle = distances.begin () + static_cast<std::ptrdiff_t> (distances.size () / 2);
  std::nth_element (distances.begin (), middle, distances.end ());
  return *middle;
}
} // namespace

double
smoothCloud (const pcl::PointCloud<pcl::PointNormal> &points, int neighbours, double radius_factor, int threads,
             pcl::PointCloud<pcl::PointNormal> &smoothed)
{
  smoothed.clear ();
  if (neighbours < 3 || !(radius_factor > 0.0) || points.size () <= static_cast<std::size_t> (neighbours))
    return 0.0;
  pcl::PointCloud<pcl::PointXYZ>::Ptr positions (new pcl::PointCloud<pcl::PointXYZ>);
  positions->resize (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
    (*positions)[i].getVector3fMap () = points[i].getVector3fMap ();
  const double radius = radius_factor * medianNeighbourDistance (positions, neighbours);
  if (!(radius > 0.0))
    return 0.0;

  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> fitting;
  fitting.setInputCloud (positions);
  fitting.setSearchMethod (pcl::search::KdTree<pcl::PointXYZ>::Ptr (new pcl::search::KdTree<pcl::PointXYZ>));
  fitting.setSearchRadius (radius);
  fitting.setPolynomialOrder (2);
  fitting.setComputeNormals (true);
  fitting.setNumberOfThreads (resolveThreadCount (static_cast<unsigned int> (std::max (threads, 0))));
  pcl::PointCloud<pcl::PointNormal> fitted;
  fitting.process (fitted);

  // Threads append their points in the order they finish: put them back in the input's order.
  const pcl::PointIndicesPtr sources = fitting.getCorrespondingIndices ();
  std::vector<std::size_t> order (fitted.size ());
  std::iota (order.begin (), order.end (), 0);
  std::sort (order.begin (), order.end (),
             [&sources] (std::size_t a, std::size_t b) { return sources->indices[a] < sources->indices[b]; });
  // A fit's normal has no sign of its own: orient it towards the origin, as NormalEstimation does.
  smoothed.reserve (fitted.size ());
  for (const std::size_t i : order)
  {
    pcl::PointNormal point = fitted[i];
    pcl::flipNormalTowardsViewpoint (point, 0.f, 0.f, 0.f, point.normal_x, point.normal_y, point.normal_z);
    smoothed.push_back (point);
  }
  return radius;
}
} // namespace isomatch
} // namespace pcl
