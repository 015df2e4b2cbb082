#include <pcl_isomatch/retrieval/retrieval.h>

#include <gtest/gtest.h>

#include <limits>

using pcl::isomatch::classFromFileName;
using pcl::isomatch::evaluateRetrieval;
using pcl::isomatch::rankByDissimilarity;
using pcl::isomatch::RetrievalScores;

namespace
{
/** Dissimilarity `within` inside a class, `across` between classes, 0 on the diagonal. */
Eigen::MatrixXd
blockMatrix (const std::vector<std::string> &labels, double within, double across)
{
  const auto n = static_cast<Eigen::Index> (labels.size ());
  Eigen::MatrixXd d (n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      d (i, j) = i == j ? 0.0 : (labels[i] == labels[j] ? within : across);
  return d;
}

RetrievalScores
evaluateOrFail (const Eigen::MatrixXd &d, const std::vector<std::string> &labels)
{
  RetrievalScores scores;
  std::string error;
  EXPECT_TRUE (evaluateRetrieval (d, labels, scores, error)) << error;
  return scores;
}
} // namespace

TEST (ClassFromFileName, StripsFolderExtensionAndTrailingDigits)
{
  EXPECT_EQ (classFromFileName ("michael12.ply"), "michael");
  EXPECT_EQ (classFromFileName ("data/tosca/cat0.ply"), "cat");
  EXPECT_EQ (classFromFileName ("sheet"), "sheet");
  EXPECT_EQ (classFromFileName ("sheet3"), "sheet");
  EXPECT_EQ (classFromFileName ("v2shape10.pcd"), "v2shape");
  EXPECT_EQ (classFromFileName ("a.b3.ply"), "a.b");
  EXPECT_EQ (classFromFileName ("123.ply"), "123");
}

TEST (RankByDissimilarity, ExcludesQueryAndBreaksTiesByIndex)
{
  Eigen::MatrixXd d (4, 4);
  d << 0.0, 0.5, 0.2, 0.2, 0.5, 9.0, 0.1, 0.3, 0.2, 0.1, 0.0, 0.7, 0.2, 0.3, 0.7, 0.0;
  EXPECT_EQ (rankByDissimilarity (d, 0), (std::vector<int>{2, 3, 1}));
  // The diagonal entry 9 must not place the query anywhere.
  EXPECT_EQ (rankByDissimilarity (d, 1), (std::vector<int>{2, 3, 0}));
}

TEST (EvaluateRetrieval, PerfectRankingScoresOne)
{
  const std::vector<std::string> labels{"a", "a", "a", "b", "b", "b", "c", "c"};
  const RetrievalScores s = evaluateOrFail (blockMatrix (labels, 0.2, 1.0), labels);
  EXPECT_EQ (s.evaluated_queries, 8);
  EXPECT_EQ (s.excluded_queries, 0);
  EXPECT_DOUBLE_EQ (s.nearest_neighbour, 1.0);
  EXPECT_DOUBLE_EQ (s.first_tier, 1.0);
  EXPECT_DOUBLE_EQ (s.second_tier, 1.0);
  EXPECT_DOUBLE_EQ (s.p50, 1.0);
  EXPECT_DOUBLE_EQ (s.p100, 1.0);
  ASSERT_EQ (s.recall.size (), 10u);
  ASSERT_EQ (s.precision.size (), 10u);
  for (std::size_t level = 0; level < 10; ++level)
  {
    EXPECT_DOUBLE_EQ (s.recall[level], 0.1 * static_cast<double> (level + 1));
    EXPECT_DOUBLE_EQ (s.precision[level], 1.0);
  }
  ASSERT_EQ (s.per_class.size (), 3u);
  EXPECT_EQ (s.per_class.at ("a").members, 3);
  EXPECT_EQ (s.per_class.at ("c").members, 2);
  EXPECT_DOUBLE_EQ (s.per_class.at ("b").first_tier, 1.0);
}

TEST (EvaluateRetrieval, OneConfusedPairGivesHandWorkedFractions)
{
  // Shapes a0 and b0 (indices 0 and 3) are each other's nearest neighbour; all else is right.
  const std::vector<std::string> labels{"a", "a", "a", "b", "b", "b"};
  Eigen::MatrixXd d = blockMatrix (labels, 0.2, 1.0);
  d (0, 3) = d (3, 0) = 0.1;
  d (0, 1) = d (1, 0) = 0.5;
  d (0, 2) = d (2, 0) = 0.6;
  // Query 0 ranks 3,1,2,4,5: relevant at ranks 2 and 3 (R = 2). Query 3 ranks 0,4,5,1,2:
  // relevant at ranks 2 and 3. Both: NN 0, FT 1/2, ST 1, P100 (1/2 + 2/3)/2 = 7/12,
  // P50 = 1/2, interpolated precision 2/3 at every recall level. The other four are perfect.
  const RetrievalScores s = evaluateOrFail (d, labels);
  EXPECT_DOUBLE_EQ (s.nearest_neighbour, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ (s.first_tier, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ (s.second_tier, 1.0);
  EXPECT_DOUBLE_EQ (s.p50, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ (s.p100, 31.0 / 36.0);
  for (double p : s.precision)
    EXPECT_DOUBLE_EQ (p, 8.0 / 9.0);
  for (const std::string name : {"a", "b"})
  {
    const auto &c = s.per_class.at (name);
    EXPECT_EQ (c.members, 3);
    EXPECT_DOUBLE_EQ (c.nearest_neighbour, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ (c.first_tier, 5.0 / 6.0);
    EXPECT_DOUBLE_EQ (c.second_tier, 1.0);
    EXPECT_DOUBLE_EQ (c.p50, 5.0 / 6.0);
    EXPECT_DOUBLE_EQ (c.p100, 31.0 / 36.0);
  }
}

TEST (EvaluateRetrieval, TiesAreBrokenByIndex)
{
  // All shapes equally dissimilar, so every ranking is by index.
  const std::vector<std::string> labels{"a", "b", "a", "b"};
  const RetrievalScores s = evaluateOrFail (Eigen::MatrixXd::Zero (4, 4), labels);
  // Query 0 ranks 1,2,3: its relevant shape 2 at rank 2. Query 1 ranks 0,2,3: shape 3 at
  // rank 3. Query 2 ranks 0,1,3: shape 0 at rank 1. Query 3 ranks 0,1,2: shape 1 at rank 2.
  EXPECT_DOUBLE_EQ (s.nearest_neighbour, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ (s.first_tier, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ (s.second_tier, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ (s.p100, (1.0 / 2.0 + 1.0 / 3.0 + 1.0 + 1.0 / 2.0) / 4.0);
  EXPECT_DOUBLE_EQ (s.p50, s.p100); // one relevant shape: both average over it alone
}

TEST (EvaluateRetrieval, AveragePrecisionAndInterpolatedCurveOverFourRelevant)
{
  // Class a has 5 members (R = 4); query 0 retrieves a1, b5, a2, a3, b6, a4, so its relevant
  // shapes sit at ranks 1, 3, 4, 6 with precisions 1, 2/3, 3/4, 2/3 at recalls 1/4 … 1.
  const std::vector<std::string> labels{"a", "a", "a", "a", "a", "b", "b"};
  Eigen::MatrixXd d = blockMatrix (labels, 0.1, 1.0);
  const double row0[] = {0.0, 0.1, 0.3, 0.4, 0.6, 0.2, 0.5};
  for (int j = 0; j < 7; ++j)
    d (0, j) = row0[j];
  const RetrievalScores s = evaluateOrFail (d, labels);

  const double p100_query0 = (1.0 + 2.0 / 3.0 + 3.0 / 4.0 + 4.0 / 6.0) / 4.0;
  const double p50_query0 = (1.0 + 2.0 / 3.0) / 2.0;
  EXPECT_DOUBLE_EQ (s.p100, (p100_query0 + 6.0) / 7.0);
  EXPECT_DOUBLE_EQ (s.p50, (p50_query0 + 6.0) / 7.0);
  EXPECT_DOUBLE_EQ (s.first_tier, (3.0 / 4.0 + 6.0) / 7.0);
  EXPECT_DOUBLE_EQ (s.second_tier, 1.0);
  EXPECT_DOUBLE_EQ (s.nearest_neighbour, 1.0);
  EXPECT_DOUBLE_EQ (s.per_class.at ("a").p100, (p100_query0 + 4.0) / 5.0);
  EXPECT_DOUBLE_EQ (s.per_class.at ("b").p100, 1.0);

  // Interpolated: max precision at recall ≥ r. r ≤ 0.25 → 1; 0.25 < r ≤ 0.75 → 3/4; else 2/3.
  const double query0_curve[] = {1.0, 1.0, 0.75, 0.75, 0.75, 0.75, 0.75, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
  for (int level = 0; level < 10; ++level)
    EXPECT_DOUBLE_EQ (s.precision[level], (query0_curve[level] + 6.0) / 7.0) << level;
}

TEST (EvaluateRetrieval, SingleMemberClassesAreExcluded)
{
  const std::vector<std::string> labels{"a", "a", "loner"};
  Eigen::MatrixXd d (3, 3);
  d << 0.0, 0.5, 0.1, 0.5, 0.0, 0.9, 0.1, 0.9, 0.0;
  // Query 0 ranks loner, a1: relevant at rank 2. Query 1 is perfect. The loner is no query.
  const RetrievalScores s = evaluateOrFail (d, labels);
  EXPECT_EQ (s.evaluated_queries, 2);
  EXPECT_EQ (s.excluded_queries, 1);
  EXPECT_EQ (s.per_class.count ("loner"), 0u);
  EXPECT_DOUBLE_EQ (s.nearest_neighbour, 0.5);
  EXPECT_DOUBLE_EQ (s.first_tier, 0.5);
  EXPECT_DOUBLE_EQ (s.second_tier, 1.0);
  EXPECT_DOUBLE_EQ (s.p100, 0.75);
}

TEST (EvaluateRetrieval, RejectsBadInputWithOneLine)
{
  RetrievalScores scores;
  std::string error;
  const std::vector<std::string> three{"a", "a", "b"};

  EXPECT_FALSE (evaluateRetrieval (Eigen::MatrixXd::Zero (3, 3), {"a", "a"}, scores, error));
  EXPECT_NE (error.find ("labels"), std::string::npos) << error;

  error.clear ();
  EXPECT_FALSE (evaluateRetrieval (Eigen::MatrixXd::Zero (3, 2), three, scores, error));
  EXPECT_NE (error.find ("square"), std::string::npos) << error;

  error.clear ();
  Eigen::MatrixXd with_nan = Eigen::MatrixXd::Zero (3, 3);
  with_nan (1, 2) = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_FALSE (evaluateRetrieval (with_nan, three, scores, error));
  EXPECT_NE (error.find ("(1, 2)"), std::string::npos) << error;

  error.clear ();
  EXPECT_FALSE (evaluateRetrieval (Eigen::MatrixXd::Zero (2, 2), {"a", "b"}, scores, error));
  EXPECT_FALSE (error.empty ());
  EXPECT_EQ (error.find ('\n'), std::string::npos);
}

TEST (EvaluateRetrieval, DiagonalIsIgnored)
{
  const std::vector<std::string> labels{"a", "a", "b", "b"};
  Eigen::MatrixXd d = blockMatrix (labels, 0.2, 1.0);
  d.diagonal ().setConstant (std::numeric_limits<double>::quiet_NaN ());
  EXPECT_DOUBLE_EQ (evaluateOrFail (d, labels).p100, 1.0);
}
