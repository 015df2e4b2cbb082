#include <pcl_isomatch/surfel_sampling.h>

#include <pcl/console/print.h>
#include <pcl/conversions.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
using pcl::isomatch::SurfelSampling;
using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Corners = std::array<Eigen::Vector3f, 3>;

pcl::PolygonMesh::Ptr
makeMesh (const std::vector<Eigen::Vector3f> &positions, const std::vector<std::vector<int>> &faces)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (const auto &p : positions)
    vertices.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
  pcl::PolygonMesh::Ptr mesh (new pcl::PolygonMesh);
  pcl::toPCLPointCloud2 (vertices, mesh->cloud);
  for (const auto &f : faces)
  {
    pcl::Vertices face;
    face.vertices.assign (f.begin (), f.end ());
    mesh->polygons.push_back (face);
  }
  return mesh;
}

Cloud
sample (const pcl::PolygonMesh::Ptr &mesh, std::size_t samples, unsigned seed = 0)
{
  SurfelSampling sampling;
  sampling.setInputMesh (mesh);
  sampling.setNumberOfSamples (samples);
  sampling.setSeed (seed);
  Cloud cloud;
  EXPECT_TRUE (sampling.compute (cloud));
  return cloud;
}

// Barycentric coordinates of p in the plane of triangle t, and its distance from that plane.
Eigen::Vector3d
barycentric (const Corners &t, const Eigen::Vector3f &p, double &plane_distance)
{
  const Eigen::Vector3d a = t[0].cast<double> (), b = t[1].cast<double> (), c = t[2].cast<double> ();
  const Eigen::Vector3d q = p.cast<double> ();
  const Eigen::Vector3d n = (b - a).cross (c - a);
  plane_distance = std::abs (n.normalized ().dot (q - a));
  const double area = n.squaredNorm ();
  const double u = (c - b).cross (q - b).dot (n) / area;
  const double v = (a - c).cross (q - c).dot (n) / area;
  return Eigen::Vector3d (u, v, 1 - u - v);
}

// Wilson–Hilferty approximation of the chi-square quantile at standard normal score z. With z = 5
// a correct sampler exceeds it with probability about 3e-7.
double
chiSquareBound (int degrees_of_freedom, double z = 5)
{
  const double k = degrees_of_freedom;
  const double h = 2.0 / (9.0 * k);
  return k * std::pow (1.0 - h + z * std::sqrt (h), 3);
}

double
chiSquare (const std::vector<double> &observed, const std::vector<double> &expected)
{
  double statistic = 0;
  for (std::size_t i = 0; i < observed.size (); ++i)
    statistic += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
  return statistic;
}

// A closed tetrahedron wound counter-clockwise seen from outside: three faces of area 1/2 and
// one of area sqrt(3)/2.
const std::vector<Eigen::Vector3f> kTetrahedron = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::vector<int>> kTetrahedronFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

TEST (SurfelSampling, PointsLieOnTrianglesWithTheirWoundUnitNormals)
{
  const auto mesh = makeMesh (kTetrahedron, kTetrahedronFaces);
  const Cloud cloud = sample (mesh, 20000, 7);
  ASSERT_EQ (cloud.size (), 20000u);
  EXPECT_TRUE (cloud.is_dense);
  EXPECT_EQ (cloud.width, 20000u);
  EXPECT_EQ (cloud.height, 1u);
  const Eigen::Vector3f centroid (0.25f, 0.25f, 0.25f);
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    const Eigen::Vector3f p = cloud[i].getVector3fMap ();
    const Eigen::Vector3f n = cloud[i].getNormalVector3fMap ();
    EXPECT_NEAR (n.norm (), 1.f, 1e-6f) << i;
    EXPECT_GT (n.dot (p - centroid), 0.f) << "normal points inwards at " << i;
    EXPECT_EQ (cloud[i].curvature, 0.f);
    bool on_a_face = false;
    for (const auto &f : kTetrahedronFaces)
    {
      const Corners t = {kTetrahedron[f[0]], kTetrahedron[f[1]], kTetrahedron[f[2]]};
      double distance = 0;
      const Eigen::Vector3d w = barycentric (t, p, distance);
      if (distance > 1e-6 || w.minCoeff () < -1e-6)
        continue;
      on_a_face = true;
      const Eigen::Vector3f face_normal = (t[1] - t[0]).cross (t[2] - t[0]).normalized ();
      // A point on an edge lies on two faces; it must carry the normal of one of them.
      if ((n - face_normal).norm () < 1e-6f)
        break;
      on_a_face = false;
    }
    EXPECT_TRUE (on_a_face) << "sample " << i << " is on no face with its normal";
  }
}

TEST (SurfelSampling, CountsPerTriangleAreProportionalToArea)
{
  // Separate triangles in the plane z = 0, triangle i spanning x in [3i, 3i + 2]; one has no area.
  const std::vector<double> sizes = {1.0, 0.1, 2.0, 0.5, 0.0, 1.5};
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::vector<int>> faces;
  for (std::size_t i = 0; i < sizes.size (); ++i)
  {
    const float x = 3.f * i;
    const int first = static_cast<int> (positions.size ());
    positions.push_back ({x, 0.f, 0.f});
    positions.push_back ({x + 2.f, 0.f, 0.f});
    positions.push_back ({x + 1.f, static_cast<float> (sizes[i]), 0.f});
    faces.push_back ({first, first + 1, first + 2});
  }
  const std::size_t samples = 200000;
  const Cloud cloud = sample (makeMesh (positions, faces), samples, 3);
  std::vector<double> counts (sizes.size (), 0.0);
  for (const auto &p : cloud)
    counts[static_cast<std::size_t> (std::floor (p.x / 3.f))] += 1;

  EXPECT_EQ (counts[4], 0.0) << "the zero-area triangle received samples";
  double total = 0;
  for (double s : sizes)
    total += s;
  std::vector<double> observed, expected;
  for (std::size_t i = 0; i < sizes.size (); ++i)
    if (sizes[i] > 0)
    {
      observed.push_back (counts[i]);
      expected.push_back (samples * sizes[i] / total);
    }
  const int degrees_of_freedom = static_cast<int> (observed.size ()) - 1;
  EXPECT_LT (chiSquare (observed, expected), chiSquareBound (degrees_of_freedom));
}

TEST (SurfelSampling, PointsAreUniformInsideATriangle)
{
  // The midpoint subdivision cuts a triangle into four parts of equal area; a sampler that
  // used raw barycentric numbers would crowd the corner at the first vertex.
  const Corners t = {Eigen::Vector3f (0, 0, 0), Eigen::Vector3f (4, 0, 0), Eigen::Vector3f (1, 3, 0)};
  const std::size_t samples = 100000;
  const Cloud cloud = sample (makeMesh ({t[0], t[1], t[2]}, {{0, 1, 2}}), samples, 11);
  std::vector<double> counts (4, 0.0);
  for (const auto &p : cloud)
  {
    double distance = 0;
    const Eigen::Vector3d w = barycentric (t, p.getVector3fMap (), distance);
    ASSERT_LT (distance, 1e-6);
    ASSERT_GT (w.minCoeff (), -1e-6);
    int part = 3;
    for (int corner = 0; corner < 3; ++corner)
      if (w[corner] > 0.5)
        part = corner;
    counts[part] += 1;
  }
  EXPECT_LT (chiSquare (counts, std::vector<double> (4, samples / 4.0)), chiSquareBound (3));
}

TEST (SurfelSampling, PolygonsAreSampledAsFans)
{
  // A unit square given as one quad: samples cover both halves equally.
  const auto mesh = makeMesh ({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}});
  const std::size_t samples = 40000;
  const Cloud cloud = sample (mesh, samples);
  std::vector<double> halves (2, 0.0);
  for (const auto &p : cloud)
  {
    ASSERT_GE (p.x, 0.f);
    ASSERT_LE (p.x, 1.f);
    ASSERT_GE (p.y, 0.f);
    ASSERT_LE (p.y, 1.f);
    ASSERT_EQ (p.z, 0.f);
    ASSERT_EQ (p.getNormalVector3fMap (), Eigen::Vector3f (0, 0, 1));
    halves[p.y > p.x ? 1 : 0] += 1;
  }
  EXPECT_LT (chiSquare (halves, {samples / 2.0, samples / 2.0}), chiSquareBound (1));
}

TEST (SurfelSampling, SurfaceAreaIsTheSumOfTheTriangleAreas)
{
  // A right triangle of legs 3 and 4 (area 6) and a unit square given as one quad (area 1, as a
  // fan), apart from each other; a failed compute resets the area.
  SurfelSampling sampling;
  Cloud cloud;
  sampling.setNumberOfSamples (10);
  sampling.setInputMesh (makeMesh ({{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {5, 0, 1}, {6, 0, 1}, {6, 1, 1}, {5, 1, 1}},
                                   {{0, 1, 2}, {3, 4, 5, 6}}));
  ASSERT_TRUE (sampling.compute (cloud));
  EXPECT_DOUBLE_EQ (sampling.getSurfaceArea (), 7.0);

  const auto level = pcl::console::getVerbosityLevel ();
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  sampling.setInputMesh (makeMesh ({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 1, 2}}));
  EXPECT_FALSE (sampling.compute (cloud));
  pcl::console::setVerbosityLevel (level);
  EXPECT_EQ (sampling.getSurfaceArea (), 0.0);
}

TEST (SurfelSampling, DoubleCoordinatesAreRead)
{
  pcl::PolygonMesh::Ptr mesh (new pcl::PolygonMesh);
  const char *names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
  {
    pcl::PCLPointField field;
    field.name = names[i];
    field.offset = 8 * i;
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    mesh->cloud.fields.push_back (field);
  }
  const double coordinates[9] = {0, 0, 2, 1, 0, 2, 0, 1, 2};
  mesh->cloud.width = 3;
  mesh->cloud.height = 1;
  mesh->cloud.point_step = 24;
  mesh->cloud.row_step = 72;
  mesh->cloud.data.resize (72);
  std::memcpy (mesh->cloud.data.data (), coordinates, 72);
  pcl::Vertices face;
  face.vertices = {0, 1, 2};
  mesh->polygons.push_back (face);
  for (const auto &p : sample (mesh, 100))
  {
    EXPECT_EQ (p.z, 2.f);
    EXPECT_LE (p.x + p.y, 1.f + 1e-6f);
  }
}

TEST (SurfelSampling, SameSeedSameCloudOtherSeedOtherCloud)
{
  const auto mesh = makeMesh (kTetrahedron, kTetrahedronFaces);
  const Cloud first = sample (mesh, 1000, 42), again = sample (mesh, 1000, 42);
  const Cloud other = sample (mesh, 1000, 43);
  ASSERT_EQ (first.size (), again.size ());
  ASSERT_EQ (first.size (), other.size ());
  EXPECT_EQ (std::memcmp (first.data (), again.data (), first.size () * sizeof (pcl::PointNormal)), 0);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.size (); ++i)
    differing += first[i].getVector3fMap () != other[i].getVector3fMap ();
  EXPECT_GT (differing, 990u);
}

TEST (SurfelSampling, DegenerateInputIsRefused)
{
  SurfelSampling sampling;
  Cloud cloud;
  cloud.resize (5);
  const auto level = pcl::console::getVerbosityLevel ();
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);

  EXPECT_FALSE (sampling.compute (cloud)) << "no mesh";
  EXPECT_TRUE (cloud.empty ());

  // Collinear vertices: every face has zero area.
  sampling.setInputMesh (makeMesh ({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, {{0, 1, 2}, {1, 2, 3}}));
  EXPECT_FALSE (sampling.compute (cloud)) << "zero area";
  EXPECT_TRUE (cloud.empty ());

  sampling.setInputMesh (makeMesh (kTetrahedron, {{0, 1, 4}}));
  EXPECT_FALSE (sampling.compute (cloud)) << "index out of range";

  sampling.setInputMesh (makeMesh (kTetrahedron, {{0, 1, -1}}));
  EXPECT_FALSE (sampling.compute (cloud)) << "negative index";

  sampling.setInputMesh (makeMesh (kTetrahedron, kTetrahedronFaces));
  sampling.setNumberOfSamples (0);
  EXPECT_FALSE (sampling.compute (cloud)) << "no samples asked for";
  sampling.setNumberOfSamples (10);
  EXPECT_TRUE (sampling.compute (cloud));
  EXPECT_EQ (cloud.size (), 10u);
  pcl::console::setVerbosityLevel (level);
}

TEST (SurfelSampling, Defaults)
{
  const SurfelSampling sampling;
  EXPECT_EQ (sampling.getNumberOfSamples (), 30000u);
  EXPECT_EQ (sampling.getSeed (), 0u);
  EXPECT_EQ (sampling.getClassName (), "SurfelSampling");
  EXPECT_FALSE (sampling.getInputMesh ());
  EXPECT_EQ (sampling.getSurfaceArea (), 0.0);
}
} // namespace
