#include <pcl_isomatch/chi_square_distance.h>
#include <pcl_isomatch/histogram_correspondence_estimation.h>
#include <pcl_isomatch/point_types.h>
#include <pcl_isomatch/signature_matching.h>

#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using pcl::isomatch::GDMHistogram;
using pcl::isomatch::HistogramCorrespondenceEstimation;
using pcl::isomatch::matchSignatures;
using pcl::isomatch::RowMajorMatrixXf;
using pcl::isomatch::SignatureMatch;

namespace
{
RowMajorMatrixXf
randomSignature (int rows, int bins, std::mt19937 &rng)
{
  std::uniform_real_distribution<float> value (0.f, 1.f);
  RowMajorMatrixXf signature (rows, bins);
  for (int i = 0; i < rows; ++i)
  {
    for (int k = 0; k < bins; ++k)
      signature (i, k) = value (rng) < 0.25f ? 0.f : value (rng);
    signature (i, 0) += 0.01f; // never an all-empty row
    signature.row (i) /= signature.row (i).sum ();
  }
  return signature;
}

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
toCloud (const RowMajorMatrixXf &signature)
{
  typename pcl::PointCloud<PointT>::Ptr cloud (new pcl::PointCloud<PointT>);
  EXPECT_TRUE (pcl::isomatch::fromSignatureMatrix (signature, *cloud));
  return cloud;
}

/** Silences PCL_ERROR for tests that provoke it on purpose. */
class QuietConsole
{
public:
  QuietConsole () : previous_ (pcl::console::getVerbosityLevel ())
  {
    pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  }
  ~QuietConsole () { pcl::console::setVerbosityLevel (previous_); }

private:
  pcl::console::VERBOSITY_LEVEL previous_;
};
} // namespace

// ---- matchSignatures ----------------------------------------------------------------------

TEST (MatchSignatures, EqualsBruteForceOverAllBijections)
{
  std::mt19937 rng (4);
  for (int m = 0; m < 20; ++m)
  {
    const RowMajorMatrixXf x = randomSignature (6, 16, rng);
    const RowMajorMatrixXf y = randomSignature (6, 16, rng);
    SignatureMatch match;
    std::string error;
    ASSERT_TRUE (matchSignatures (x, y, match, error)) << error;

    std::vector<int> permutation (6);
    std::iota (permutation.begin (), permutation.end (), 0);
    double best = 1e300;
    do
    {
      double sum = 0.;
      for (int i = 0; i < 6; ++i)
        sum += pcl::isomatch::chiSquareDistance (x.row (i).data (), y.row (permutation[i]).data (), 16);
      best = std::min (best, sum);
    } while (std::next_permutation (permutation.begin (), permutation.end ()));
    EXPECT_NEAR (match.dissimilarity, best, 1e-12);
  }
}

TEST (MatchSignatures, ReportsCostsOfTheMatchedPairsAndTheirSum)
{
  std::mt19937 rng (5);
  const RowMajorMatrixXf x = randomSignature (128, 16, rng);
  const RowMajorMatrixXf y = randomSignature (128, 16, rng);
  SignatureMatch match;
  std::string error;
  ASSERT_TRUE (matchSignatures (x, y, match, error)) << error;
  ASSERT_EQ (match.assignment.size (), 128u);
  ASSERT_EQ (match.costs.size (), 128u);
  double sum = 0.;
  std::vector<bool> used (128, false);
  for (int i = 0; i < 128; ++i)
  {
    const int j = match.assignment[i];
    ASSERT_GE (j, 0);
    ASSERT_LT (j, 128);
    EXPECT_FALSE (used[j]) << "row " << j << " of y matched twice";
    used[j] = true;
    EXPECT_EQ (match.costs[i], pcl::isomatch::chiSquareDistance (x.row (i).data (), y.row (j).data (), 16));
    sum += match.costs[i];
  }
  EXPECT_EQ (match.dissimilarity, sum);
}

TEST (MatchSignatures, RejectsSignaturesOfDifferentSize)
{
  std::mt19937 rng (6);
  SignatureMatch match;
  match.dissimilarity = 42.;
  std::string error;
  EXPECT_FALSE (matchSignatures (randomSignature (256, 16, rng), randomSignature (128, 16, rng), match, error));
  EXPECT_EQ (error, "signatures differ in size: 256×16 vs 128×16; compute both with the same -n and -bins");
  EXPECT_FALSE (matchSignatures (randomSignature (64, 16, rng), randomSignature (64, 32, rng), match, error));
  EXPECT_NE (error.find ("64×16 vs 64×32"), std::string::npos) << error;
  EXPECT_EQ (match.dissimilarity, 42.);
  EXPECT_TRUE (match.assignment.empty ());
}

TEST (MatchSignatures, RejectsEmptyAndInvalidSignatures)
{
  std::mt19937 rng (8);
  const RowMajorMatrixXf good = randomSignature (8, 16, rng);
  RowMajorMatrixXf negative = good, not_a_number = good;
  negative (3, 4) = -0.1f;
  not_a_number (0, 0) = std::numeric_limits<float>::quiet_NaN ();
  SignatureMatch match;
  std::string error;
  EXPECT_FALSE (matchSignatures (RowMajorMatrixXf (0, 16), RowMajorMatrixXf (0, 16), match, error));
  EXPECT_NE (error.find ("empty"), std::string::npos) << error;
  EXPECT_FALSE (matchSignatures (good, negative, match, error));
  EXPECT_NE (error.find ("negative"), std::string::npos) << error;
  EXPECT_FALSE (matchSignatures (not_a_number, good, match, error));
  EXPECT_NE (error.find ("NaN"), std::string::npos) << error;
}

// ---- HistogramCorrespondenceEstimation, for every instantiated bin count -------------------

template <typename PointT>
class HistogramCorrespondenceEstimationTest : public ::testing::Test
{
protected:
  static constexpr int kBins = PointT::descriptorSize ();
  using Estimation = HistogramCorrespondenceEstimation<PointT>;
  std::mt19937 rng_{static_cast<unsigned> (kBins)};
};

using RegisteredHistograms = ::testing::Types<GDMHistogram<8>, GDMHistogram<16>, GDMHistogram<32>, GDMHistogram<64>>;
TYPED_TEST_SUITE (HistogramCorrespondenceEstimationTest, RegisteredHistograms);

TYPED_TEST (HistogramCorrespondenceEstimationTest, PermutedCopyMatchesBackWithZeroDissimilarity)
{
  constexpr int n = 100;
  const RowMajorMatrixXf source = randomSignature (n, this->kBins, this->rng_);
  // target row k is source row q[k], so source row i must match target row q⁻¹(i).
  std::vector<int> q (n);
  std::iota (q.begin (), q.end (), 0);
  std::shuffle (q.begin (), q.end (), this->rng_);
  RowMajorMatrixXf target (n, this->kBins);
  for (int k = 0; k < n; ++k)
    target.row (k) = source.row (q[k]);

  typename TestFixture::Estimation estimation;
  estimation.setInputSource (toCloud<TypeParam> (source));
  estimation.setInputTarget (toCloud<TypeParam> (target));
  pcl::Correspondences correspondences;
  ASSERT_TRUE (estimation.determineCorrespondences (correspondences));
  EXPECT_EQ (estimation.getDissimilarity (), 0.);
  ASSERT_EQ (correspondences.size (), static_cast<std::size_t> (n));
  for (int i = 0; i < n; ++i)
  {
    EXPECT_EQ (correspondences[i].index_query, i);
    ASSERT_GE (correspondences[i].index_match, 0);
    EXPECT_EQ (q[correspondences[i].index_match], i);
    EXPECT_EQ (correspondences[i].distance, 0.f);
  }
}

TYPED_TEST (HistogramCorrespondenceEstimationTest, MaxDistanceFiltersTheReportNotTheMatching)
{
  constexpr int n = 64;
  typename TestFixture::Estimation estimation;
  estimation.setInputSource (toCloud<TypeParam> (randomSignature (n, this->kBins, this->rng_)));
  estimation.setInputTarget (toCloud<TypeParam> (randomSignature (n, this->kBins, this->rng_)));

  pcl::Correspondences all;
  ASSERT_TRUE (estimation.determineCorrespondences (all));
  ASSERT_EQ (all.size (), static_cast<std::size_t> (n));
  const double dissimilarity = estimation.getDissimilarity ();
  double sum = 0.;
  for (const auto &correspondence : all)
    sum += correspondence.distance;
  EXPECT_EQ (dissimilarity, sum);
  EXPECT_GT (dissimilarity, 0.);

  std::vector<float> distances;
  for (const auto &correspondence : all)
    distances.push_back (correspondence.distance);
  std::nth_element (distances.begin (), distances.begin () + n / 2, distances.end ());
  const double max_distance = distances[n / 2];

  pcl::Correspondences near;
  ASSERT_TRUE (estimation.determineCorrespondences (near, max_distance));
  EXPECT_EQ (estimation.getDissimilarity (), dissimilarity);
  std::size_t expected_count = 0;
  for (const auto &correspondence : all)
    if (correspondence.distance <= max_distance)
    {
      ASSERT_LT (expected_count, near.size ());
      const auto &kept = near[expected_count++];
      EXPECT_EQ (kept.index_query, correspondence.index_query);
      EXPECT_EQ (kept.index_match, correspondence.index_match);
      EXPECT_EQ (kept.distance, correspondence.distance);
    }
  EXPECT_EQ (near.size (), expected_count);
  EXPECT_LT (near.size (), all.size ());

  pcl::Correspondences none;
  ASSERT_TRUE (estimation.determineCorrespondences (none, -1.));
  EXPECT_TRUE (none.empty ());
}

TYPED_TEST (HistogramCorrespondenceEstimationTest, ReciprocalAndCloneGiveTheSameBijection)
{
  typename TestFixture::Estimation estimation;
  estimation.setInputSource (toCloud<TypeParam> (randomSignature (40, this->kBins, this->rng_)));
  estimation.setInputTarget (toCloud<TypeParam> (randomSignature (40, this->kBins, this->rng_)));
  pcl::Correspondences direct, reciprocal, cloned;
  ASSERT_TRUE (estimation.determineCorrespondences (direct));
  ASSERT_TRUE (estimation.determineReciprocalCorrespondences (reciprocal));
  const typename TestFixture::Estimation::Ptr copy = estimation.clone ();
  ASSERT_TRUE (copy->determineCorrespondences (cloned));
  EXPECT_EQ (copy->getDissimilarity (), estimation.getDissimilarity ());
  EXPECT_EQ (copy->getClassName (), "HistogramCorrespondenceEstimation");
  ASSERT_EQ (direct.size (), reciprocal.size ());
  ASSERT_EQ (direct.size (), cloned.size ());
  for (std::size_t k = 0; k < direct.size (); ++k)
  {
    EXPECT_EQ (direct[k].index_match, reciprocal[k].index_match);
    EXPECT_EQ (direct[k].index_match, cloned[k].index_match);
  }
}

TYPED_TEST (HistogramCorrespondenceEstimationTest, SizeMismatchAndMissingInputGiveAnEmptyResult)
{
  const QuietConsole quiet;
  typename TestFixture::Estimation estimation;
  pcl::Correspondences correspondences (3);
  EXPECT_FALSE (estimation.determineCorrespondences (correspondences));
  EXPECT_TRUE (correspondences.empty ());

  estimation.setInputSource (toCloud<TypeParam> (randomSignature (32, this->kBins, this->rng_)));
  estimation.setInputTarget (toCloud<TypeParam> (randomSignature (32, this->kBins, this->rng_)));
  ASSERT_TRUE (estimation.determineCorrespondences (correspondences));
  EXPECT_FALSE (std::isnan (estimation.getDissimilarity ()));

  estimation.setInputTarget (toCloud<TypeParam> (randomSignature (16, this->kBins, this->rng_)));
  EXPECT_FALSE (estimation.determineCorrespondences (correspondences));
  EXPECT_TRUE (correspondences.empty ());
  EXPECT_TRUE (std::isnan (estimation.getDissimilarity ()));

  estimation.setInputTarget (typename pcl::PointCloud<TypeParam>::Ptr (new pcl::PointCloud<TypeParam>));
  EXPECT_FALSE (estimation.determineReciprocalCorrespondences (correspondences));
  EXPECT_TRUE (correspondences.empty ());
}
