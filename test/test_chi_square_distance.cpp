#include <pcl_isomatch/chi_square_distance.h>

#include "instruction_set_test.h"

#include "../src/chi_square_kernels.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include <random>
#include <vector>

using pcl::isomatch::chiSquareCostMatrix;
using pcl::isomatch::chiSquareDistance;
using pcl::isomatch::RowMajorMatrixXf;

namespace
{
/** Random normalised histograms; about a third of the bins are empty, so that bin pairs with
  * a[k] + b[k] = 0 occur in the cost matrix too. */
RowMajorMatrixXf
randomHistograms (int rows, int bins, std::mt19937 &rng)
{
  std::uniform_real_distribution<float> value (0.f, 1.f);
  RowMajorMatrixXf histograms (rows, bins);
  for (int i = 0; i < rows; ++i)
  {
    for (int k = 0; k < bins; ++k)
      histograms (i, k) = value (rng) < 0.33f ? 0.f : value (rng);
    const float sum = histograms.row (i).sum ();
    if (sum > 0.f)
      histograms.row (i) /= sum;
  }
  return histograms;
}

/** Histograms of counts, as the pipeline makes them: count / (rows − 1) with few distinct
  * values per bin, many of them 0, so that rows share values bin by bin. */
RowMajorMatrixXf
countHistograms (int rows, int bins, std::mt19937 &rng)
{
  std::uniform_int_distribution<int> count (0, 9);
  RowMajorMatrixXf histograms (rows, bins);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < bins; ++k)
      histograms (i, k) = static_cast<float> (std::max (0, count (rng) - 3)) / 255.f;
  return histograms;
}

/** Eq. 3 in double, written independently of the library. */
double
chiSquareReference (const float *a, const float *b, int bins)
{
  double sum = 0.;
  for (int k = 0; k < bins; ++k)
    if (a[k] + b[k] != 0.f)
      sum += (double (a[k]) - b[k]) * (double (a[k]) - b[k]) / (double (a[k]) + b[k]);
  return 0.5 * sum;
}
} // namespace

TEST (ChiSquareDistance, HandComputedValueSkipsEmptyBinPairs)
{
  // Terms: .4²/.8 = .2, .2²/.4 = .1, (empty pair, skipped), .3²/.3 = .3, .5²/.5 = .5.
  const float a[] = {0.6f, 0.1f, 0.0f, 0.3f, 0.0f};
  const float b[] = {0.2f, 0.3f, 0.0f, 0.0f, 0.5f};
  EXPECT_NEAR (chiSquareDistance (a, b, 5), 0.5 * 1.1, 1e-6);
}

TEST (ChiSquareDistance, AllEmptyBinsGiveZeroNotNaN)
{
  const float zeros[16] = {};
  EXPECT_EQ (chiSquareDistance (zeros, zeros, 16), 0.f);
}

TEST (ChiSquareDistance, ZeroOnEqualHistogramsAndSymmetric)
{
  std::mt19937 rng (7);
  for (const int bins : {1, 8, 16, 33, 64})
  {
    const RowMajorMatrixXf h = randomHistograms (50, bins, rng);
    for (int i = 0; i < h.rows (); ++i)
    {
      EXPECT_EQ (chiSquareDistance (h.row (i).data (), h.row (i).data (), bins), 0.f);
      const int j = (i + 1) % static_cast<int> (h.rows ());
      EXPECT_EQ (chiSquareDistance (h.row (i).data (), h.row (j).data (), bins),
                 chiSquareDistance (h.row (j).data (), h.row (i).data (), bins));
    }
  }
}

TEST (ChiSquareDistance, DisjointHistogramsAreAtDistanceOne)
{
  // With disjoint supports every term is a[k] or b[k], so d = (Σa + Σb) / 2 = 1.
  const float a[] = {0.25f, 0.75f, 0.f, 0.f, 0.f, 0.f};
  const float b[] = {0.f, 0.f, 0.5f, 0.f, 0.125f, 0.375f};
  EXPECT_FLOAT_EQ (chiSquareDistance (a, b, 6), 1.f);
}

TEST (ChiSquareDistance, MatchesDoublePrecisionReferenceWithinBounds)
{
  std::mt19937 rng (11);
  for (const int bins : {8, 16, 64})
  {
    const RowMajorMatrixXf h = randomHistograms (40, bins, rng);
    for (int i = 0; i < h.rows (); ++i)
      for (int j = 0; j < h.rows (); ++j)
      {
        const float d = chiSquareDistance (h.row (i).data (), h.row (j).data (), bins);
        const double reference = chiSquareReference (h.row (i).data (), h.row (j).data (), bins);
        EXPECT_NEAR (d, reference, 1e-6 * (1. + reference));
        // Normalised histograms are at most distance 1 apart.
        EXPECT_GE (d, 0.f);
        EXPECT_LE (d, 1.f + 1e-6f);
      }
  }
}

TEST (ChiSquareCostMatrix, EqualsScalarFunctionBitForBit)
{
  std::mt19937 rng (3);
  // Bin counts on and off the vector width; row counts on and off it, and x and y of unequal size.
  for (const int bins : {1, 3, 8, 16, 17, 32, 64})
    for (const auto &size : {std::pair<int, int> (1, 1), std::pair<int, int> (37, 53), std::pair<int, int> (64, 64),
                             std::pair<int, int> (5, 130)})
    {
      const RowMajorMatrixXf x = randomHistograms (size.first, bins, rng);
      const RowMajorMatrixXf y = randomHistograms (size.second, bins, rng);
      const RowMajorMatrixXf cost = chiSquareCostMatrix (x, y);
      ASSERT_EQ (cost.rows (), x.rows ());
      ASSERT_EQ (cost.cols (), y.rows ());
      for (int i = 0; i < x.rows (); ++i)
        for (int j = 0; j < y.rows (); ++j)
          ASSERT_EQ (cost (i, j), chiSquareDistance (x.row (i).data (), y.row (j).data (), bins))
              << "bins " << bins << ", entry (" << i << ", " << j << ")";
    }
}

TEST (ChiSquareCostMatrix, OneMatrixReusedForPairsOfEveryShapeKeepsTheBits)
{
  // The matrix and the per-thread working memory carry over from pair to pair, larger and
  // smaller ones in turn, with count histograms (many groups) and continuous ones alternating.
  std::mt19937 rng (21);
  RowMajorMatrixXf cost;
  int pair = 0;
  // Equal shapes in a row keep the matrix's storage, filled with NaN in between so that an entry
  // left unwritten shows; 64 × 37 has a column tail past the vector width.
  for (const auto &size : {std::pair<int, int> (64, 64), std::pair<int, int> (5, 130), std::pair<int, int> (100, 37),
                           std::pair<int, int> (1, 1), std::pair<int, int> (64, 37), std::pair<int, int> (64, 37),
                           std::pair<int, int> (64, 64)})
  {
    const bool counts = pair++ % 2 == 0;
    const RowMajorMatrixXf x = counts ? countHistograms (size.first, 16, rng) : randomHistograms (size.first, 16, rng);
    const RowMajorMatrixXf y =
        counts ? countHistograms (size.second, 16, rng) : randomHistograms (size.second, 16, rng);
    cost.fill (std::numeric_limits<float>::quiet_NaN ());
    chiSquareCostMatrix (x, y, cost);
    ASSERT_EQ (cost.rows (), x.rows ());
    ASSERT_EQ (cost.cols (), y.rows ());
    for (int i = 0; i < x.rows (); ++i)
      for (int j = 0; j < y.rows (); ++j)
        ASSERT_EQ (cost (i, j), chiSquareDistance (x.row (i).data (), y.row (j).data (), 16))
            << "pair " << pair << ", entry (" << i << ", " << j << ")";
  }
}

TEST (ChiSquareCostMatrix, GroupsHoldTheRowsOfEqualValueInABin)
{
  std::mt19937 rng (9);
  const RowMajorMatrixXf x = countHistograms (100, 16, rng);
  pcl::isomatch::detail::BinGroups groups;
  pcl::isomatch::detail::groupByBinValue (x.data (), 100, 16, groups);
  ASSERT_EQ (groups.row_group.size (), 1600u);
  ASSERT_EQ (groups.value.size (), groups.bin.size ());
  // Counts 0 … 6 in every bin: seven groups per bin, each group the rows of its value.
  EXPECT_EQ (groups.value.size (), 7u * 16u);
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < 16; ++k)
    {
      const int g = groups.row_group[static_cast<std::size_t> (i * 16 + k)];
      ASSERT_EQ (groups.bin[static_cast<std::size_t> (g)], k);
      ASSERT_EQ (groups.value[static_cast<std::size_t> (g)], x (i, k));
      for (int other = 0; other < i; ++other)
        EXPECT_EQ (groups.row_group[static_cast<std::size_t> (other * 16 + k)] == g, x (other, k) == x (i, k));
    }
}

class ChiSquareCostMatrixKernel : public EveryInstructionSet
{};
PCL_ISOMATCH_ON_EVERY_INSTRUCTION_SET (ChiSquareCostMatrixKernel);

TEST_P (ChiSquareCostMatrixKernel, EqualsScalarFunction)
{
  // Count histograms share values (one term per group), continuous ones do not; sizes on and
  // off every block width. Equal bits on every instruction set make the matching independent of
  // the processor.
  using namespace pcl::isomatch::detail;
  std::mt19937 rng (13);
  const InstructionSet set = GetParam ();
  for (const int bins : {1, 5, 16})
    for (const auto &size : {std::pair<int, int> (1, 1), std::pair<int, int> (9, 70), std::pair<int, int> (64, 64),
                             std::pair<int, int> (100, 37)})
      for (const bool counts : {true, false})
      {
        const RowMajorMatrixXf x =
            counts ? countHistograms (size.first, bins, rng) : randomHistograms (size.first, bins, rng);
        const RowMajorMatrixXf y =
            counts ? countHistograms (size.second, bins, rng) : randomHistograms (size.second, bins, rng);
        ChiSquareScratch scratch;
        RowMajorMatrixXf cost;
        chiSquareCostMatrix (set, x, y, scratch, cost);
        ASSERT_EQ (cost.rows (), size.first);
        ASSERT_EQ (cost.cols (), size.second);
        for (int i = 0; i < size.first; ++i)
          for (int j = 0; j < size.second; ++j)
            ASSERT_EQ (cost (i, j), chiSquareDistance (x.row (i).data (), y.row (j).data (), bins))
                << "bins " << bins << ", entry (" << i << ", " << j << ")";
      }
}

TEST (ChiSquareCostMatrix, EmptySignatureGivesEmptyMatrix)
{
  const RowMajorMatrixXf x (0, 16);
  std::mt19937 rng (5);
  const RowMajorMatrixXf y = randomHistograms (4, 16, rng);
  const RowMajorMatrixXf cost = chiSquareCostMatrix (x, y);
  EXPECT_EQ (cost.rows (), 0);
  EXPECT_EQ (cost.cols (), 4);
}
