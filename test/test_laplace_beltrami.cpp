#include "laplacian_test_surfaces.h"

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/mesh_laplacian.h>
#include <pcl_isomatch/point_cloud_laplacian.h>
#include <pcl_isomatch/spectral_descriptors.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>

using namespace pcl::isomatch;
using namespace laplacian_test;

namespace
{
LaplacianEigenpairs
eigenpairsOf (const LaplaceBeltramiOperator &laplacian, int count)
{
  LaplacianEigenpairs eigenpairs;
  std::string error;
  EXPECT_TRUE (computeLaplacianEigenpairs (laplacian, count, eigenpairs, error)) << error;
  return eigenpairs;
}

LaplacianEigenpairs
meshEigenpairs (const pcl::PolygonMesh &mesh, int count)
{
  LaplaceBeltramiOperator laplacian;
  std::string error;
  EXPECT_TRUE (buildMeshLaplacian (mesh, laplacian, error)) << error;
  return eigenpairsOf (laplacian, count);
}

LaplacianEigenpairs
cloudEigenpairs (const pcl::PointCloud<pcl::PointNormal> &cloud, int count)
{
  LaplaceBeltramiOperator laplacian;
  std::string error;
  EXPECT_TRUE (buildPointCloudLaplacian (cloud, kDefaultLaplacianNeighbours, laplacian, error)) << error;
  return eigenpairsOf (laplacian, count);
}

// The largest error of the non-zero eigenvalues relative to the closed form.
double
largestRelativeError (const LaplacianEigenpairs &eigenpairs, const std::vector<double> &expected)
{
  EXPECT_EQ (eigenpairs.values.size (), static_cast<Eigen::Index> (expected.size ()));
  EXPECT_NEAR (eigenpairs.values (0), 0.0, 1e-8 * expected.back ());
  double largest = 0.0;
  for (std::size_t k = 1; k < expected.size (); ++k)
    largest =
        std::max (largest, std::abs (eigenpairs.values (static_cast<Eigen::Index> (k)) - expected[k]) / expected[k]);
  return largest;
}

pcl::PolygonMesh
transformed (const pcl::PolygonMesh &mesh, const Eigen::Affine3f &motion)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  for (auto &v : vertices)
    v.getVector3fMap () = motion * v.getVector3fMap ();
  pcl::PolygonMesh result = mesh;
  pcl::toPCLPointCloud2 (vertices, result.cloud);
  return result;
}

std::size_t
vertexCount (const pcl::PolygonMesh &mesh)
{
  return static_cast<std::size_t> (mesh.cloud.width) * mesh.cloud.height;
}

// The mesh with one more vertex at \a position, returning its index.
int
addVertex (pcl::PolygonMesh &mesh, const Eigen::Vector3f &position)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  vertices.push_back (pcl::PointXYZ (position.x (), position.y (), position.z ()));
  pcl::toPCLPointCloud2 (vertices, mesh.cloud);
  return static_cast<int> (vertices.size ()) - 1;
}
} // namespace

TEST (LaplaceBeltrami, MeshSphereEigenvaluesApproachLTimesLPlusOneAsTheMeshIsRefined)
{
  const std::vector<double> expected = sphereSpectrum (25); // l = 0 … 4
  const double coarse = largestRelativeError (meshEigenpairs (icosphere (3), 25), expected);
  const double fine = largestRelativeError (meshEigenpairs (icosphere (4), 25), expected);
  EXPECT_LT (fine, 0.01);
  EXPECT_LT (fine, coarse / 3.0); // second order: a quarter for half the edge length
}

TEST (LaplaceBeltrami, MeshRectangleEigenvaluesApproachTheNeumannSpectrumAsTheGridIsRefined)
{
  const std::vector<double> expected = rectangleSpectrum (2.0, 1.0, 20);
  const double coarse = largestRelativeError (meshEigenpairs (rectangleGrid (2.0, 1.0, 20, 10), 20), expected);
  const double fine = largestRelativeError (meshEigenpairs (rectangleGrid (2.0, 1.0, 40, 20), 20), expected);
  EXPECT_LT (fine, 0.02);
  EXPECT_LT (fine, coarse / 3.0);
}

TEST (LaplaceBeltrami, CloudSphereEigenvaluesApproachLTimesLPlusOneAsTheSamplingGetsDenser)
{
  const std::vector<double> expected = sphereSpectrum (25);
  const double coarse = largestRelativeError (cloudEigenpairs (fibonacciSphere (1000), 25), expected);
  const double fine = largestRelativeError (cloudEigenpairs (fibonacciSphere (4000), 25), expected);
  EXPECT_LT (fine, 0.02);
  EXPECT_LT (fine, coarse);
}

TEST (LaplaceBeltrami, CloudRectangleEigenvaluesApproachTheNeumannSpectrumAsTheSamplingGetsDenser)
{
  const std::vector<double> expected = rectangleSpectrum (2.0, 1.0, 20);
  const double coarse = largestRelativeError (cloudEigenpairs (jitteredRectangle (2.0, 1.0, 30, 15, 1), 20), expected);
  const double fine = largestRelativeError (cloudEigenpairs (jitteredRectangle (2.0, 1.0, 60, 30, 1), 20), expected);
  EXPECT_LT (fine, 0.03);
  EXPECT_LT (fine, coarse);
}

TEST (LaplaceBeltrami, MeshAndCloudOfTheSameSphereAgreeOnTheFirstTwentyEigenvalues)
{
  const pcl::PolygonMesh mesh = icosphere (4);
  pcl::PointCloud<pcl::PointNormal> cloud;
  pcl::fromPCLPointCloud2 (mesh.cloud, cloud);
  for (auto &p : cloud)
    p.getNormalVector3fMap () = p.getVector3fMap ().normalized ();
  const LaplacianEigenpairs from_mesh = meshEigenpairs (mesh, 21), from_cloud = cloudEigenpairs (cloud, 21);
  for (Eigen::Index k = 1; k < 21; ++k)
    EXPECT_NEAR (from_cloud.values (k), from_mesh.values (k), 0.01 * from_mesh.values (k)) << "eigenvalue " << k;
}

TEST (LaplaceBeltrami, RigidMotionAndVertexOrderLeaveTheSpectrumUnchanged)
{
  const pcl::PolygonMesh mesh = icosphere (3);
  const Eigen::VectorXd reference = meshEigenpairs (mesh, 21).values;

  const Eigen::Affine3f motion =
      Eigen::Translation3f (3.f, -1.f, 7.f) * Eigen::AngleAxisf (0.7f, Eigen::Vector3f (1.f, 2.f, 3.f).normalized ());
  const Eigen::VectorXd moved = meshEigenpairs (transformed (mesh, motion), 21).values;

  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  std::vector<int> order (vertices.size ());
  std::iota (order.begin (), order.end (), 0);
  std::reverse (order.begin (), order.end ());
  std::rotate (order.begin (), order.begin () + 17, order.end ());
  std::vector<int> position_of (order.size ());
  pcl::PointCloud<pcl::PointXYZ> shuffled;
  for (std::size_t i = 0; i < order.size (); ++i)
  {
    shuffled.push_back (vertices[order[i]]);
    position_of[order[i]] = static_cast<int> (i);
  }
  pcl::PolygonMesh reordered = mesh;
  pcl::toPCLPointCloud2 (shuffled, reordered.cloud);
  for (auto &polygon : reordered.polygons)
    for (auto &corner : polygon.vertices)
      corner = position_of[corner];
  const Eigen::VectorXd renumbered = meshEigenpairs (reordered, 21).values;
  for (Eigen::Index k = 1; k < 21; ++k)
  {
    // Float vertex coordinates move by rounding under the motion.
    EXPECT_NEAR (moved (k), reference (k), 1e-5 * reference (k));
    EXPECT_NEAR (renumbered (k), reference (k), 1e-9 * reference (k));
  }
}

TEST (LaplaceBeltrami, ScalingDividesEigenvaluesBySquaredFactorAndLeavesScaleInvariantShapeDNA)
{
  const pcl::PolygonMesh mesh = icosphere (3);
  const double s = 3.5;
  const LaplacianEigenpairs reference = meshEigenpairs (mesh, 31);
  const LaplacianEigenpairs scaled =
      meshEigenpairs (transformed (mesh, Eigen::Affine3f (Eigen::Scaling (float (s)))), 31);
  const Eigen::VectorXd raw = shapeDNA (reference, 30, false), raw_scaled = shapeDNA (scaled, 30, false);
  const Eigen::VectorXd invariant = shapeDNA (reference, 30, true), invariant_scaled = shapeDNA (scaled, 30, true);
  ASSERT_EQ (raw.size (), 30);
  for (Eigen::Index k = 0; k < 30; ++k)
  {
    EXPECT_NEAR (raw_scaled (k), raw (k) / (s * s), 1e-6 * raw (k));
    EXPECT_NEAR (invariant_scaled (k), invariant (k), 1e-6 * invariant (k));
  }
  EXPECT_NEAR (scaled.area, reference.area * s * s, 1e-6 * scaled.area);
}

TEST (LaplaceBeltrami, DegenerateTrianglesAndNonManifoldEdgesGiveFiniteSpectraNearTheCleanOnes)
{
  pcl::PolygonMesh mesh = icosphere (3);
  const Eigen::VectorXd clean = meshEigenpairs (mesh, 11).values;
  // Zero-area triangles: a repeated corner, and three collinear corners.
  mesh.polygons.push_back (mesh.polygons[0]);
  mesh.polygons.back ().vertices[2] = mesh.polygons.back ().vertices[1];
  const int a = addVertex (mesh, {2.f, 0.f, 0.f}), b = addVertex (mesh, {3.f, 0.f, 0.f}),
            c = addVertex (mesh, {4.f, 0.f, 0.f});
  pcl::Vertices collinear;
  collinear.vertices = {static_cast<pcl::index_t> (a), static_cast<pcl::index_t> (b), static_cast<pcl::index_t> (c)};
  mesh.polygons.push_back (collinear);
  // A small fin: a third triangle on an edge of the sphere, whose tip is a new vertex just
  // outside the edge's midpoint.
  const auto edge = mesh.polygons[5].vertices;
  pcl::PointCloud<pcl::PointXYZ> corners;
  pcl::fromPCLPointCloud2 (mesh.cloud, corners);
  const Eigen::Vector3f midpoint = 0.5f * (corners[edge[0]].getVector3fMap () + corners[edge[1]].getVector3fMap ());
  const float length = (corners[edge[0]].getVector3fMap () - corners[edge[1]].getVector3fMap ()).norm ();
  const int tip = addVertex (mesh, midpoint * (1.f + 0.1f * length));
  pcl::Vertices fin;
  fin.vertices = {edge[0], edge[1], static_cast<pcl::index_t> (tip)};
  mesh.polygons.push_back (fin);

  LaplaceBeltramiOperator laplacian;
  std::string error;
  ASSERT_TRUE (buildMeshLaplacian (mesh, laplacian, error)) << error;
  EXPECT_EQ (laplacian.dropped_vertices, 3u); // the collinear corners
  const Eigen::VectorXd repaired = eigenpairsOf (laplacian, 11).values;
  ASSERT_TRUE (repaired.allFinite ());
  for (Eigen::Index k = 1; k < 11; ++k)
    EXPECT_NEAR (repaired (k), clean (k), 0.01 * clean (k));
}

TEST (LaplaceBeltrami, IsolatedVerticesAndSmallerPartsAreLeftOutAndCounted)
{
  pcl::PolygonMesh mesh = icosphere (3);
  const std::size_t sphere_vertices = vertexCount (mesh);
  const Eigen::VectorXd alone = meshEigenpairs (mesh, 11).values;
  addVertex (mesh, {5.f, 5.f, 5.f});
  // A second, smaller sphere beside the first.
  const pcl::PolygonMesh small =
      transformed (icosphere (2), Eigen::Affine3f (Eigen::Translation3f (4.f, 0.f, 0.f) * Eigen::Scaling (0.5f)));
  pcl::PointCloud<pcl::PointXYZ> small_vertices;
  pcl::fromPCLPointCloud2 (small.cloud, small_vertices);
  const int offset = static_cast<int> (vertexCount (mesh));
  for (const auto &v : small_vertices)
    addVertex (mesh, v.getVector3fMap ());
  for (auto polygon : small.polygons)
  {
    for (auto &corner : polygon.vertices)
      corner += offset;
    mesh.polygons.push_back (polygon);
  }
  LaplaceBeltramiOperator laplacian;
  std::string error;
  ASSERT_TRUE (buildMeshLaplacian (mesh, laplacian, error)) << error;
  EXPECT_EQ (laplacian.components, 2u);
  EXPECT_EQ (laplacian.vertices.size (), sphere_vertices);
  EXPECT_EQ (laplacian.dropped_vertices, 1u + small_vertices.size ());
  const Eigen::VectorXd values = eigenpairsOf (laplacian, 11).values;
  for (Eigen::Index k = 0; k < 11; ++k)
    EXPECT_NEAR (values (k), alone (k), 1e-9 * std::max (1.0, alone (k)));
}

TEST (LaplaceBeltrami, BadInputIsRefusedWithOneLine)
{
  LaplaceBeltramiOperator laplacian;
  LaplacianEigenpairs eigenpairs;
  std::string error;
  pcl::PolygonMesh mesh = icosphere (1);
  mesh.polygons[0].vertices[1] = 100000;
  EXPECT_FALSE (buildMeshLaplacian (mesh, laplacian, error));
  EXPECT_NE (error.find ("100000"), std::string::npos) << error;

  mesh = icosphere (1);
  mesh.polygons[0].vertices.resize (2);
  EXPECT_FALSE (buildMeshLaplacian (mesh, laplacian, error));

  const pcl::PointCloud<pcl::PointNormal> few = fibonacciSphere (20);
  EXPECT_FALSE (buildPointCloudLaplacian (few, kDefaultLaplacianNeighbours, laplacian, error));
  EXPECT_NE (error.find ("20 points"), std::string::npos) << error;
  EXPECT_FALSE (buildPointCloudLaplacian (fibonacciSphere (200), 2, laplacian, error));

  // A cloud of fewer points than the eigenpairs asked for.
  ASSERT_TRUE (buildPointCloudLaplacian (fibonacciSphere (40), 10, laplacian, error)) << error;
  EXPECT_FALSE (computeLaplacianEigenpairs (laplacian, 60, eigenpairs, error));
  EXPECT_NE (error.find ("60 eigenpairs"), std::string::npos) << error;

  // Points on a line have no local triangle.
  pcl::PointCloud<pcl::PointNormal> line;
  for (int i = 0; i < 100; ++i)
  {
    pcl::PointNormal p;
    p.x = static_cast<float> (i);
    p.y = p.z = 0.f;
    p.normal_x = p.normal_y = 0.f;
    p.normal_z = 1.f;
    line.push_back (p);
  }
  EXPECT_FALSE (buildPointCloudLaplacian (line, 10, laplacian, error));
}

TEST (LaplaceBeltrami, CoincidentAndNonFinitePointsOfACloudAreLeftOut)
{
  pcl::PointCloud<pcl::PointNormal> cloud = fibonacciSphere (2000);
  const Eigen::VectorXd clean = cloudEigenpairs (cloud, 11).values;
  for (int i = 0; i < 50; ++i)
    cloud.push_back (cloud[static_cast<std::size_t> (i * 37)]);
  pcl::PointNormal bad = cloud[0];
  bad.x = std::numeric_limits<float>::quiet_NaN ();
  cloud.push_back (bad);
  LaplaceBeltramiOperator laplacian;
  std::string error;
  ASSERT_TRUE (buildPointCloudLaplacian (cloud, kDefaultLaplacianNeighbours, laplacian, error)) << error;
  EXPECT_EQ (laplacian.vertices.size (), 2000u);
  const Eigen::VectorXd values = eigenpairsOf (laplacian, 11).values;
  for (Eigen::Index k = 1; k < 11; ++k)
    EXPECT_NEAR (values (k), clean (k), 1e-9 * clean (k));
}

// The solver slices the spectrum of larger operators: on a square grid of 1,089 vertices, whose
// near x ↔ y symmetry makes many eigenvalues nearly double, it finds every one a dense solver finds (Eigen's,
// the oracle), each copy included, and M-orthonormal eigenfunctions.
TEST (LaplaceBeltrami, SlicedSolveFindsEveryEigenvalueADenseSolverFinds)
{
  LaplaceBeltramiOperator laplacian;
  std::string error;
  ASSERT_TRUE (buildMeshLaplacian (rectangleGrid (1.0, 1.0, 32, 32), laplacian, error)) << error;
  ASSERT_GE (laplacian.stiffness.rows (), 1000);
  constexpr int count = 40;
  const LaplacianEigenpairs eigenpairs = eigenpairsOf (laplacian, count);
  const Eigen::MatrixXd stiffness (laplacian.stiffness);
  const Eigen::VectorXd inverse_root_mass = laplacian.mass.cwiseSqrt ().cwiseInverse ();
  const Eigen::MatrixXd standard = inverse_root_mass.asDiagonal () * stiffness * inverse_root_mass.asDiagonal ();
  const Eigen::VectorXd dense =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> (standard, Eigen::EigenvaluesOnly).eigenvalues ().head (count);
  int doubles = 0;
  for (int k = 0; k < count; ++k)
  {
    EXPECT_NEAR (eigenpairs.values (k), dense (k), 1e-8 * std::max (1.0, dense (k))) << k;
    doubles += k > 0 && std::abs (dense (k) - dense (k - 1)) < 1e-3 * dense (k) ? 1 : 0;
  }
  EXPECT_GE (doubles, 8); // pairs closer than 0.1 %: the case this test is about
  const Eigen::MatrixXd gram = eigenpairs.vectors.transpose () * laplacian.mass.asDiagonal () * eigenpairs.vectors;
  EXPECT_LT ((gram - Eigen::MatrixXd::Identity (count, count)).cwiseAbs ().maxCoeff (), 1e-8);
}
