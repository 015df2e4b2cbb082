#include "synthetic_meshing.h"

#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_map>

namespace pcl
{
namespace isomatch
{
namespace synthetic
{
namespace
{
constexpr double two_pi = 6.283185307179586476925;

double
segmentDistance (const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  const Eigen::Vector3d ab = b - a;
  const double length_squared = ab.squaredNorm ();
  const double t = length_squared > 0.0 ? std::clamp ((p - a).dot (ab) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm ();
}

/** Signed distance to one limb: exact, since a capsule chain is the union of its capsules. */
double
limbDistance (const Skeleton &skeleton, const Skeleton::Limb &limb, const Eigen::Vector3d &p)
{
  double distance = std::numeric_limits<double>::max ();
  for (std::size_t k = 0; k + 1 < limb.chain.size (); ++k)
    distance =
        std::min (distance, segmentDistance (p, skeleton.joints[limb.chain[k]], skeleton.joints[limb.chain[k + 1]]));
  return distance - limb.radius;
}

/** Polynomial smooth minimum: equals min (a, b) when they differ by more than `width`. */
double
smoothMin (double a, double b, double width)
{
  if (width <= 0.0)
    return std::min (a, b);
  const double h = std::max (width - std::abs (a - b), 0.0) / width;
  return std::min (a, b) - h * h * width * 0.25;
}

/** The six tetrahedra of the Freudenthal split of a cube, as corner numbers (bit 0: +x, bit 1:
  * +y, bit 2: +z), each ordered to be positively oriented. Every edge joins a corner to one
  * with a superset of its bits, so neighbouring cubes split their shared faces alike. */
std::array<std::array<int, 4>, 6>
freudenthalTetrahedra ()
{
  auto offset = [] (int corner) { return Eigen::Vector3d (corner & 1, (corner >> 1) & 1, (corner >> 2) & 1); };
  std::array<std::array<int, 4>, 6> tetrahedra;
  std::array<int, 3> axes{0, 1, 2};
  int t = 0;
  do
  {
    std::array<int, 4> tet{0, 1 << axes[0], (1 << axes[0]) | (1 << axes[1]), 7};
    Eigen::Matrix3d edges;
    edges << offset (tet[1]), offset (tet[2]), offset (tet[3]);
    if (edges.determinant () < 0.0)
      std::swap (tet[2], tet[3]);
    tetrahedra[t++] = tet;
  } while (std::next_permutation (axes.begin (), axes.end ()));
  return tetrahedra;
}

bool
isOddPermutation (const std::array<int, 4> &order)
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      inversions += order[i] > order[j];
  return inversions % 2 == 1;
}

/** Triangles of `field < 0` inside one positively oriented tetrahedron. vertex_on (k, l)
  * returns the mesh vertex on the edge between tetrahedron corners k and l. */
template <typename VertexOn>
void
polygoniseTetrahedron (const std::array<double, 4> &value, const VertexOn &vertex_on,
                       std::vector<Eigen::Vector3i> &faces)
{
  // Face opposite corner k, wound so its normal points away from k.
  static const int opposite[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::array<int, 4> inside{}, outside{};
  int inside_count = 0, outside_count = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (value[k] < 0.0)
      inside[inside_count++] = k;
    else
      outside[outside_count++] = k;
  }
  if (inside_count == 0 || inside_count == 4)
    return;
  if (inside_count != 2)
  {
    // One corner on its own: cut it off, facing away from it if it is inside.
    const int lone = inside_count == 1 ? inside[0] : outside[0];
    const int *f = opposite[lone];
    const int first = vertex_on (lone, f[0]);
    const int second = vertex_on (lone, f[1]);
    const int third = vertex_on (lone, f[2]);
    if (inside_count == 1)
      faces.emplace_back (first, second, third);
    else
      faces.emplace_back (first, third, second);
    return;
  }
  // Two in (a, b), two out (c, d); with (a, b, c, d) positively oriented the quad
  // ac–ad–bd–bc faces from {a, b} towards {c, d}.
  std::array<int, 4> order{inside[0], inside[1], outside[0], outside[1]};
  if (isOddPermutation (order))
    std::swap (order[2], order[3]);
  const int ac = vertex_on (order[0], order[2]);
  const int ad = vertex_on (order[0], order[3]);
  const int bd = vertex_on (order[1], order[3]);
  const int bc = vertex_on (order[1], order[2]);
  faces.emplace_back (ac, ad, bd);
  faces.emplace_back (ac, bd, bc);
}
} // namespace

Random::Random (unsigned seed, unsigned stream, unsigned member)
{
  std::seed_seq sequence{seed, stream, member};
  engine_.seed (sequence);
}

double
Random::uniform (double low, double high)
{
  const std::uint64_t upper = engine_ () >> 5;
  const std::uint64_t lower = engine_ () >> 6;
  const double unit = static_cast<double> ((upper << 26) | lower) * 0x1.0p-53;
  return low + (high - low) * unit;
}

double
Random::normal ()
{
  // Box–Muller; 1 - uniform lies in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt (-2.0 * std::log (1.0 - uniform (0.0, 1.0)));
  return radius * std::cos (two_pi * uniform (0.0, 1.0));
}

Eigen::Matrix3d
Random::rotation ()
{
  // A normalised 4D Gaussian is a uniform unit quaternion.
  const double w = normal ();
  const double x = normal ();
  const double y = normal ();
  const double z = normal ();
  return Eigen::Quaterniond (w, x, y, z).normalized ().toRotationMatrix ();
}

std::vector<Eigen::Vector2d>
polylineFromTurns (double spacing, const std::vector<double> &turns)
{
  std::vector<Eigen::Vector2d> points{Eigen::Vector2d::Zero (), Eigen::Vector2d (spacing, 0.0)};
  double heading = 0.0;
  for (double turn : turns)
  {
    heading += turn;
    points.push_back (points.back () + spacing * Eigen::Vector2d (std::cos (heading), std::sin (heading)));
  }
  return points;
}

TriangleMesh
ruledSheet (const std::vector<Eigen::Vector2d> &curve, double height, int rows)
{
  TriangleMesh mesh;
  const int columns = static_cast<int> (curve.size ());
  for (int j = 0; j < rows; ++j)
    for (const auto &point : curve)
      mesh.vertices.emplace_back (point.x (), height * j / (rows - 1), point.y ());
  for (int j = 0; j + 1 < rows; ++j)
    for (int i = 0; i + 1 < columns; ++i)
    {
      const int a = j * columns + i;
      const int b = a + 1;
      const int c = a + columns + 1;
      const int d = a + columns;
      mesh.faces.emplace_back (a, b, c);
      mesh.faces.emplace_back (a, c, d);
    }
  return mesh;
}

bool
curveHasClearance (const std::vector<Eigen::Vector2d> &curve, double spacing, double gap)
{
  const auto skip = static_cast<std::size_t> (std::ceil (3.0 * gap / spacing));
  for (std::size_t i = 0; i < curve.size (); ++i)
    for (std::size_t j = i + skip + 1; j < curve.size (); ++j)
      if ((curve[i] - curve[j]).norm () < gap)
        return false;
  return true;
}

int
Skeleton::addJoint (const Eigen::Vector3d &position)
{
  joints.push_back (position);
  return static_cast<int> (joints.size ()) - 1;
}

int
Skeleton::addJoint (int from, const Eigen::Vector3d &offset)
{
  return addJoint (Eigen::Vector3d (joints[from] + offset));
}

void
Skeleton::addLimb (const std::vector<int> &chain, double radius)
{
  limbs.push_back ({chain, radius});
}

bool
hasClearance (const Skeleton &skeleton, double gap)
{
  double thinnest = std::numeric_limits<double>::max ();
  for (const auto &limb : skeleton.limbs)
    thinnest = std::min (thinnest, limb.radius);
  const double step = 0.5 * thinnest;

  // Nodes: the joints (with the largest radius of the limbs through them), then points at most
  // `step` apart along every bone; edges link consecutive nodes along the bones.
  std::vector<Eigen::Vector3d> position = skeleton.joints;
  std::vector<double> radius (position.size (), 0.0);
  std::vector<std::vector<std::pair<int, double>>> links (position.size ());
  auto link = [&links] (int a, int b, double length) {
    links[a].emplace_back (b, length);
    links[b].emplace_back (a, length);
  };
  for (const auto &limb : skeleton.limbs)
    for (std::size_t k = 0; k < limb.chain.size (); ++k)
    {
      const int joint = limb.chain[k];
      radius[joint] = std::max (radius[joint], limb.radius);
      if (k == 0)
        continue;
      const int from = limb.chain[k - 1];
      const double length = (skeleton.joints[joint] - skeleton.joints[from]).norm ();
      const int pieces = std::max (1, static_cast<int> (std::ceil (length / step)));
      int previous = from;
      for (int piece = 1; piece < pieces; ++piece)
      {
        position.push_back (skeleton.joints[from] + (skeleton.joints[joint] - skeleton.joints[from]) * piece / pieces);
        radius.push_back (limb.radius);
        links.emplace_back ();
        const int node = static_cast<int> (position.size ()) - 1;
        link (previous, node, length / pieces);
        previous = node;
      }
      link (previous, joint, length / pieces);
    }

  const int nodes = static_cast<int> (position.size ());
  std::vector<double> along (nodes);
  using Entry = std::pair<double, int>;
  for (int source = 0; source < nodes; ++source)
  {
    // Dijkstra: distance along the skeleton from `source` to every node.
    std::fill (along.begin (), along.end (), std::numeric_limits<double>::max ());
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    along[source] = 0.0;
    queue.emplace (0.0, source);
    while (!queue.empty ())
    {
      const auto [distance, node] = queue.top ();
      queue.pop ();
      if (distance > along[node])
        continue;
      for (const auto &[next, length] : links[node])
        if (distance + length < along[next])
        {
          along[next] = distance + length;
          queue.emplace (along[next], next);
        }
    }
    for (int other = source + 1; other < nodes; ++other)
    {
      const double required = radius[source] + radius[other] + gap + skeleton.blend + step;
      if (along[other] > 2.0 * required && (position[source] - position[other]).norm () < required)
        return false;
    }
  }
  return true;
}

TriangleMesh
skeletonSurface (const Skeleton &skeleton, double spacing)
{
  // Far from a limb its distance cannot matter; `reach` bounds where it is evaluated.
  const double margin = skeleton.blend + 3.0 * spacing;
  std::vector<Eigen::AlignedBox3d> reach;
  Eigen::AlignedBox3d all;
  for (const auto &limb : skeleton.limbs)
  {
    Eigen::AlignedBox3d box;
    for (int joint : limb.chain)
      box.extend (skeleton.joints[joint]);
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant (limb.radius + margin);
    box = Eigen::AlignedBox3d (Eigen::Vector3d (box.min () - pad), Eigen::Vector3d (box.max () + pad));
    reach.push_back (box);
    all.extend (box);
  }
  auto field = [&] (const Eigen::Vector3d &p) {
    double value = margin;
    bool near_any = false;
    for (std::size_t i = 0; i < skeleton.limbs.size (); ++i)
    {
      if (!reach[i].contains (p))
        continue;
      const double distance = limbDistance (skeleton, skeleton.limbs[i], p);
      value = near_any ? smoothMin (value, distance, skeleton.blend) : distance;
      near_any = true;
    }
    return value;
  };
  return levelSetMesh (field, all, spacing);
}

TriangleMesh
levelSetMesh (const std::function<double (const Eigen::Vector3d &)> &field, const Eigen::AlignedBox3d &box,
              double spacing)
{
  static const auto tetrahedra = freudenthalTetrahedra ();
  const Eigen::Vector3d origin = box.min () - Eigen::Vector3d::Constant (2.0 * spacing);
  const Eigen::Vector3d extent = box.sizes () + Eigen::Vector3d::Constant (4.0 * spacing);
  const int nx = static_cast<int> (std::ceil (extent.x () / spacing)) + 1;
  const int ny = static_cast<int> (std::ceil (extent.y () / spacing)) + 1;
  const int nz = static_cast<int> (std::ceil (extent.z () / spacing)) + 1;
  auto grid_point = [&] (int x, int y, int z) {
    return Eigen::Vector3d (origin + spacing * Eigen::Vector3d (x, y, z));
  };
  // Values this close to zero are pushed off it, so no vertex lands on a grid point (which
  // would make the surface non-manifold) and no two vertices coincide in float.
  const double nudge = 0.01 * spacing;
  auto evaluate_slice = [&] (int z, std::vector<double> &slice) {
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
      {
        double value = field (grid_point (x, y, z));
        if (std::abs (value) < nudge)
          value = value < 0.0 ? -nudge : nudge;
        slice[static_cast<std::size_t> (y) * nx + x] = value;
      }
  };

  TriangleMesh mesh;
  std::unordered_map<std::int64_t, int> vertex_of_edge;
  std::vector<double> below (static_cast<std::size_t> (nx) * ny);
  std::vector<double> above (below.size ());
  evaluate_slice (0, below);
  for (int z = 0; z + 1 < nz; ++z)
  {
    evaluate_slice (z + 1, above);
    for (int y = 0; y + 1 < ny; ++y)
      for (int x = 0; x + 1 < nx; ++x)
      {
        std::array<double, 8> value;
        int negative = 0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const auto &slice = (corner & 4) ? above : below;
          value[corner] = slice[static_cast<std::size_t> (y + ((corner >> 1) & 1)) * nx + x + (corner & 1)];
          negative += value[corner] < 0.0;
        }
        if (negative == 0 || negative == 8)
          continue;

        // The vertex on the cube edge between corners k and l, shared with every cell that
        // has the same edge: keyed by its lower grid point and its direction bits.
        auto vertex_between = [&] (int k, int l) {
          const int low = (k & l) == k ? k : l;
          const int gx = x + (low & 1), gy = y + ((low >> 1) & 1), gz = z + ((low >> 2) & 1);
          const std::int64_t key = ((static_cast<std::int64_t> (gz) * ny + gy) * nx + gx) * 8 + (k ^ l);
          const auto found = vertex_of_edge.find (key);
          if (found != vertex_of_edge.end ())
            return found->second;
          const Eigen::Vector3d pk = grid_point (x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1));
          const Eigen::Vector3d pl = grid_point (x + (l & 1), y + ((l >> 1) & 1), z + ((l >> 2) & 1));
          const double t = value[k] / (value[k] - value[l]);
          mesh.vertices.push_back (pk + t * (pl - pk));
          const int index = static_cast<int> (mesh.vertices.size ()) - 1;
          vertex_of_edge.emplace (key, index);
          return index;
        };
        for (const auto &tet : tetrahedra)
        {
          const std::array<double, 4> tet_value{value[tet[0]], value[tet[1]], value[tet[2]], value[tet[3]]};
          polygoniseTetrahedron (
              tet_value, [&] (int k, int l) { return vertex_between (tet[k], tet[l]); }, mesh.faces);
        }
      }
    std::swap (below, above);
  }
  return mesh;
}

void
placeAtRandom (TriangleMesh &mesh, Random &random)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  for (const auto &v : mesh.vertices)
    centroid += v;
  centroid /= static_cast<double> (mesh.vertices.size ());

  const Eigen::Matrix3d rotation = random.rotation ();
  const double scale = std::exp (random.uniform (std::log (0.5), std::log (2.0)));
  const double tx = random.uniform (-1.0, 1.0);
  const double ty = random.uniform (-1.0, 1.0);
  const double tz = random.uniform (-1.0, 1.0);
  const Eigen::Vector3d translation (tx, ty, tz);
  for (auto &v : mesh.vertices)
    v = scale * (rotation * (v - centroid)) + translation;
}

pcl::PolygonMesh
toPolygonMesh (const TriangleMesh &mesh)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve (mesh.vertices.size ());
  for (const auto &v : mesh.vertices)
    cloud.push_back (
        pcl::PointXYZ (static_cast<float> (v.x ()), static_cast<float> (v.y ()), static_cast<float> (v.z ())));
  pcl::PolygonMesh result;
  pcl::toPCLPointCloud2 (cloud, result.cloud);
  result.polygons.reserve (mesh.faces.size ());
  for (const auto &face : mesh.faces)
  {
    pcl::Vertices polygon;
    polygon.vertices = {face[0], face[1], face[2]};
    result.polygons.push_back (polygon);
  }
  return result;
}
} // namespace synthetic
} // namespace isomatch
} // namespace pcl
