#include <pcl_isomatch/laplace_beltrami_operator.h>

#include <Eigen/Geometry>

#include <numeric>

namespace pcl
{
namespace isomatch
{
namespace
{
// A triangle's area is below this share of the mean: its cotangents are not defined.
constexpr double kDegenerateAreaShare = 1e-12;

int
findRoot (std::vector<int> &parent, int v)
{
  while (parent[static_cast<std::size_t> (v)] != v)
  {
    parent[static_cast<std::size_t> (v)] = parent[static_cast<std::size_t> (parent[static_cast<std::size_t> (v)])];
    v = parent[static_cast<std::size_t> (v)];
  }
  return v;
}
} // namespace

void
assembleCotangentLaplacian (const Eigen::Matrix3Xd &positions, const std::vector<LaplacianTriangle> &triangles,
                            LaplaceBeltramiOperator &laplacian)
{
  laplacian = LaplaceBeltramiOperator ();
  const auto count = static_cast<std::size_t> (positions.cols ());
  std::vector<double> areas (triangles.size ());
  double total_area = 0.0;
  for (std::size_t t = 0; t < triangles.size (); ++t)
  {
    const int *c = triangles[t].corners;
    const Eigen::Vector3d a = positions.col (c[0]), b = positions.col (c[1]), d = positions.col (c[2]);
    areas[t] = 0.5 * (b - a).cross (d - a).norm ();
    total_area += areas[t];
  }
  if (triangles.empty () || !(total_area > 0.0))
  {
    laplacian.dropped_vertices = count;
    return;
  }
  const double min_area = kDegenerateAreaShare * total_area / static_cast<double> (triangles.size ());

  // Connected parts of the kept triangles; the largest by area is described.
  std::vector<int> parent (count);
  std::iota (parent.begin (), parent.end (), 0);
  for (std::size_t t = 0; t < triangles.size (); ++t)
    if (areas[t] > min_area)
      for (int k = 1; k < 3; ++k)
        parent[static_cast<std::size_t> (findRoot (parent, triangles[t].corners[k]))] =
            findRoot (parent, triangles[t].corners[0]);
  std::vector<double> part_area (count, 0.0);
  for (std::size_t t = 0; t < triangles.size (); ++t)
    if (areas[t] > min_area)
      part_area[static_cast<std::size_t> (findRoot (parent, triangles[t].corners[0]))] +=
          areas[t] * triangles[t].weight;
  int largest = -1;
  for (std::size_t v = 0; v < count; ++v)
    if (part_area[v] > 0.0)
    {
      ++laplacian.components;
      if (largest < 0 || part_area[v] > part_area[static_cast<std::size_t> (largest)])
        largest = static_cast<int> (v);
    }

  std::vector<int> row (count, -1);
  std::vector<std::size_t> kept;
  for (std::size_t t = 0; t < triangles.size (); ++t)
    if (areas[t] > min_area && findRoot (parent, triangles[t].corners[0]) == largest)
    {
      kept.push_back (t);
      for (const int corner : triangles[t].corners)
        row[static_cast<std::size_t> (corner)] = 0;
    }
  for (std::size_t v = 0; v < count; ++v)
    if (row[v] == 0)
    {
      row[v] = static_cast<int> (laplacian.vertices.size ());
      laplacian.vertices.push_back (static_cast<int> (v));
    }
  laplacian.dropped_vertices = count - laplacian.vertices.size ();

  const auto rows = static_cast<Eigen::Index> (laplacian.vertices.size ());
  laplacian.mass = Eigen::VectorXd::Zero (rows);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve (12 * kept.size ());
  for (const std::size_t t : kept)
  {
    const LaplacianTriangle &triangle = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int corner = triangle.corners[k], i = triangle.corners[(k + 1) % 3], j = triangle.corners[(k + 2) % 3];
      const Eigen::Vector3d to_i = positions.col (i) - positions.col (corner);
      const Eigen::Vector3d to_j = positions.col (j) - positions.col (corner);
      // ½ cot of the angle at the corner, opposite the edge (i, j); |to_i × to_j| = 2 area.
      const double weight = triangle.weight * 0.5 * to_i.dot (to_j) / (2.0 * areas[t]);
      const int ri = row[static_cast<std::size_t> (i)], rj = row[static_cast<std::size_t> (j)];
      entries.emplace_back (ri, rj, -weight);
      entries.emplace_back (rj, ri, -weight);
      entries.emplace_back (ri, ri, weight);
      entries.emplace_back (rj, rj, weight);
      laplacian.mass (row[static_cast<std::size_t> (corner)]) += triangle.weight * areas[t] / 3.0;
    }
  }
  laplacian.stiffness.resize (rows, rows);
  laplacian.stiffness.setFromTriplets (entries.begin (), entries.end ());
}
} // namespace isomatch
} // namespace pcl
