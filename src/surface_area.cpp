#include <pcl_isomatch/surface_area.h>

#include <pcl/common/point_tests.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace isomatch
{
double
estimateSurfaceArea (const pcl::PointCloud<pcl::PointNormal> &cloud, int k)
{
  if (k < 1)
    return 0.0;
  const auto finite = std::make_shared<pcl::Indices> ();
  for (std::size_t i = 0; i < cloud.size (); ++i)
    if (pcl::isFinite (cloud[i]))
      finite->push_back (static_cast<pcl::index_t> (i));
  if (finite->size () <= static_cast<std::size_t> (k))
    return 0.0;
  pcl::search::KdTree<pcl::PointNormal> tree;
  tree.setInputCloud (cloud.makeShared (), finite);
  pcl::Indices neighbours;
  std::vector<float> squared_distances;
  double sum = 0.0;
  // The 4k + 1 nearest points include the point itself; see the header for the normal test.
  const int searched = 4 * k + 1;
  for (const pcl::index_t i : *finite)
  {
    tree.nearestKSearch (cloud[i], searched, neighbours, squared_distances);
    const Eigen::Vector3f normal = cloud[i].getNormalVector3fMap ();
    int found = 0;
    float squared_radius = squared_distances.back ();
    for (std::size_t n = 0; n < neighbours.size (); ++n)
    {
      if (neighbours[n] == i)
        continue;
      if (cloud[neighbours[n]].getNormalVector3fMap ().dot (normal) > 0.f && ++found == k)
      {
        squared_radius = squared_distances[n];
        break;
      }
    }
    sum += squared_radius;
  }
  return M_PI * sum / k;
}

double
logSizeDifference (double area_1, double area_2)
{
  return 0.5 * std::abs (std::log (area_1) - std::log (area_2));
}
} // namespace isomatch
} // namespace pcl
