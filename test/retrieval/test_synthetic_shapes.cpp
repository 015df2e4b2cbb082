#include <pcl_isomatch/retrieval/retrieval.h>
#include <pcl_isomatch/retrieval/synthetic_shapes.h>

#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

using pcl::isomatch::makeSyntheticCollection;
using pcl::isomatch::SyntheticCollectionOptions;
using pcl::isomatch::SyntheticShape;
using pcl::isomatch::writeSyntheticCollection;

namespace
{
// The collection of \a options, which must be valid.
std::vector<SyntheticShape>
collectionOf (const SyntheticCollectionOptions &options = {})
{
  std::vector<SyntheticShape> shapes;
  std::string error;
  EXPECT_TRUE (makeSyntheticCollection (options, shapes, error)) << error;
  return shapes;
}

constexpr double pi = 3.141592653589793238463;

struct Mesh
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
};

Mesh
toMesh (const pcl::PolygonMesh &polygon_mesh)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2 (polygon_mesh.cloud, cloud);
  Mesh mesh;
  for (const auto &p : cloud)
    mesh.vertices.emplace_back (p.x, p.y, p.z);
  for (const auto &polygon : polygon_mesh.polygons)
  {
    EXPECT_EQ (polygon.vertices.size (), 3u);
    mesh.faces.push_back ({static_cast<int> (polygon.vertices[0]), static_cast<int> (polygon.vertices[1]),
                           static_cast<int> (polygon.vertices[2])});
  }
  return mesh;
}

/** Connected components of faces sharing a vertex (union-find). */
int
faceComponents (const Mesh &mesh)
{
  std::vector<int> parent (mesh.vertices.size ());
  std::iota (parent.begin (), parent.end (), 0);
  std::function<int (int)> find = [&] (int v) { return parent[v] == v ? v : parent[v] = find (parent[v]); };
  for (const auto &f : mesh.faces)
  {
    parent[find (f[1])] = find (f[0]);
    parent[find (f[2])] = find (f[0]);
  }
  std::set<int> roots;
  for (const auto &f : mesh.faces)
    roots.insert (find (f[0]));
  return static_cast<int> (roots.size ());
}

/** Edge statistics of a triangle mesh. */
struct EdgeCounts
{
  int edges = 0;             ///< undirected
  int boundary = 0;          ///< in one face
  int non_manifold = 0;      ///< in three or more faces
  int repeated_directed = 0; ///< directed edges used twice: neighbours wound oppositely
};

EdgeCounts
countEdges (const Mesh &mesh)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto &f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      ++directed[{f[k], f[(k + 1) % 3]}];
  std::map<std::pair<int, int>, int> undirected;
  EdgeCounts counts;
  for (const auto &[edge, uses] : directed)
  {
    counts.repeated_directed += uses > 1;
    undirected[{std::min (edge.first, edge.second), std::max (edge.first, edge.second)}] += uses;
  }
  counts.edges = static_cast<int> (undirected.size ());
  for (const auto &[edge, uses] : undirected)
  {
    counts.boundary += uses == 1;
    counts.non_manifold += uses > 2;
  }
  return counts;
}

double
signedVolume (const Mesh &mesh)
{
  double volume = 0.0;
  for (const auto &f : mesh.faces)
    volume += mesh.vertices[f[0]].dot (mesh.vertices[f[1]].cross (mesh.vertices[f[2]])) / 6.0;
  return volume;
}

double
area (const Mesh &mesh)
{
  double sum = 0.0;
  for (const auto &f : mesh.faces)
    sum += 0.5 * (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross (mesh.vertices[f[2]] - mesh.vertices[f[0]]).norm ();
  return sum;
}

/** Twice the largest distance of a vertex from the centroid. */
double
size (const Mesh &mesh)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  for (const auto &v : mesh.vertices)
    centroid += v;
  centroid /= static_cast<double> (mesh.vertices.size ());
  double reach = 0.0;
  for (const auto &v : mesh.vertices)
    reach = std::max (reach, (v - centroid).norm ());
  return 2.0 * reach;
}

/** Eigenvalues of the vertex covariance over the area: unchanged by rotation, translation and
  * scaling, changed by deformation. */
Eigen::Vector3d
shapeMoments (const Mesh &mesh)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  for (const auto &v : mesh.vertices)
    mean += v;
  mean /= static_cast<double> (mesh.vertices.size ());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (const auto &v : mesh.vertices)
    covariance += (v - mean) * (v - mean).transpose ();
  covariance /= static_cast<double> (mesh.vertices.size ());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> (covariance).eigenvalues () / area (mesh);
}

/** Vertices (every `stride`-th is tested) that have another vertex within `radius` in space
  * that is farther than `factor * radius` along mesh edges: where separate parts touch. */
int
countTouchingPlaces (const Mesh &mesh, double radius, double factor, int stride)
{
  std::vector<std::vector<std::pair<int, double>>> links (mesh.vertices.size ());
  for (const auto &f : mesh.faces)
    for (int k = 0; k < 3; ++k)
    {
      const int a = f[k], b = f[(k + 1) % 3];
      const double length = (mesh.vertices[a] - mesh.vertices[b]).norm ();
      links[a].emplace_back (b, length);
      links[b].emplace_back (a, length);
    }
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
  for (const auto &v : mesh.vertices)
    cloud->push_back (
        pcl::PointXYZ (static_cast<float> (v.x ()), static_cast<float> (v.y ()), static_cast<float> (v.z ())));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);

  const double limit = factor * radius;
  std::vector<double> along (mesh.vertices.size (), std::numeric_limits<double>::infinity ());
  std::vector<int> visited;
  int touching = 0;
  for (int source = 0; source < static_cast<int> (mesh.vertices.size ()); source += stride)
  {
    // Dijkstra along the edges, bounded by `limit`.
    for (int v : visited)
      along[v] = std::numeric_limits<double>::infinity ();
    visited.clear ();
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    along[source] = 0.0;
    visited.push_back (source);
    queue.emplace (0.0, source);
    while (!queue.empty ())
    {
      const auto [distance, v] = queue.top ();
      queue.pop ();
      if (distance > along[v])
        continue;
      for (const auto &[w, length] : links[v])
        if (distance + length < along[w] && distance + length <= limit)
        {
          if (std::isinf (along[w]))
            visited.push_back (w);
          along[w] = distance + length;
          queue.emplace (along[w], w);
        }
    }
    pcl::Indices near;
    std::vector<float> squared;
    tree.radiusSearch (static_cast<pcl::index_t> (source), radius, near, squared);
    for (const auto index : near)
      if (std::isinf (along[index]))
      {
        ++touching;
        break;
      }
  }
  return touching;
}

/** Largest distance of a vertex from the plane through three far-apart vertices, relative to
  * the mesh size. */
double
flatness (const Mesh &mesh)
{
  const auto &a = mesh.vertices.front ();
  const auto &b = mesh.vertices[mesh.vertices.size () / 3];
  const auto &c = mesh.vertices.back ();
  const Eigen::Vector3d normal = (b - a).cross (c - a).normalized ();
  double worst = 0.0;
  for (const auto &v : mesh.vertices)
    worst = std::max (worst, std::abs ((v - a).dot (normal)));
  return worst / size (mesh);
}

std::string
temporaryFolder (const std::string &name)
{
  const char *configured = std::getenv ("PCL_ISOMATCH_TEST_TMP");
  const std::filesystem::path base =
      configured ? std::filesystem::path (configured) : std::filesystem::temp_directory_path ();
  const auto folder = base / name;
  std::filesystem::remove_all (folder);
  return folder.string ();
}

class SyntheticCollection : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite ()
  {
    shapes_ = new std::vector<SyntheticShape> (collectionOf ());
  }

  static void
  TearDownTestSuite ()
  {
    delete shapes_;
    shapes_ = nullptr;
  }

  static std::vector<const SyntheticShape *>
  membersOf (const std::string &class_name)
  {
    std::vector<const SyntheticShape *> members;
    for (const auto &shape : *shapes_)
      if (shape.class_name == class_name)
        members.push_back (&shape);
    return members;
  }

  static bool
  isOpenSheet (const SyntheticShape &shape)
  {
    return shape.class_name == "sheet" || shape.class_name == "strip";
  }

  static std::vector<SyntheticShape> *shapes_;
};

std::vector<SyntheticShape> *SyntheticCollection::shapes_ = nullptr;
} // namespace

TEST_F (SyntheticCollection, HasAtLeastFiveClassesOfFourNamedMembers)
{
  std::map<std::string, int> members;
  for (const auto &shape : *shapes_)
  {
    ++members[shape.class_name];
    EXPECT_EQ (pcl::isomatch::classFromFileName (shape.name), shape.class_name);
  }
  EXPECT_GE (members.size (), 5u);
  for (const auto &[name, count] : members)
    EXPECT_EQ (count, 4) << name;
  std::set<std::string> names;
  for (const auto &shape : *shapes_)
    EXPECT_TRUE (names.insert (shape.name).second) << "duplicate " << shape.name;
}

TEST_F (SyntheticCollection, EveryMeshIsOneOrientedManifoldComponentOfTheRightTopology)
{
  for (const auto &shape : *shapes_)
  {
    SCOPED_TRACE (shape.name);
    const Mesh mesh = toMesh (shape.mesh);
    EXPECT_GE (mesh.vertices.size (), 2000u);
    EXPECT_LE (mesh.vertices.size (), 20000u);
    EXPECT_EQ (faceComponents (mesh), 1);

    const EdgeCounts edges = countEdges (mesh);
    EXPECT_EQ (edges.non_manifold, 0);
    EXPECT_EQ (edges.repeated_directed, 0); // consistent winding
    const int euler = static_cast<int> (mesh.vertices.size ()) - edges.edges + static_cast<int> (mesh.faces.size ());
    if (isOpenSheet (shape))
    {
      EXPECT_GT (edges.boundary, 0);
      EXPECT_EQ (euler, 1); // a disc
    }
    else
    {
      EXPECT_EQ (edges.boundary, 0);
      EXPECT_EQ (euler, 2);                 // a sphere: no handle where parts merged
      EXPECT_GT (signedVolume (mesh), 0.0); // normals point outwards
    }
  }
}

TEST_F (SyntheticCollection, MembersOfAClassAreDifferentDeformations)
{
  std::map<std::string, std::vector<std::pair<std::string, Eigen::Vector3d>>> moments;
  for (const auto &shape : *shapes_)
    moments[shape.class_name].emplace_back (shape.name, shapeMoments (toMesh (shape.mesh)));
  for (const auto &[name, members] : moments)
    for (std::size_t i = 0; i < members.size (); ++i)
      for (std::size_t j = i + 1; j < members.size (); ++j)
      {
        const Eigen::Vector3d &a = members[i].second, &b = members[j].second;
        const double difference = ((a - b).array () / a.array ()).abs ().maxCoeff ();
        EXPECT_GT (difference, 0.01) << members[i].first << " vs " << members[j].first;
      }
}

TEST_F (SyntheticCollection, SeparatePartsNeverTouch)
{
  // Vertices a few % of the size apart in space must be close along the surface too.
  for (const auto &shape : *shapes_)
  {
    SCOPED_TRACE (shape.name);
    const Mesh mesh = toMesh (shape.mesh);
    EXPECT_EQ (countTouchingPlaces (mesh, 0.025 * size (mesh), 3.0, 7), 0);
  }
}

TEST_F (SyntheticCollection, SheetAndStripBendingKeepsEveryEdgeLengthUpToTheScale)
{
  for (const std::string name : {"sheet", "strip"})
  {
    const auto members = membersOf (name);
    ASSERT_EQ (members.size (), 4u);
    const Mesh flat = toMesh (members[0]->mesh);
    EXPECT_LT (flatness (flat), 1e-6) << name << " member 0 should be flat";
    const double flat_area = name == "sheet" ? 1.414 * 1.0 : 4.8 * 0.4;
    std::vector<double> scales;
    for (const auto *member : members)
    {
      SCOPED_TRACE (member->name);
      const Mesh bent = toMesh (member->mesh);
      ASSERT_EQ (bent.faces, flat.faces);
      scales.push_back (std::sqrt (area (bent) / flat_area));
      EXPECT_GE (scales.back (), 0.5 * (1.0 - 1e-6));
      EXPECT_LE (scales.back (), 2.0 * (1.0 + 1e-6));
      if (member != members[0])
      {
        EXPECT_GT (flatness (bent), 0.05);
      }

      double worst = 0.0;
      const double ratio = scales.back () / scales.front ();
      for (const auto &f : flat.faces)
        for (int k = 0; k < 3; ++k)
        {
          const int a = f[k], b = f[(k + 1) % 3];
          const double before = (flat.vertices[a] - flat.vertices[b]).norm ();
          const double after = (bent.vertices[a] - bent.vertices[b]).norm ();
          worst = std::max (worst, std::abs (after / (ratio * before) - 1.0));
        }
      // Exact up to the float coordinates (~1e-5 here); a smoothly rolled grid, whose edges
      // become chords, would be off by up to 1e-4.
      EXPECT_LT (worst, 5e-5);
    }
    EXPECT_GT (*std::max_element (scales.begin (), scales.end ()) / *std::min_element (scales.begin (), scales.end ()),
               1.01)
        << "members should be scaled differently";
  }
}

TEST_F (SyntheticCollection, BentTubesKeepTheCapsuleVolumeAndArea)
{
  // Pappus: bending a tube along an arc keeps its area and volume, so the scale-free
  // volume / area^1.5 of every member is that of the straight capsule.
  const double r = 0.14, length = 3.2;
  const double capsule_area = 2.0 * pi * r * length + 4.0 * pi * r * r;
  const double capsule_volume = pi * r * r * length + 4.0 / 3.0 * pi * r * r * r;
  const double expected = capsule_volume / std::pow (capsule_area, 1.5);
  for (const auto *member : membersOf ("tube"))
  {
    const Mesh mesh = toMesh (member->mesh);
    EXPECT_NEAR (signedVolume (mesh) / std::pow (area (mesh), 1.5), expected, 0.03 * expected) << member->name;
  }
}

TEST (SyntheticShapes, SameSeedSameCollectionOtherSeedOther)
{
  SyntheticCollectionOptions options;
  options.members_per_class = 2;
  const auto first = collectionOf (options);
  const auto again = collectionOf (options);
  options.seed = 7;
  const auto other = collectionOf (options);
  ASSERT_EQ (first.size (), again.size ());
  ASSERT_EQ (first.size (), other.size ());
  for (std::size_t i = 0; i < first.size (); ++i)
  {
    EXPECT_EQ (first[i].name, again[i].name);
    EXPECT_EQ (first[i].mesh.cloud.data, again[i].mesh.cloud.data) << first[i].name;
    EXPECT_EQ (first[i].mesh.polygons.size (), again[i].mesh.polygons.size ());
    EXPECT_NE (first[i].mesh.cloud.data, other[i].mesh.cloud.data) << first[i].name;
  }
}

TEST (SyntheticShapes, ResolutionMultipliesTheDensity)
{
  SyntheticCollectionOptions options;
  options.members_per_class = 1;
  const auto coarse = collectionOf (options);
  options.resolution = 2;
  const auto fine = collectionOf (options);
  ASSERT_EQ (coarse.size (), fine.size ());
  for (std::size_t i = 0; i < coarse.size (); ++i)
  {
    const double ratio = static_cast<double> (fine[i].mesh.cloud.width) / coarse[i].mesh.cloud.width;
    EXPECT_GT (ratio, 3.0) << coarse[i].name;
    EXPECT_LT (ratio, 5.0) << coarse[i].name;
  }
}

TEST (SyntheticShapes, RejectsOptionsBelowOne)
{
  SyntheticCollectionOptions options;
  std::vector<SyntheticShape> shapes;
  std::string error;
  options.members_per_class = 0;
  EXPECT_FALSE (makeSyntheticCollection (options, shapes, error));
  EXPECT_NE (error.find ("members per class (0)"), std::string::npos) << error;
  options.members_per_class = 1;
  options.resolution = 0;
  EXPECT_FALSE (makeSyntheticCollection (options, shapes, error));
  EXPECT_NE (error.find ("resolution (0)"), std::string::npos) << error;
  EXPECT_TRUE (shapes.empty ());
}

TEST (SyntheticShapes, WrittenFilesReadBackIdentically)
{
  SyntheticCollectionOptions options;
  options.members_per_class = 1;
  const auto shapes = collectionOf (options);
  const std::string folder = temporaryFolder ("synthetic_round_trip") + "/nested";
  std::string error;
  ASSERT_TRUE (writeSyntheticCollection (shapes, folder, error)) << error;
  for (const auto &shape : shapes)
  {
    SCOPED_TRACE (shape.name);
    pcl::PolygonMesh loaded;
    ASSERT_EQ (pcl::io::loadPLYFile (folder + "/" + shape.name + ".ply", loaded), 0);
    const Mesh written = toMesh (shape.mesh);
    const Mesh read = toMesh (loaded);
    EXPECT_EQ (read.faces, written.faces);
    EXPECT_EQ (read.vertices, written.vertices); // binary float: bit-exact
  }
  std::size_t files = 0;
  for (const auto &entry : std::filesystem::directory_iterator (folder))
    files += entry.path ().extension () == ".ply";
  EXPECT_EQ (files, shapes.size ()); // no temporary left behind
}

TEST (SyntheticShapes, WritingIntoAFileFailsWithOneLine)
{
  const std::string folder = temporaryFolder ("synthetic_not_a_folder");
  std::filesystem::create_directories (folder);
  const std::string file = folder + "/plain_file";
  std::ofstream (file) << "x";
  SyntheticCollectionOptions options;
  options.members_per_class = 1;
  std::string error;
  EXPECT_FALSE (writeSyntheticCollection (collectionOf (options), file, error));
  EXPECT_NE (error.find (file), std::string::npos) << error;
  EXPECT_EQ (error.find ('\n'), std::string::npos);
}
