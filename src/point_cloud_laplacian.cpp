#include <pcl_isomatch/point_cloud_laplacian.h>

#include <pcl/common/point_tests.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace pcl
{
namespace isomatch
{
namespace
{
// A neighbour more than 30° out of the centre's tangent plane lies on another sheet — the far
// side of a thin part, a limb that touches — and would bridge it: it is no candidate. Without
// this test a 10,000-point cloud of TOSCA's david0 gave eigenvalues up to 34 % above its mesh's.
constexpr double kMaxPlaneAngleSine = 0.5;

struct PlanePoint
{
  Eigen::Vector2d position;
  int neighbour; // -1 for the centre point itself
};

double
turn (const PlanePoint &o, const PlanePoint &a, const PlanePoint &b)
{
  const Eigen::Vector2d u = a.position - o.position, v = b.position - o.position;
  return u.x () * v.y () - u.y () * v.x ();
}

// Andrew's monotone chain: the hull's corners counter-clockwise, collinear points left out.
std::vector<PlanePoint>
convexHull (std::vector<PlanePoint> points)
{
  std::sort (points.begin (), points.end (), [] (const PlanePoint &a, const PlanePoint &b) {
    return a.position.x () < b.position.x () ||
           (a.position.x () == b.position.x () && a.position.y () < b.position.y ());
  });
  std::vector<PlanePoint> hull (2 * points.size ());
  std::size_t size = 0;
  for (std::size_t i = 0; i < points.size (); ++i)
  {
    while (size >= 2 && turn (hull[size - 2], hull[size - 1], points[i]) <= 0.0)
      --size;
    hull[size++] = points[i];
  }
  for (std::size_t i = points.size () - 1, lower = size + 1; i-- > 0;)
  {
    while (size >= lower && turn (hull[size - 2], hull[size - 1], points[i]) <= 0.0)
      --size;
    hull[size++] = points[i];
  }
  hull.resize (size > 1 ? size - 1 : size);
  return hull;
}

// The triangles of the tangent-plane Delaunay triangulation of the centre's neighbours that
// touch the centre. The centre's Voronoi cell is {x : x·q ≤ |q|²/2 for every neighbour q}; the
// neighbours whose constraint bounds it are the corners of the hull of the polar duals q / |q|²
// and of the origin other than the origin, and two consecutive ones share a Voronoi vertex, which
// is the Delaunay triangle (centre, a, b).
void
localDelaunayTriangles (int centre, const std::vector<PlanePoint> &neighbours,
                        std::vector<LaplacianTriangle> &triangles)
{
  std::vector<PlanePoint> duals{{Eigen::Vector2d::Zero (), -1}};
  for (const PlanePoint &q : neighbours)
    duals.push_back ({q.position / q.position.squaredNorm (), q.neighbour});
  const std::vector<PlanePoint> hull = convexHull (duals);
  if (hull.size () < 3)
    return;
  for (std::size_t t = 0; t < hull.size (); ++t)
  {
    const int a = hull[t].neighbour, b = hull[(t + 1) % hull.size ()].neighbour;
    if (a >= 0 && b >= 0)
      triangles.push_back ({{centre, a, b}, 1.0 / 3.0});
  }
}
} // namespace

bool
buildPointCloudLaplacian (const pcl::PointCloud<pcl::PointNormal> &cloud, int neighbours,
                          LaplaceBeltramiOperator &laplacian, std::string &error)
{
  laplacian = LaplaceBeltramiOperator ();
  if (neighbours < 3)
  {
    error = "the point-cloud Laplacian needs at least 3 neighbours per point, not " + std::to_string (neighbours);
    return false;
  }
  const auto usable = std::make_shared<pcl::Indices> ();
  for (std::size_t i = 0; i < cloud.size (); ++i)
    if (pcl::isFinite (cloud[i]) && cloud[i].getNormalVector3fMap ().allFinite () &&
        cloud[i].getNormalVector3fMap ().squaredNorm () > 0.f)
      usable->push_back (static_cast<pcl::index_t> (i));
  if (usable->size () <= static_cast<std::size_t> (neighbours))
  {
    error = "the cloud has " + std::to_string (usable->size ()) + " points with finite positions and normals, " +
            "no more than the " + std::to_string (neighbours) + " neighbours of its Laplacian";
    return false;
  }
  pcl::search::KdTree<pcl::PointNormal> tree;
  tree.setInputCloud (cloud.makeShared (), usable);

  // A point at the position of a lower-numbered one is a copy: it takes no part.
  std::vector<pcl::Indices> found (cloud.size ());
  std::vector<bool> copy (cloud.size (), false);
  std::vector<float> squared_distances;
  for (const pcl::index_t i : *usable)
  {
    tree.nearestKSearch (cloud[i], neighbours + 1, found[static_cast<std::size_t> (i)], squared_distances);
    for (std::size_t n = 0; n < found[static_cast<std::size_t> (i)].size (); ++n)
      if (squared_distances[n] == 0.f && found[static_cast<std::size_t> (i)][n] < i)
        copy[static_cast<std::size_t> (i)] = true;
  }

  std::vector<LaplacianTriangle> triangles;
  std::vector<PlanePoint> plane;
  for (const pcl::index_t i : *usable)
  {
    if (copy[static_cast<std::size_t> (i)])
      continue;
    const Eigen::Vector3d centre = cloud[i].getVector3fMap ().cast<double> ();
    const Eigen::Vector3d normal = cloud[i].getNormalVector3fMap ().cast<double> ().normalized ();
    const Eigen::Vector3d u = normal.unitOrthogonal (), v = normal.cross (u);
    plane.clear ();
    for (const pcl::index_t j : found[static_cast<std::size_t> (i)])
    {
      if (j == i || copy[static_cast<std::size_t> (j)])
        continue;
      const Eigen::Vector3d offset = cloud[j].getVector3fMap ().cast<double> () - centre;
      const Eigen::Vector2d q (offset.dot (u), offset.dot (v));
      // Off the tangent plane by more than 30° it is on another sheet; at the centre's own
      // projection it has no polar dual.
      const double height = offset.dot (normal);
      if (height * height <= kMaxPlaneAngleSine * kMaxPlaneAngleSine * offset.squaredNorm () && q.squaredNorm () > 0.0)
        plane.push_back ({q, static_cast<int> (j)});
    }
    localDelaunayTriangles (static_cast<int> (i), plane, triangles);
  }
  const Eigen::Matrix3Xd positions =
      cloud.getMatrixXfMap (3, sizeof (pcl::PointNormal) / sizeof (float), 0).cast<double> ();
  assembleCotangentLaplacian (positions, triangles, laplacian);
  if (laplacian.vertices.empty ())
  {
    error = "no local triangle of the cloud has an area: its points lie on a line";
    return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
