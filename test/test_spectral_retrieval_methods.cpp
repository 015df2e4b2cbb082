#include "laplacian_test_surfaces.h"

#include <pcl_isomatch/retrieval_methods.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <gtest/gtest.h>

using namespace pcl::isomatch;

namespace
{
using laplacian_test::rolledSheet;

// The mesh's surfels and, unless \a as_cloud, the mesh itself; as a cloud the methods build the
// Laplacian on the points, thinned when there are more than they use.
ShapeSurface
surfaceOf (const pcl::PolygonMesh &mesh, bool as_cloud = false, std::size_t samples = 4000)
{
  SurfelSampling sampling;
  sampling.setInputMesh (std::make_shared<pcl::PolygonMesh> (mesh));
  sampling.setNumberOfSamples (samples);
  pcl::PointCloud<pcl::PointNormal>::Ptr points (new pcl::PointCloud<pcl::PointNormal>);
  EXPECT_TRUE (sampling.compute (*points));
  if (as_cloud)
    return {points, 0.0, nullptr, nullptr, nullptr};
  return {points, sampling.getSurfaceArea (), nullptr, std::make_shared<pcl::PolygonMesh> (mesh), nullptr};
}

Eigen::MatrixXd
dissimilarities (const std::string &name, const std::vector<pcl::PolygonMesh> &meshes, bool as_cloud = false,
                 std::size_t samples = 4000)
{
  std::string error;
  const RetrievalMethod::Ptr method = makeRetrievalMethod (name, SignatureOptions (), error);
  EXPECT_TRUE (method) << error;
  std::vector<RowMajorMatrixXf> descriptors (meshes.size ());
  for (std::size_t i = 0; i < meshes.size (); ++i)
    EXPECT_TRUE (method->describe (surfaceOf (meshes[i], as_cloud, samples), descriptors[i], error)) << error;
  Eigen::MatrixXd matrix;
  EXPECT_TRUE (method->dissimilarityMatrix (descriptors, 1, matrix, error)) << error;
  return matrix;
}
} // namespace

// Sheets 2 × 1 flat, rolled by 120° and by 240° (one class), and a 1.41 × 1.41 square (another).
TEST (SpectralRetrievalMethods, RolledSheetsStayCloserToTheirFlatSheetThanASquareOfTheSameArea)
{
  const std::vector<pcl::PolygonMesh> meshes = {rolledSheet (2.0, 1.0, 0.0), rolledSheet (2.0, 1.0, 2.1), rolledSheet (2.0, 1.0, 4.2),
                                                rolledSheet (std::sqrt (2.0), std::sqrt (2.0), 0.0)};
  for (const std::string name : {"spectral", "spectral_size", "hks", "shapedna", "shapedna_size", "shapedna20"})
  {
    const Eigen::MatrixXd d = dissimilarities (name, meshes);
    for (int rolled = 1; rolled <= 2; ++rolled)
      EXPECT_LT (d (0, rolled), 0.5 * d (0, 3)) << name << ", rolled sheet " << rolled;
  }
}

// The same as bare clouds of more points than a cloud's Laplacian takes, so they are thinned.
TEST (SpectralRetrievalMethods, ThinnedCloudsOfRolledSheetsStayCloserToTheirFlatSheetThanASquare)
{
  const std::vector<pcl::PolygonMesh> meshes = {rolledSheet (2.0, 1.0, 0.0), rolledSheet (2.0, 1.0, 2.1),
                                                rolledSheet (std::sqrt (2.0), std::sqrt (2.0), 0.0)};
  const Eigen::MatrixXd d = dissimilarities ("spectral", meshes, true, 12000);
  EXPECT_LT (d (0, 1), 0.5 * d (0, 2));
}

TEST (SpectralRetrievalMethods, ScaleInvariantMethodsIgnoreScaleAndSizeKeptOnesDoNot)
{
  const std::vector<pcl::PolygonMesh> meshes = {rolledSheet (2.0, 1.0, 2.1), rolledSheet (2.0, 1.0, 2.1, 3.f),
                                                rolledSheet (std::sqrt (2.0), std::sqrt (2.0), 0.0)};
  for (const std::string name : {"spectral", "shapedna"})
  {
    const Eigen::MatrixXd d = dissimilarities (name, meshes);
    EXPECT_LT (d (0, 1), 1e-3 * d (0, 2)) << name;
  }
  for (const std::string name : {"spectral_size", "shapedna_size"})
  {
    const Eigen::MatrixXd d = dissimilarities (name, meshes);
    EXPECT_GT (d (0, 1), d (0, 2)) << name;
  }
}

TEST (SpectralRetrievalMethods, DescriptorsOfAnotherLayoutAreRefusedWithOneLine)
{
  std::string error;
  const auto spectral = makeRetrievalMethod ("spectral", SignatureOptions (), error);
  ASSERT_TRUE (spectral);
  Eigen::MatrixXd matrix;
  const std::vector<RowMajorMatrixXf> foreign (2, RowMajorMatrixXf::Ones (1, 50));
  EXPECT_FALSE (spectral->dissimilarityMatrix (foreign, 1, matrix, error));
  EXPECT_NE (error.find ("delete the cache folder"), std::string::npos) << error;
}
