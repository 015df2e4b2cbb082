#include "laplacian_test_surfaces.h"
#include "sampled_meshes.h"

#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>
#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <gtest/gtest.h>

using namespace pcl::isomatch;
using sampled_meshes::sample;
using sampled_meshes::SampledMesh;
using sampled_meshes::signatureOf;
using sampled_meshes::threeSheets;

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
  std::vector<ShapeDescriptor> descriptors (meshes.size ());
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
  const std::vector<pcl::PolygonMesh> meshes = {rolledSheet (2.0, 1.0, 0.0), rolledSheet (2.0, 1.0, 2.1),
                                                rolledSheet (2.0, 1.0, 4.2),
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
  const std::vector<ShapeDescriptor> foreign (2, {RowMajorMatrixXf::Ones (1, 50), {}});
  EXPECT_FALSE (spectral->dissimilarityMatrix (foreign, 1, matrix, error));
  EXPECT_NE (error.find ("delete the cache folder"), std::string::npos) << error;
}

// The apps and the library share this code path, and the retrieval method's descriptor is the
// same signature packed: the same surface gives the same values either way.
TEST (SpectralSignature, EqualsTheRetrievalMethodsDescriptorForTheSameSettings)
{
  const SampledMesh sampled = sample (rolledSheet (2.0, 1.0, 2.1));
  const SignatureOptions options;
  std::string error;
  const auto method = makeRetrievalMethod ("spectral", options, error);
  ASSERT_TRUE (method) << error;
  ShapeDescriptor described;
  ASSERT_TRUE (method->describe ({sampled.points, sampled.area, nullptr, sampled.mesh, nullptr}, described, error))
      << error;
  const RowMajorMatrixXf &descriptor = described.rows;
  const RowMajorMatrixXf library = packSpectralSignature (signatureOf (sampled, options.spectral));
  ASSERT_EQ (descriptor.rows (), library.rows ());
  ASSERT_EQ (descriptor.cols (), library.cols ());
  EXPECT_EQ (descriptor, library);
}

TEST (SpectralSignature, MatchingEqualsTheDissimilarityMatrixAndTheRetrievalMethod)
{
  const std::vector<SampledMesh> sheets = threeSheets ();
  std::vector<SpectralSignature> signatures;
  std::vector<ShapeDescriptor> descriptors;
  for (const auto &sheet : sheets)
  {
    signatures.push_back (signatureOf (sheet));
    descriptors.push_back ({packSpectralSignature (signatures.back ()), {}});
  }
  std::string error;
  for (const std::string name : {"spectral", "spectral_size"})
  {
    const SpectralMatchingWeights weights =
        name == "spectral" ? SpectralMatchingWeights () : sizeKeptSpectralWeights ();
    Eigen::MatrixXd matrix, from_method;
    ASSERT_TRUE (computeSpectralDissimilarityMatrix (signatures, weights, 2, matrix, error)) << error;
    const auto method = makeRetrievalMethod (name, SignatureOptions (), error);
    ASSERT_TRUE (method && method->dissimilarityMatrix (descriptors, 1, from_method, error)) << error;
    EXPECT_EQ (matrix, from_method) << name;
    for (std::size_t i = 0; i < signatures.size (); ++i)
      for (std::size_t j = 0; j < signatures.size (); ++j)
      {
        SpectralMatch match;
        ASSERT_TRUE (matchSpectralSignatures (signatures[i], signatures[j], weights, match, error)) << error;
        EXPECT_EQ (match.dissimilarity, i == j ? 0.0 : matrix (i, j)) << name << " " << i << ", " << j;
        EXPECT_DOUBLE_EQ (match.dissimilarity, match.rows.dissimilarity + weights.spectrum * match.spectrum_distance +
                                                   weights.size * match.size_difference);
      }
    // The rolled sheet is nearer its flat sheet than the square of the same area is.
    EXPECT_LT (matrix (0, 1), matrix (0, 2)) << name;
  }
}
