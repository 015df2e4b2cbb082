#include <pcl_isomatch/retrieval/baselines/global_histograms.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
pcl::isomatch::RowMajorMatrixXf
row (std::initializer_list<float> values)
{
  pcl::isomatch::RowMajorMatrixXf m (1, static_cast<Eigen::Index> (values.size ()));
  Eigen::Index k = 0;
  for (float v : values)
    m (0, k++) = v;
  return m;
}
} // namespace

TEST (GlobalHistograms, G2CountsTheUpperTriangleOverItsMaximum)
{
  // Distances 1, 2, 4 over [0, 4] in 4 bins: bins [0,1) [1,2) [2,3) [3,4].
  Eigen::MatrixXf gdm (3, 3);
  gdm << 0, 1, 2, 1, 0, 4, 2, 4, 0;
  const auto h = pcl::isomatch::computeG2Histogram (gdm, 4);
  ASSERT_EQ (h.cols (), 4);
  EXPECT_FLOAT_EQ (h (0, 0), 0.f);
  EXPECT_FLOAT_EQ (h (0, 1), 1.f / 3);
  EXPECT_FLOAT_EQ (h (0, 2), 1.f / 3);
  EXPECT_FLOAT_EQ (h (0, 3), 1.f / 3);
}

TEST (GlobalHistograms, Mu2IsScaleInvariant)
{
  Eigen::MatrixXf gdm (3, 3);
  gdm << 0, 1, 2, 1, 0, 3, 2, 3, 0;
  const auto a = pcl::isomatch::computeMu2Histogram (gdm, 8);
  const auto b = pcl::isomatch::computeMu2Histogram (gdm * 7.5f, 8);
  EXPECT_TRUE ((a.array () == b.array ()).all ());
  EXPECT_NEAR (a.sum (), 1.f, 1e-6f);
  // μ2 = 5, 10, 13 → /13 = 0.38, 0.77, 1 → bins 3, 6, 7 of 8.
  EXPECT_FLOAT_EQ (a (0, 3), 1.f / 3);
  EXPECT_FLOAT_EQ (a (0, 6), 1.f / 3);
  EXPECT_FLOAT_EQ (a (0, 7), 1.f / 3);
}

TEST (GlobalHistograms, D2IsScaleInvariantAndSeeded)
{
  pcl::PointCloud<pcl::PointNormal> line, scaled;
  for (int i = 0; i < 200; ++i)
  {
    pcl::PointNormal p;
    p.x = static_cast<float> (i);
    p.y = p.z = 0;
    line.push_back (p);
    p.x *= 4.f;
    scaled.push_back (p);
  }
  const auto a = pcl::isomatch::computeD2Histogram (line, 100, 16, 3);
  EXPECT_TRUE ((a.array () == pcl::isomatch::computeD2Histogram (scaled, 100, 16, 3).array ()).all ());
  EXPECT_FALSE ((a.array () == pcl::isomatch::computeD2Histogram (line, 100, 16, 4).array ()).all ());
  EXPECT_NEAR (a.sum (), 1.f, 1e-5f);
}

TEST (GlobalHistograms, DistancesByHand)
{
  const auto p = row ({0.5f, 0.5f, 0.f});
  const auto q = row ({0.f, 0.5f, 0.5f});
  EXPECT_DOUBLE_EQ (pcl::isomatch::l1Distance (p, q), 1.0);
  EXPECT_DOUBLE_EQ (pcl::isomatch::l1Distance (p, p), 0.0);
  // JS(p, q) with m = (0.25, 0.5, 0.25): ½·0.5·ln 2 + ½·0.5·ln 2 = ½ ln 2.
  EXPECT_NEAR (pcl::isomatch::jensenShannonDivergence (p, q), 0.5 * std::log (2.0), 1e-12);
  EXPECT_DOUBLE_EQ (pcl::isomatch::jensenShannonDivergence (p, p), 0.0);
  EXPECT_DOUBLE_EQ (pcl::isomatch::jensenShannonDivergence (p, q), pcl::isomatch::jensenShannonDivergence (q, p));
}
