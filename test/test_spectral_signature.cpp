#include "laplacian_test_surfaces.h"
#include "sampled_meshes.h"
#include "temporary_folder.h"

#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace pcl::isomatch;

using namespace sampled_meshes;

TEST (SpectralSignature, HasOneNormalisedHeatKernelRowPerReferencePointAndTheSpectrum)
{
  SpectralSignatureParameters parameters;
  parameters.reference.reference_points = 32;
  const SpectralSignature signature = signatureOf (sample (rolledSheet (2.0, 1.0, 2.1)), parameters);
  ASSERT_EQ (signature.rows.rows (), 32);
  EXPECT_EQ (signature.rows.cols (), parameters.heat_kernel_times);
  EXPECT_EQ (signature.reference_indices.size (), 32u);
  for (Eigen::Index r = 0; r < signature.rows.rows (); ++r)
    EXPECT_NEAR (signature.rows.row (r).sum (), 1.f, 1e-5f);
  ASSERT_EQ (signature.spectrum.size (), parameters.spectrum_eigenvalues);
  // Weyl's law: λₖ·A ≈ 4πk, so the scale-invariant spectrum grows about linearly.
  EXPECT_GT (signature.spectrum (19), 0.5 * 4.0 * M_PI * 20);
  EXPECT_LT (signature.spectrum (19), 2.0 * 4.0 * M_PI * 20);
  // The rolled grid is a polyhedron inscribed in the cylinder, a little smaller than 2.
  EXPECT_NEAR (signature.area, 2.0, 1e-3);
}

TEST (SpectralSignature, DefaultMatchingIgnoresScaleAndTheSizeKeptOneDoesNot)
{
  const SampledMesh sheet = sample (rolledSheet (2.0, 1.0, 2.1)), larger = sample (rolledSheet (2.0, 1.0, 2.1, 3.f)),
                    square = sample (rolledSheet (std::sqrt (2.0), std::sqrt (2.0), 0.0));
  const SpectralSignature a = signatureOf (sheet), b = signatureOf (larger), c = signatureOf (square);
  std::string error;
  SpectralMatch same, other;
  ASSERT_TRUE (matchSpectralSignatures (a, b, SpectralMatchingWeights (), same, error)) << error;
  ASSERT_TRUE (matchSpectralSignatures (a, c, SpectralMatchingWeights (), other, error)) << error;
  EXPECT_LT (same.dissimilarity, 1e-3 * other.dissimilarity);
  EXPECT_NEAR (same.size_difference, std::log (3.0), 1e-5);
  ASSERT_TRUE (matchSpectralSignatures (a, b, sizeKeptSpectralWeights (), same, error)) << error;
  ASSERT_TRUE (matchSpectralSignatures (a, c, sizeKeptSpectralWeights (), other, error)) << error;
  EXPECT_GT (same.dissimilarity, other.dissimilarity);
}

// The wave kernel rows: E energies, normalised, scale-invariant, and the rolled sheet nearer its
// flat self than the square, which its spectrum alone must not decide.
TEST (SpectralSignature, WaveKernelRowsHaveTheirEnergiesAndKeepTheSheetsApart)
{
  SpectralSignatureParameters parameters;
  parameters.reference.reference_points = 32;
  parameters.row_kind = SpectralRowKind::WAVE_KERNEL;
  parameters.wave_kernel_energies = 12;
  const std::vector<SampledMesh> sheets = threeSheets ();
  std::vector<SpectralSignature> signatures;
  for (const SampledMesh &sheet : sheets)
    signatures.push_back (signatureOf (sheet, parameters));
  const SpectralSignature &a = signatures[1];
  const SpectralSignature b = signatureOf (sample (rolledSheet (2.0, 1.0, 2.1, 3.f)), parameters);
  ASSERT_EQ (a.rows.rows (), 32);
  ASSERT_EQ (a.rows.cols (), 12);
  for (Eigen::Index r = 0; r < a.rows.rows (); ++r)
    EXPECT_NEAR (a.rows.row (r).sum (), 1.f, 1e-5f);
  EXPECT_NE (describeSpectralSignatureParameters (parameters),
             describeSpectralSignatureParameters (SpectralSignatureParameters ()));

  SpectralMatchingWeights rows_alone;
  rows_alone.spectrum = 0.0;
  std::string error;
  SpectralMatch scaled, flat, square;
  ASSERT_TRUE (matchSpectralSignatures (a, b, rows_alone, scaled, error)) << error;
  ASSERT_TRUE (matchSpectralSignatures (signatures[0], a, rows_alone, flat, error)) << error;
  ASSERT_TRUE (matchSpectralSignatures (a, signatures[2], rows_alone, square, error)) << error;
  EXPECT_LT (scaled.dissimilarity, 1e-3 * square.dissimilarity);
  EXPECT_LT (flat.dissimilarity, square.dissimilarity);
}

TEST (SpectralSignature, FilesRoundTripExactlyAndOtherFilesAreRefusedWithOneLine)
{
  const auto folder = test::temporaryFolder ("spectral_signature");
  const SpectralSignature signature = signatureOf (sample (rolledSheet (2.0, 1.0, 2.1)));
  const std::string path = (folder / "sheet.pcd").string ();
  std::string error;
  ASSERT_TRUE (saveSpectralSignature (path, signature, error)) << error;
  SpectralSignature loaded;
  ASSERT_TRUE (loadSpectralSignature (path, loaded, error)) << error;
  EXPECT_EQ (loaded.rows, signature.rows);
  EXPECT_EQ (loaded.spectrum, signature.spectrum);
  EXPECT_EQ (loaded.area, signature.area);
  SpectralMatch match;
  ASSERT_TRUE (matchSpectralSignatures (signature, loaded, SpectralMatchingWeights (), match, error)) << error;
  EXPECT_EQ (match.dissimilarity, 0.0);

  // A GDM signature is told apart from a spectral one both ways.
  const std::string gdm = (folder / "gdm.pcd").string ();
  ASSERT_TRUE (saveSignature (gdm, RowMajorMatrixXf::Constant (4, 16, 1.f / 16), error)) << error;
  EXPECT_FALSE (loadSpectralSignature (gdm, loaded, error));
  EXPECT_NE (error.find ("is a GDM histogram signature, not a spectral one"), std::string::npos) << error;
  RowMajorMatrixXf rows;
  EXPECT_FALSE (loadSignature (path, rows, error));

  // A truncated file, and one whose trailer row was cut off by hand.
  const std::string cut = (folder / "cut.pcd").string ();
  std::filesystem::copy_file (path, cut);
  std::filesystem::resize_file (cut, std::filesystem::file_size (path) / 2);
  EXPECT_FALSE (loadSpectralSignature (cut, loaded, error));
  EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
  SpectralSignature broken;
  EXPECT_FALSE (unpackSpectralSignature (signature.rows, broken, error));
  EXPECT_EQ (error, "not a spectral signature of this version's layout");
}

TEST (SpectralSignature, SignaturesOfDifferentSettingsAreNotMatched)
{
  const SampledMesh sheet = sample (rolledSheet (2.0, 1.0, 2.1));
  SpectralSignatureParameters fewer;
  fewer.reference.reference_points = 16;
  SpectralSignatureParameters shorter;
  shorter.spectrum_eigenvalues = 10;
  const SpectralSignature a = signatureOf (sheet), b = signatureOf (sheet, fewer), c = signatureOf (sheet, shorter);
  std::string error;
  SpectralMatch match;
  EXPECT_FALSE (matchSpectralSignatures (a, b, SpectralMatchingWeights (), match, error));
  EXPECT_FALSE (error.empty ());
  EXPECT_FALSE (matchSpectralSignatures (a, c, SpectralMatchingWeights (), match, error));
  EXPECT_EQ (error, "spectral signatures with 20 and 10 eigenvalues (or no area) cannot be compared; compute both "
                    "with the same settings");
}
