#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/signature_matching.h>

#include "temporary_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using pcl::isomatch::computeDissimilarityMatrix;
using pcl::isomatch::RowMajorMatrixXf;

namespace
{
/** Histograms of counts like the pipeline's: count / (N − 1) in each of B bins, rows summing
  * to 1, so that the χ² matrix has the pipeline's ties and shared values. */
RowMajorMatrixXf
countSignature (int rows, int bins, std::mt19937 &rng)
{
  RowMajorMatrixXf signature = RowMajorMatrixXf::Zero (rows, bins);
  std::uniform_int_distribution<int> bin (0, bins - 1);
  for (int i = 0; i < rows; ++i)
    for (int count = 0; count < rows - 1; ++count)
      signature (i, std::min (bin (rng), bin (rng))) += 1.f / static_cast<float> (rows - 1);
  return signature;
}

std::vector<RowMajorMatrixXf>
countSignatures (int count, int rows, int bins, unsigned seed)
{
  std::mt19937 rng (seed);
  std::vector<RowMajorMatrixXf> signatures;
  for (int s = 0; s < count; ++s)
    signatures.push_back (countSignature (rows, bins, rng));
  return signatures;
}
} // namespace

TEST (DissimilarityMatrix, SameBitsForAnyThreadCount)
{
  const std::vector<RowMajorMatrixXf> signatures = countSignatures (9, 64, 16, 1);
  Eigen::MatrixXd one_thread;
  std::string error;
  ASSERT_TRUE (computeDissimilarityMatrix (signatures, 1, one_thread, error)) << error;
  for (const int threads : {2, 3, 0})
  {
    Eigen::MatrixXd dissimilarity;
    ASSERT_TRUE (computeDissimilarityMatrix (signatures, threads, dissimilarity, error)) << error;
    // Exact equality, not a tolerance: each entry is computed alone, whatever thread runs it.
    EXPECT_TRUE (dissimilarity == one_thread) << threads << " threads";
  }
}

TEST (DissimilarityMatrix, EachEntryIsTheMatchOfItsPair)
{
  std::vector<RowMajorMatrixXf> signatures = countSignatures (6, 48, 16, 2);
  // A copy with its rows reversed: the same histograms, so δh = 0 to it.
  signatures.push_back (signatures[0].colwise ().reverse ());
  Eigen::MatrixXd dissimilarity;
  std::string error;
  ASSERT_TRUE (computeDissimilarityMatrix (signatures, 2, dissimilarity, error)) << error;
  const auto count = static_cast<Eigen::Index> (signatures.size ());
  ASSERT_EQ (dissimilarity.rows (), count);
  ASSERT_EQ (dissimilarity.cols (), count);
  for (Eigen::Index i = 0; i < count; ++i)
  {
    EXPECT_EQ (dissimilarity (i, i), 0.);
    for (Eigen::Index j = i + 1; j < count; ++j)
    {
      pcl::isomatch::SignatureMatch match;
      ASSERT_TRUE (pcl::isomatch::matchSignatures (signatures[static_cast<std::size_t> (i)],
                                                   signatures[static_cast<std::size_t> (j)], match, error))
          << error;
      EXPECT_EQ (dissimilarity (i, j), match.dissimilarity) << i << ", " << j;
      EXPECT_EQ (dissimilarity (j, i), dissimilarity (i, j));
      if (j == count - 1 && i == 0)
        EXPECT_EQ (dissimilarity (i, j), 0.);
      else
        EXPECT_GT (dissimilarity (i, j), 0.);
    }
  }
}

TEST (DissimilarityMatrix, RejectsSignaturesOfDifferentSize)
{
  std::vector<RowMajorMatrixXf> signatures = countSignatures (3, 32, 16, 3);
  signatures.push_back (countSignatures (1, 32, 8, 4)[0]);
  Eigen::MatrixXd dissimilarity;
  std::string error;
  EXPECT_FALSE (computeDissimilarityMatrix (signatures, 2, dissimilarity, error));
  EXPECT_EQ (error, "signature 3 is 32×8 but signature 0 is 32×16; compute all with the same "
                    "-n and -bins");
}

TEST (DissimilarityMatrix, EmptyAndSingleCollections)
{
  Eigen::MatrixXd dissimilarity;
  std::string error;
  ASSERT_TRUE (computeDissimilarityMatrix ({}, 2, dissimilarity, error)) << error;
  EXPECT_EQ (dissimilarity.size (), 0);
  ASSERT_TRUE (computeDissimilarityMatrix (countSignatures (1, 16, 16, 5), 2, dissimilarity, error));
  ASSERT_EQ (dissimilarity.rows (), 1);
  EXPECT_EQ (dissimilarity (0, 0), 0.);
}

TEST (DissimilarityMatrix, SavedCsvReadsBackExactly)
{
  const std::vector<RowMajorMatrixXf> signatures = countSignatures (4, 32, 16, 6);
  Eigen::MatrixXd dissimilarity;
  std::string error;
  ASSERT_TRUE (computeDissimilarityMatrix (signatures, 2, dissimilarity, error)) << error;
  const std::vector<std::string> names = {"cat0", "cat1", "dog0", "dog1"};
  const std::string path = (pcl::isomatch::test::temporaryFolder ("dissimilarity") / "dissimilarity.csv").string ();
  ASSERT_TRUE (pcl::isomatch::saveDissimilarityMatrix (path, dissimilarity, names, error)) << error;

  std::ifstream in (path);
  std::string line;
  ASSERT_TRUE (std::getline (in, line));
  EXPECT_EQ (line, "shape,cat0,cat1,dog0,dog1");
  for (std::size_t i = 0; i < names.size (); ++i)
  {
    ASSERT_TRUE (std::getline (in, line));
    std::stringstream fields (line);
    std::string field;
    ASSERT_TRUE (std::getline (fields, field, ','));
    EXPECT_EQ (field, names[i]);
    for (std::size_t j = 0; j < names.size (); ++j)
    {
      ASSERT_TRUE (std::getline (fields, field, ','));
      EXPECT_EQ (std::stod (field), dissimilarity (static_cast<Eigen::Index> (i), static_cast<Eigen::Index> (j)));
    }
  }

  EXPECT_FALSE (pcl::isomatch::saveDissimilarityMatrix (path, dissimilarity, {"cat0"}, error));
  EXPECT_NE (error.find ("one name per row"), std::string::npos) << error;
}
