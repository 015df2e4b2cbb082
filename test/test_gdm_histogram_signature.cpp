#include "sampled_surfaces.h"

#include <pcl_isomatch/gdm_histogram_signature.h>
#include <pcl_isomatch/gdm_histograms.h>
#include <pcl_isomatch/poisson_disk_thinning.h>
#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/signature_pipeline.h>

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <type_traits>
#include <vector>

using namespace pcl::isomatch;
using Cloud = pcl::PointCloud<pcl::PointNormal>;

namespace
{
/** An ellipsoid with semi-axes 1, 0.7, 0.4: no symmetry ties for the farthest point search to
  * break by round-off. The normals are those of the ellipsoid (inverse-transpose map). */
Cloud::Ptr
sampleEllipsoid (int points, unsigned seed)
{
  const Eigen::Vector3f axes (1.f, 0.7f, 0.4f);
  Cloud::Ptr cloud = sampled_surfaces::sampleSphere (points, seed);
  for (auto &p : *cloud)
  {
    p.getVector3fMap () = p.getVector3fMap ().cwiseProduct (axes);
    p.getNormalVector3fMap () = p.getNormalVector3fMap ().cwiseQuotient (axes).normalized ();
  }
  return cloud;
}

/** The paper's method (GDM row histograms over [0, max]) with 48 reference points. */
SignatureParameters
smallSignature (SamplingMethod sampling = SamplingMethod::FARTHEST_POINT)
{
  SignatureParameters parameters = paperSignatureParameters ();
  parameters.reference_points = 48;
  parameters.sampling = sampling;
  parameters.seed = 5;
  return parameters;
}

SignatureResult
signatureOf (const Cloud::ConstPtr &surface, const SignatureParameters &parameters)
{
  SignatureResult result;
  std::string error;
  EXPECT_TRUE (computeSignature (surface, parameters, result, error)) << error;
  return result;
}

/** The largest L1 distance between corresponding histograms. */
float
largestRowDifference (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b)
{
  return (a - b).cwiseAbs ().rowwise ().sum ().maxCoeff ();
}

const Cloud::Ptr &
ellipsoid ()
{
  static const Cloud::Ptr cloud = sampleEllipsoid (4000, 21);
  return cloud;
}
// The histogram functions' results, or an empty matrix when they refuse, which they must do
// with one line of error.
template <typename Result, typename Compute>
Result
resultOf (Compute compute)
{
  Result result;
  std::string error;
  if (compute (result, error))
  {
    EXPECT_TRUE (error.empty ()) << error;
    EXPECT_GT (result.size (), 0) << "success with nothing computed";
    return result;
  }
  EXPECT_FALSE (error.empty ());
  EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
  return {};
}

RowMajorMatrixXf
gdmHistograms (const Eigen::MatrixXf &normalised_gdm, int bins)
{
  return resultOf<RowMajorMatrixXf> ([&] (RowMajorMatrixXf &rows, std::string &error) {
    return computeGDMHistograms (normalised_gdm, bins, rows, error);
  });
}

RowMajorMatrixXf
gdmHistograms (const Eigen::MatrixXf &gdm, int bins, float range)
{
  return resultOf<RowMajorMatrixXf> ([&] (RowMajorMatrixXf &rows, std::string &error) {
    return computeGDMHistograms (gdm, bins, range, rows, error);
  });
}

RowMajorMatrixXf
surfaceHistograms (const RowMajorMatrixXf &distances, int bins, float range, bool local = false,
                   unsigned int threads = 1)
{
  return resultOf<RowMajorMatrixXf> ([&] (RowMajorMatrixXf &rows, std::string &error) {
    return computeSurfaceDistanceHistograms (distances, bins, range, local, threads, rows, error);
  });
}

RowMajorMatrixXf
surfaceAndLocalHistograms (const RowMajorMatrixXf &distances, int bins, float range, int local_bins, float local_range,
                           unsigned int threads = 1)
{
  return resultOf<RowMajorMatrixXf> ([&] (RowMajorMatrixXf &rows, std::string &error) {
    return computeSurfaceAndLocalDistanceHistograms (distances, bins, range, local_bins, local_range, threads, rows,
                                                     error);
  });
}

RowMajorMatrixXf
centralityHistograms (const RowMajorMatrixXf &distances, int bins, float range, int classes)
{
  return resultOf<RowMajorMatrixXf> ([&] (RowMajorMatrixXf &rows, std::string &error) {
    return computeCentralityDistanceHistograms (distances, bins, range, classes, rows, error);
  });
}

Eigen::RowVectorXf
gdmSpectrum (const Eigen::MatrixXf &gdm, int values)
{
  return resultOf<Eigen::RowVectorXf> ([&] (Eigen::RowVectorXf &spectrum, std::string &error) {
    return normalisedGDMSpectrum (gdm, values, spectrum, error);
  });
}
} // namespace

TEST (GDMHistograms, NormalisedGDMSumsToOne)
{
  Eigen::MatrixXf gdm (3, 3);
  gdm << 0, 2, 3, 2, 0, 5, 3, 5, 0;
  const Eigen::MatrixXf normalised = normaliseGDM (gdm);
  EXPECT_FLOAT_EQ (normalised.sum (), 1.f);
  EXPECT_FLOAT_EQ (normalised (0, 1), 2.f / 20.f);
  EXPECT_TRUE (normaliseGDM (Eigen::MatrixXf::Zero (3, 3)).isZero ());
}

TEST (GDMHistograms, HandMadeHistograms)
{
  Eigen::MatrixXf gdm (4, 4);
  gdm << 0.0f, 0.5f, 2.0f, 4.0f, 0.5f, 0.0f, 3.0f, 2.0f, 2.0f, 3.0f, 0.0f, 1.0f, 4.0f, 2.0f, 1.0f, 0.0f;
  // 8 bins of width 0.5 over [0, 4]: 0.5 → bin 1, 1 → 2, 2 → 4, 3 → 6, and the maximum 4 → 7.
  const RowMajorMatrixXf h = gdmHistograms (gdm, 8);
  ASSERT_EQ (h.rows (), 4);
  ASSERT_EQ (h.cols (), 8);
  const float third = 1.f / 3.f;
  RowMajorMatrixXf expected = RowMajorMatrixXf::Zero (4, 8);
  expected (0, 1) = expected (0, 4) = expected (0, 7) = third;
  expected (1, 1) = expected (1, 6) = expected (1, 4) = third;
  expected (2, 4) = expected (2, 6) = expected (2, 2) = third;
  expected (3, 7) = expected (3, 4) = expected (3, 2) = third;
  EXPECT_TRUE (h == expected) << h;
}

TEST (GDMHistograms, RangeSetsWhereTheBinsEnd)
{
  Eigen::MatrixXf gdm (4, 4);
  gdm << 0.0f, 0.5f, 2.0f, 4.0f, 0.5f, 0.0f, 3.0f, 2.0f, 2.0f, 3.0f, 0.0f, 1.0f, 4.0f, 2.0f, 1.0f, 0.0f;
  // 8 bins of width 0.25 over [0, 2]: 0.5 → bin 2, 1 → 4, and 2, 3, 4 (at or beyond 2) → 7.
  const RowMajorMatrixXf h = gdmHistograms (gdm, 8, 2.f);
  const float third = 1.f / 3.f;
  RowMajorMatrixXf expected = RowMajorMatrixXf::Zero (4, 8);
  expected (0, 2) = expected (1, 2) = third;
  expected (0, 7) = expected (1, 7) = expected (2, 7) = expected (3, 7) = 2.f * third;
  expected (2, 4) = expected (3, 4) = third;
  EXPECT_TRUE (h == expected) << h;
  // The range of the paper's reading is the maximum.
  EXPECT_TRUE (gdmHistograms (gdm, 8, 4.f) == gdmHistograms (gdm, 8));
  EXPECT_EQ (gdmHistograms (gdm, 8, 0.f).size (), 0);
  EXPECT_EQ (gdmHistograms (gdm, 8, std::numeric_limits<float>::infinity ()).size (), 0);
  // The mean of the 12 off-diagonal entries, (0.5 + 2 + 4 + 3 + 2 + 1) × 2 / 12.
  EXPECT_FLOAT_EQ (meanOffDiagonal (gdm), 25.f / 12.f);
  EXPECT_EQ (meanOffDiagonal (Eigen::MatrixXf::Zero (1, 1)), 0.f);
}

TEST (GDMHistograms, SurfaceDistanceHistogramsCountTheFiniteEntries)
{
  const float inf = std::numeric_limits<float>::infinity ();
  RowMajorMatrixXf rows (2, 6);
  rows << 0.f, 0.5f, 1.5f, 2.5f, 9.f, inf, 1.f, 1.f, 1.f, 1.f, inf, inf;
  // 3 bins of width 1 over [0, 3]: 0, 0.5 → 0; 1.5, 1 → 1; 2.5 and 9 (beyond) → 2; inf is left out.
  RowMajorMatrixXf expected (2, 3);
  expected << 0.4f, 0.2f, 0.4f, 0.f, 1.f, 0.f;
  EXPECT_TRUE (surfaceHistograms (rows, 3, 3.f).isApprox (expected, 1e-6f));
  // Local: 9 is left out instead, so the first row counts 4 entries.
  expected.row (0) << 0.5f, 0.25f, 0.25f;
  EXPECT_TRUE (surfaceHistograms (rows, 3, 3.f, true).isApprox (expected, 1e-6f));

  EXPECT_EQ (surfaceHistograms (rows, 0, 3.f).size (), 0);
  EXPECT_EQ (surfaceHistograms (rows, 3, 0.f).size (), 0);
  EXPECT_EQ (surfaceHistograms (rows, 3, 0.5f, true).size (), 0); // row 1: nothing below 0.5
  RowMajorMatrixXf bad = rows;
  bad (1, 0) = -1.f;
  EXPECT_EQ (surfaceHistograms (bad, 3, 3.f).size (), 0);
  bad (1, 0) = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_EQ (surfaceHistograms (bad, 3, 3.f).size (), 0);
  bad.row (1).setConstant (inf);
  EXPECT_EQ (surfaceHistograms (bad, 3, 3.f).size (), 0);
}

namespace
{
// Distance rows with entries on bin edges (multiples of 1/4 below 0.4), unreachable ones (+inf)
// and the rest uniform in [0, 4).
RowMajorMatrixXf
randomDistanceRows (Eigen::Index rows, Eigen::Index columns, unsigned seed)
{
  const float inf = std::numeric_limits<float>::infinity ();
  std::mt19937 rng (seed);
  std::uniform_real_distribution<float> value (0.f, 4.f);
  RowMajorMatrixXf distances (rows, columns);
  for (Eigen::Index i = 0; i < distances.size (); ++i)
  {
    const float d = value (rng);
    distances.data ()[i] = d < 0.2f ? inf : d < 0.4f ? std::floor (d * 10.f) / 4.f : d;
  }
  return distances;
}

// The histogram of row i counted plainly: \a bins bins of width range / bins, the last one open
// above, entries at or beyond \a limit left out.
std::vector<float>
plainHistogram (const RowMajorMatrixXf &rows, Eigen::Index i, int bins, float range, float limit)
{
  std::vector<double> counts (bins, 0.);
  double entries = 0.;
  for (Eigen::Index v = 0; v < rows.cols (); ++v)
  {
    const float d = rows (i, v);
    if (!(d < limit))
      continue;
    const float position = d * (static_cast<float> (bins) / range);
    counts[position >= bins ? bins - 1 : static_cast<int> (position)] += 1.;
    entries += 1.;
  }
  std::vector<float> histogram (bins);
  for (int b = 0; b < bins; ++b)
    histogram[b] = static_cast<float> (counts[b] / entries);
  return histogram;
}
} // namespace

// Rows longer than the counting chunks, entries on bin edges, beyond the range and unreachable:
// every thread count gives the histogram a plain count gives, bit for bit.
TEST (GDMHistograms, SurfaceDistanceHistogramsEqualAPlainCountOnAnyThreadCount)
{
  const RowMajorMatrixXf rows = randomDistanceRows (7, 1001, 3);
  const int bins = 5;
  const float range = 2.5f;
  for (const bool local : {false, true})
  {
    RowMajorMatrixXf expected (rows.rows (), bins);
    for (Eigen::Index i = 0; i < rows.rows (); ++i)
    {
      const auto histogram =
          plainHistogram (rows, i, bins, range, local ? range : std::numeric_limits<float>::infinity ());
      for (int b = 0; b < bins; ++b)
        expected (i, b) = histogram[b];
    }
    for (const unsigned int threads : {1u, 2u, 3u, 0u})
      EXPECT_TRUE (surfaceHistograms (rows, bins, range, local, threads) == expected)
          << "local " << local << ", " << threads << " threads";
  }
}

TEST (GDMHistograms, SurfaceAndLocalHistogramsInOnePassEqualPlainCounts)
{
  RowMajorMatrixXf rows = randomDistanceRows (6, 999, 5);
  const int bins = 4, local_bins = 3;
  const float range = 2.5f, local_range = 0.75f;
  RowMajorMatrixXf expected (rows.rows (), bins + local_bins);
  for (Eigen::Index i = 0; i < rows.rows (); ++i)
  {
    const auto global = plainHistogram (rows, i, bins, range, std::numeric_limits<float>::infinity ());
    const auto local = plainHistogram (rows, i, local_bins, local_range, local_range);
    for (int b = 0; b < bins; ++b)
      expected (i, b) = global[b];
    for (int b = 0; b < local_bins; ++b)
      expected (i, bins + b) = local[b];
  }
  for (const unsigned int threads : {1u, 2u, 3u, 0u})
    EXPECT_TRUE (surfaceAndLocalHistograms (rows, bins, range, local_bins, local_range, threads) == expected)
        << threads << " threads";
  // A row with nothing below the local range, bad bin counts and ranges give no signature.
  rows.row (2).setConstant (1.f);
  EXPECT_EQ (surfaceAndLocalHistograms (rows, bins, range, local_bins, local_range).size (), 0);
  EXPECT_EQ (surfaceAndLocalHistograms (rows, bins, range, local_bins, 2.f).cols (), bins + local_bins);
  EXPECT_EQ (surfaceAndLocalHistograms (rows, bins, range, 0, 2.f).size (), 0);
  EXPECT_EQ (surfaceAndLocalHistograms (rows, bins, -1.f, local_bins, 2.f).size (), 0);
  rows (0, 0) = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_EQ (surfaceAndLocalHistograms (rows, bins, range, local_bins, 2.f).size (), 0);
}

TEST (GDMHistograms, CentralityClassesSplitTheDistanceBins)
{
  const float inf = std::numeric_limits<float>::infinity ();
  RowMajorMatrixXf rows (2, 5);
  rows << 0.f, 1.f, 3.f, 5.f, inf, 1.f, 0.f, 1.5f, 6.f, inf;
  // Centralities (column means) 0.5, 0.5, 2.25, 5.5: the cut between 2 classes is the one of
  // rank 2, 2.25, so the first two points are class 0 and the others class 1; the last column
  // is unreachable. 2 distance bins over [0, 4]: below 2 → bin 0, else bin 1. Column b·2 + c.
  RowMajorMatrixXf expected (2, 4);
  expected << 0.5f, 0.f, 0.f, 0.5f, 0.5f, 0.25f, 0.f, 0.25f;
  EXPECT_TRUE (centralityHistograms (rows, 2, 4.f, 2) == expected) << centralityHistograms (rows, 2, 4.f, 2);
  // One class is the plain surface histogram.
  EXPECT_TRUE (centralityHistograms (rows, 2, 4.f, 1) == surfaceHistograms (rows, 2, 4.f));
  EXPECT_EQ (centralityHistograms (rows, 2, 4.f, 0).size (), 0);
  EXPECT_EQ (centralityHistograms (rows, 2, 0.f, 2).size (), 0);
  RowMajorMatrixXf bad = rows;
  bad (0, 0) = -1.f;
  EXPECT_EQ (centralityHistograms (bad, 2, 4.f, 2).size (), 0);
}

TEST (GDMHistograms, NormalisedSpectrumOfClosedForms)
{
  // The distances of an equilateral triangle: eigenvalues 2, −1, −1, magnitudes summing to 4.
  Eigen::MatrixXf triangle = Eigen::MatrixXf::Ones (3, 3) - Eigen::MatrixXf::Identity (3, 3);
  const Eigen::RowVectorXf spectrum = gdmSpectrum (triangle, 3);
  ASSERT_EQ (spectrum.size (), 3);
  EXPECT_NEAR (spectrum[0], 0.5f, 1e-6f);
  EXPECT_NEAR (spectrum[1], 0.25f, 1e-6f);
  EXPECT_NEAR (spectrum[2], 0.25f, 1e-6f);
  EXPECT_TRUE (gdmSpectrum (7.5f * triangle, 2).isApprox (spectrum.head (2), 1e-6f));
  EXPECT_TRUE (gdmSpectrum (Eigen::MatrixXf::Zero (3, 3), 2).isZero ());
  EXPECT_EQ (gdmSpectrum (triangle, 0).size (), 0);
  EXPECT_EQ (gdmSpectrum (triangle, 4).size (), 0);
  triangle (0, 1) = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_EQ (gdmSpectrum (triangle, 2).size (), 0);
}

TEST (GDMHistograms, AllZeroDistancesFillTheFirstBin)
{
  const RowMajorMatrixXf h = gdmHistograms (Eigen::MatrixXf::Zero (3, 3), 4);
  ASSERT_EQ (h.rows (), 3);
  EXPECT_TRUE (h.col (0).isOnes ());
  EXPECT_TRUE (h.rightCols (3).isZero ());
}

TEST (GDMHistograms, RejectsInvalidInput)
{
  EXPECT_EQ (gdmHistograms (Eigen::MatrixXf::Ones (3, 3), 0).size (), 0);
  EXPECT_EQ (gdmHistograms (Eigen::MatrixXf::Zero (1, 1), 4).size (), 0);
  EXPECT_EQ (gdmHistograms (Eigen::MatrixXf::Zero (2, 3), 4).size (), 0);
  Eigen::MatrixXf bad = Eigen::MatrixXf::Ones (3, 3);
  bad (0, 1) = -1.f;
  EXPECT_EQ (gdmHistograms (bad, 4).size (), 0);
  bad (0, 1) = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_EQ (gdmHistograms (bad, 4).size (), 0);
}

TEST (GDMHistogramSignature, OutputsNHistogramsOfBBinsSummingToOne)
{
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, GDMHistogram<32>> signature;
  SignatureParameters paper = paperSignatureParameters ();
  paper.bins = 32;
  signature.setParameters (paper);
  signature.setInputCloud (ellipsoid ());
  signature.setInputNormals (ellipsoid ());
  signature.setNumberOfReferencePoints (40);
  pcl::PointCloud<GDMHistogram<32>> output;
  signature.compute (output);
  ASSERT_EQ (output.size (), 40u);
  EXPECT_EQ (output.width, 40u);
  EXPECT_EQ (output.height, 1u);
  EXPECT_TRUE (output.is_dense);
  const RowMajorMatrixXf rows = toSignatureMatrix (output);
  EXPECT_EQ (rows.cols (), 32);
  for (Eigen::Index i = 0; i < rows.rows (); ++i)
    EXPECT_NEAR (rows.row (i).sum (), 1.f, 1e-5f) << "row " << i;
  // The maximum of the GDM falls in the last bin of its row.
  Eigen::Index row, col;
  signature.getGeodesicDistanceMatrix ().maxCoeff (&row, &col);
  EXPECT_GT (rows (row, 31), 0.f);

  const std::vector<pcl::index_t> &references = signature.getReferenceIndices ();
  EXPECT_EQ (references.size (), 40u);
  EXPECT_EQ (std::set<pcl::index_t> (references.begin (), references.end ()).size (), 40u);
  const Eigen::MatrixXf &gdm = signature.getGeodesicDistanceMatrix ();
  EXPECT_TRUE (gdm == gdm.transpose ());
  EXPECT_TRUE (gdm.diagonal ().isZero ());
}

TEST (GDMHistogramSignature, FeatureAndPipelineGiveTheSameSignature)
{
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    const SignatureParameters parameters = smallSignature (method);
    GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, GDMHistogram<16>> feature;
    feature.setParameters (paperSignatureParameters ());
    feature.setInputCloud (ellipsoid ());
    feature.setInputNormals (ellipsoid ());
    feature.setNumberOfReferencePoints (parameters.reference_points);
    feature.setSamplingMethod (method);
    feature.setSeed (parameters.seed);
    pcl::PointCloud<GDMHistogram<16>> output;
    feature.compute (output);

    const SignatureResult pipeline = signatureOf (ellipsoid (), parameters);
    EXPECT_TRUE (toSignatureMatrix (output) == pipeline.signature);
    EXPECT_EQ (feature.getReferenceIndices (), pipeline.reference_indices);
    EXPECT_GT (pipeline.graph_edges, 0u);
    EXPECT_EQ (pipeline.dropped_vertices, 0u);
  }
}

TEST (GDMHistogramSignature, SeparateNormalsGiveTheSameSignature)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr points (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  for (const auto &s : *ellipsoid ())
  {
    points->push_back (pcl::PointXYZ (s.x, s.y, s.z));
    normals->push_back (pcl::Normal (s.normal_x, s.normal_y, s.normal_z));
  }
  GDMHistogramSignature<pcl::PointXYZ, pcl::Normal, GDMHistogram<16>> feature;
  feature.setParameters (paperSignatureParameters ());
  feature.setInputCloud (points);
  feature.setInputNormals (normals);
  feature.setNumberOfReferencePoints (smallSignature ().reference_points);
  pcl::PointCloud<GDMHistogram<16>> output;
  feature.compute (output);
  EXPECT_TRUE (toSignatureMatrix (output) == signatureOf (ellipsoid (), smallSignature ()).signature);
}

// The Feature of a precompiled oriented point type other than PointNormal, on the ellipsoid's
// points and normals: the same rows as PointNormal's.
template <typename PointT>
RowMajorMatrixXf
signatureOfPointType ()
{
  const auto cloud = std::make_shared<pcl::PointCloud<PointT>> ();
  pcl::copyPointCloud (*ellipsoid (), *cloud);
  GDMHistogramSignature<PointT, PointT> feature;
  feature.setInputCloud (cloud);
  feature.setInputNormals (cloud);
  feature.setNumberOfReferencePoints (smallSignature ().reference_points);
  pcl::PointCloud<GDMHistogram<kDefaultSignatureColumns>> output;
  feature.compute (output);
  return toSignatureMatrix (output);
}

TEST (GDMHistogramSignature, PrecompiledOrientedPointTypesGiveTheSameSignature)
{
  SignatureParameters parameters;
  parameters.reference_points = smallSignature ().reference_points;
  const RowMajorMatrixXf expected = signatureOf (ellipsoid (), parameters).signature;
  ASSERT_EQ (expected.rows (), parameters.reference_points);
  for (const RowMajorMatrixXf &rows :
       {signatureOfPointType<pcl::PointXYZRGBNormal> (), signatureOfPointType<pcl::PointXYZINormal> ()})
  {
    ASSERT_EQ (rows.rows (), expected.rows ());
    ASSERT_EQ (rows.cols (), expected.cols ());
    EXPECT_TRUE (rows == expected);
  }
}

TEST (GDMHistogramSignature, SameBitsForAnyThreadCount)
{
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    SignatureParameters parameters = smallSignature (method);
    parameters.threads = 1;
    const SignatureResult one = signatureOf (ellipsoid (), parameters);
    parameters.threads = 2;
    const SignatureResult two = signatureOf (ellipsoid (), parameters);
    EXPECT_TRUE (one.signature == two.signature);
    EXPECT_TRUE (one.gdm == two.gdm);
    EXPECT_EQ (one.reference_indices, two.reference_indices);
  }
}

TEST (GDMHistogramSignature, InvariantToScalingByTwoExactly)
{
  // Multiplying by 2 is exact in floating point, and so is every later step: the k-d tree
  // splits, the square roots, the path sums, and the normalisation.
  Cloud::Ptr doubled (new Cloud (*ellipsoid ()));
  for (auto &p : *doubled)
    p.getVector3fMap () *= 2.f;
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    const SignatureResult original = signatureOf (ellipsoid (), smallSignature (method));
    const SignatureResult scaled = signatureOf (doubled, smallSignature (method));
    EXPECT_EQ (scaled.reference_indices, original.reference_indices);
    EXPECT_TRUE (scaled.gdm == 2.f * original.gdm);
    EXPECT_TRUE (scaled.signature == original.signature);
  }
}

TEST (GDMHistogramSignature, InvariantToRigidMotionAndScale)
{
  // A rotation, a translation and a scale of 3.7 change the round-off of every distance, so a
  // GDM entry sitting on a bin boundary may move to the neighbouring bin: each histogram may
  // differ by at most two such moves (L1 4/(N−1)), and the GDM agrees to float precision.
  Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
  motion.translate (Eigen::Vector3f (5.f, -3.f, 2.f));
  motion.rotate (Eigen::AngleAxisf (0.7f, Eigen::Vector3f (1.f, 2.f, 3.f).normalized ()));
  motion.scale (3.7f);
  Cloud::Ptr moved (new Cloud);
  pcl::transformPointCloudWithNormals (*ellipsoid (), *moved, motion);
  for (const SamplingMethod method : {SamplingMethod::FARTHEST_POINT, SamplingMethod::UNIFORM})
  {
    const SignatureParameters parameters = smallSignature (method);
    const SignatureResult original = signatureOf (ellipsoid (), parameters);
    const SignatureResult transformed = signatureOf (moved, parameters);
    ASSERT_EQ (transformed.reference_indices, original.reference_indices);
    EXPECT_TRUE (transformed.gdm.isApprox (3.7f * original.gdm, 1e-4f));
    const float one_move = 2.f / static_cast<float> (parameters.reference_points - 1);
    EXPECT_LE (largestRowDifference (transformed.signature, original.signature), 2.f * one_move + 1e-5f);
  }
}

TEST (GDMHistogramSignature, IndicesSelectTheShape)
{
  // The first half of the points is a shape of its own; reference indices are cloud indices.
  pcl::IndicesPtr first_half (new pcl::Indices);
  Cloud::Ptr half (new Cloud);
  for (pcl::index_t i = 0; i < 2000; ++i)
  {
    first_half->push_back (i);
    half->push_back ((*ellipsoid ())[i]);
  }
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, GDMHistogram<16>> feature;
  feature.setParameters (paperSignatureParameters ());
  feature.setInputCloud (ellipsoid ());
  feature.setInputNormals (ellipsoid ());
  feature.setIndices (first_half);
  feature.setNumberOfReferencePoints (smallSignature ().reference_points);
  pcl::PointCloud<GDMHistogram<16>> output;
  feature.compute (output);
  const SignatureResult expected = signatureOf (half, smallSignature ());
  EXPECT_TRUE (toSignatureMatrix (output) == expected.signature);
  EXPECT_EQ (feature.getReferenceIndices (), expected.reference_indices);
}

TEST (GDMHistogramSignature, ErrorsGiveAnEmptyOutput)
{
  const auto expectEmpty = [] (auto &feature) {
    pcl::PointCloud<typename std::remove_reference_t<decltype (feature)>::PointCloudOut::PointType> output;
    output.resize (3);
    output.is_dense = true;
    feature.compute (output);
    EXPECT_EQ (output.size (), 0u);
    EXPECT_EQ (output.width, 0u);
    EXPECT_FALSE (output.is_dense);
    EXPECT_TRUE (feature.getReferenceIndices ().empty ());
  };
  {
    GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal> empty;
    empty.setInputCloud (Cloud::Ptr (new Cloud));
    empty.setInputNormals (Cloud::Ptr (new Cloud));
    expectEmpty (empty);
  }
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal> feature;
  feature.setInputCloud (ellipsoid ());
  expectEmpty (feature); // no normals
  feature.setInputNormals (ellipsoid ());
  feature.setNumberOfReferencePoints (4001);
  expectEmpty (feature); // more reference points than points
  feature.setNumberOfReferencePoints (1);
  expectEmpty (feature); // one point has no histogram
  feature.setNumberOfReferencePoints (8);
  feature.setRadiusSearch (0.1);
  expectEmpty (feature); // a global descriptor has no radius
  feature.setRadiusSearch (0.0);
  feature.setSearchSurface (sampleEllipsoid (4000, 22));
  expectEmpty (feature);
  // The default rows do not fit 16 values: refused, not cut.
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, GDMHistogram<16>> narrow;
  narrow.setInputCloud (ellipsoid ());
  narrow.setInputNormals (ellipsoid ());
  expectEmpty (narrow);
}

TEST (SignaturePipeline, ReportsErrorsInOneLine)
{
  const auto failure = [] (const Cloud::ConstPtr &surface, const SignatureParameters &parameters) {
    SignatureResult result;
    std::string error;
    EXPECT_FALSE (computeSignature (surface, parameters, result, error));
    EXPECT_FALSE (error.empty ());
    EXPECT_EQ (error.find ('\n'), std::string::npos);
    return error;
  };
  EXPECT_NE (failure (nullptr, {}).find ("no points"), std::string::npos);
  EXPECT_NE (failure (Cloud::Ptr (new Cloud), {}).find ("no points"), std::string::npos);
  SignatureParameters parameters = smallSignature ();
  parameters.k = 4000;
  EXPECT_NE (failure (ellipsoid (), parameters).find ("k = 4000"), std::string::npos);
  parameters = smallSignature ();
  parameters.bins = 0;
  EXPECT_NE (failure (ellipsoid (), parameters).find ("bin"), std::string::npos);
  parameters = smallSignature ();
  parameters.reference_points = 1;
  EXPECT_NE (failure (ellipsoid (), parameters).find ("reference points"), std::string::npos);
  parameters.reference_points = 4000;
  parameters.max_normal_angle = 1e-6f; // no edge passes: every point is its own component
  EXPECT_NE (failure (ellipsoid (), parameters).find ("largest connected part"), std::string::npos);
  parameters = smallSignature ();
  parameters.threads = -1;
  EXPECT_NE (failure (ellipsoid (), parameters).find ("threads"), std::string::npos);
}

TEST (SignaturePipeline, RunTimeBinCountAndStageTimes)
{
  SignatureParameters parameters = smallSignature ();
  parameters.bins = 12; // not a registered point type: the pipeline works at run time
  const SignatureResult result = signatureOf (ellipsoid (), parameters);
  EXPECT_EQ (result.signature.rows (), parameters.reference_points);
  EXPECT_EQ (result.signature.cols (), 12);
  EXPECT_GT (result.esig_seconds, 0.0);
  EXPECT_GT (result.fps_seconds, 0.0);
  EXPECT_GE (result.histogram_seconds, 0.0);
}

namespace
{
/** δh between two signatures. */
double
dissimilarity (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y)
{
  SignatureMatch match;
  std::string error;
  EXPECT_TRUE (matchSignatures (x, y, match, error)) << error;
  return match.dissimilarity;
}
} // namespace

TEST (SignaturePipeline, CloudsUpToTheMaximumAreNotThinned)
{
  SignatureParameters parameters = smallSignature ();
  parameters.max_graph_points = 4000; // the ellipsoid's size
  const SignatureResult at_maximum = signatureOf (ellipsoid (), parameters);
  parameters.max_graph_points = 0;
  const SignatureResult never = signatureOf (ellipsoid (), parameters);
  EXPECT_EQ (at_maximum.graph_vertices, 4000u);
  EXPECT_TRUE (at_maximum.signature == never.signature);
  EXPECT_TRUE (at_maximum.gdm == never.gdm);
  EXPECT_EQ (SignatureParameters ().max_graph_points, kDefaultMaxGraphPoints);
}

TEST (SignaturePipeline, LargerCloudsAreThinnedBeforeTheGraph)
{
  // The thinned signature is the signature of the PoissonDiskThinning subset, with cloud indices.
  SignatureParameters parameters = smallSignature ();
  parameters.max_graph_points = 1500;
  const SignatureResult thinned = signatureOf (ellipsoid (), parameters);
  EXPECT_LE (thinned.graph_vertices, 1500u);
  EXPECT_GE (thinned.graph_vertices, 1350u);

  PoissonDiskThinning<pcl::PointNormal> thinning;
  thinning.setInputCloud (ellipsoid ());
  thinning.setMaxPoints (1500);
  const pcl::IndicesPtr subset (new pcl::Indices);
  thinning.filter (*subset);
  ASSERT_FALSE (subset->empty ());
  parameters.max_graph_points = 0;
  SignatureResult expected;
  std::string error;
  ASSERT_TRUE ((computeSignatureStages<pcl::PointNormal, pcl::PointNormal> (ellipsoid (), subset, ellipsoid (), nullptr,
                                                                            parameters, expected, error)));
  EXPECT_TRUE (thinned.signature == expected.signature);
  EXPECT_TRUE (thinned.gdm == expected.gdm);
  EXPECT_EQ (thinned.reference_indices, expected.reference_indices);
  for (const pcl::index_t r : thinned.reference_indices)
    EXPECT_TRUE (std::binary_search (subset->begin (), subset->end (), r)) << r;

  // The Feature thins the same way.
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, GDMHistogram<16>> feature;
  feature.setParameters (paperSignatureParameters ());
  feature.setInputCloud (ellipsoid ());
  feature.setInputNormals (ellipsoid ());
  feature.setNumberOfReferencePoints (parameters.reference_points);
  feature.setMaxGraphPoints (1500);
  EXPECT_EQ (feature.getMaxGraphPoints (), 1500u);
  pcl::PointCloud<GDMHistogram<16>> output;
  feature.compute (output);
  EXPECT_TRUE (toSignatureMatrix (output) == thinned.signature);
}

TEST (SignaturePipeline, ThinningChangesTheSignatureLessThanResampling)
{
  // A 16000-point sample thinned to 4000 against the sample itself, compared with drawing the
  // surface again, with 16000 or with 4000 points: thinning must not move the signature farther
  // than resampling does (measured: δh 1.73 against 1.84 and 1.76).
  const Cloud::Ptr dense = sampleEllipsoid (16000, 31), other = sampleEllipsoid (16000, 32);
  SignatureParameters parameters = smallSignature ();
  parameters.max_graph_points = 0;
  const SignatureResult full = signatureOf (dense, parameters), resampled = signatureOf (other, parameters);
  parameters.max_graph_points = 4000;
  const SignatureResult thinned = signatureOf (dense, parameters);
  const double thinning_change = dissimilarity (full.signature, thinned.signature);
  const double resampling_change = dissimilarity (full.signature, resampled.signature);
  parameters.max_graph_points = 0;
  const double sparse_change =
      dissimilarity (full.signature, signatureOf (sampleEllipsoid (4000, 33), parameters).signature);
  std::cout << "δh to the full sample: thinned " << thinning_change << ", resampled " << resampling_change
            << ", resampled sparsely " << sparse_change << "\n";
  EXPECT_LT (thinning_change, resampling_change);
  EXPECT_LT (thinning_change, sparse_change);
}

TEST (SignaturePipeline, ThinnedSignaturesAreTheSameForAnyThreadCount)
{
  SignatureParameters parameters = smallSignature ();
  parameters.max_graph_points = 2000;
  parameters.threads = 1;
  const SignatureResult one = signatureOf (ellipsoid (), parameters);
  for (const int threads : {2, 3})
  {
    parameters.threads = threads;
    const SignatureResult more = signatureOf (ellipsoid (), parameters);
    EXPECT_TRUE (one.signature == more.signature) << threads << " threads";
    EXPECT_TRUE (one.gdm == more.gdm) << threads << " threads";
    EXPECT_EQ (one.reference_indices, more.reference_indices) << threads << " threads";
  }
}

TEST (SignaturePipeline, RejectsAGraphSmallerThanTheReferencePoints)
{
  SignatureParameters parameters = smallSignature ();
  parameters.max_graph_points = 47; // N = 48
  SignatureResult result;
  std::string error;
  EXPECT_FALSE (computeSignature (ellipsoid (), parameters, result, error));
  EXPECT_NE (error.find ("graph_points = 47"), std::string::npos) << error;
}

TEST (SignaturePipeline, PaperParametersGiveThePaperHistograms)
{
  const SignatureParameters paper = paperSignatureParameters ();
  EXPECT_EQ (paper.histogram_source, HistogramSource::REFERENCE_POINTS);
  EXPECT_EQ (paper.histogram_range, HistogramRange::MAXIMUM);
  const SignatureResult result = signatureOf (ellipsoid (), smallSignature ());
  EXPECT_TRUE (result.signature == gdmHistograms (normaliseGDM (result.gdm), 16));
}

TEST (SignaturePipeline, SurfaceVariantCountsTheDistancesToEveryPoint)
{
  // The surface variant against a brute-force count: the eSIG, the reference points with their
  // full distance rows, bins over [0, 3 × mean off-diagonal GDM entry] (the mean in double), and
  // local bins over [0, mean / 2].
  SignatureParameters parameters = smallSignature ();
  parameters.histogram_source = HistogramSource::SURFACE;
  parameters.histogram_range = HistogramRange::MEAN;
  parameters.local_bins = 8;
  const SignatureResult result = signatureOf (ellipsoid (), parameters);
  ASSERT_EQ (result.signature.rows (), 48);
  ASSERT_EQ (result.signature.cols (), 16 + 8);

  ESIGEstimation<pcl::PointNormal, pcl::PointNormal> esig;
  esig.setInputCloud (ellipsoid ());
  esig.setInputNormals (ellipsoid ());
  esig.setMaxNormalAngle (parameters.max_normal_angle);
  const auto graph = std::make_shared<GeodesicGraph> ();
  ASSERT_TRUE (esig.compute (*graph));
  GeodesicFPS fps;
  fps.setInputGraph (graph);
  fps.setNumberOfReferencePoints (48);
  std::vector<pcl::index_t> references;
  Eigen::MatrixXf gdm;
  RowMajorMatrixXf surface;
  ASSERT_TRUE (fps.compute (references, gdm, surface));
  ASSERT_EQ (references, result.reference_indices);
  double sum = 0.0;
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 48; ++j)
      sum += gdm (i, j);
  const double mean = sum / (48.0 * 47.0);
  for (int i = 0; i < 48; ++i)
  {
    std::vector<double> global (16, 0.0), local (8, 0.0);
    double below_mean = 0.0, reached = 0.0;
    for (Eigen::Index v = 0; v < surface.cols (); ++v)
    {
      const double d = surface (i, v);
      if (!std::isfinite (d))
        continue;
      reached += 1.0;
      global[std::min (15, static_cast<int> (std::floor (d / (3.0 * mean) * 16.0)))] += 1.0;
      if (d < 0.5 * mean)
      {
        local[static_cast<int> (std::floor (d / (0.5 * mean) * 8.0))] += 1.0;
        below_mean += 1.0;
      }
    }
    for (int b = 0; b < 16; ++b)
      EXPECT_NEAR (result.signature (i, b), global[b] / reached, 1e-3) << i << ", " << b;
    for (int b = 0; b < 8; ++b)
      EXPECT_NEAR (result.signature (i, 16 + b), local[b] / below_mean, 1e-3) << i << ", local " << b;
  }
}

TEST (SignaturePipeline, SurfaceVariantIsInvariantToRigidMotionAndScale)
{
  SignatureParameters parameters = smallSignature ();
  parameters.histogram_source = HistogramSource::SURFACE;
  parameters.histogram_range = HistogramRange::MEAN;
  parameters.local_bins = 8;
  parameters.centrality_classes = 3;
  // Scaling by 2 is exact: the same bits.
  Cloud::Ptr doubled (new Cloud (*ellipsoid ()));
  for (auto &p : *doubled)
    p.getVector3fMap () *= 2.f;
  const SignatureResult original = signatureOf (ellipsoid (), parameters);
  EXPECT_TRUE (signatureOf (doubled, parameters).signature == original.signature);
  // Any other motion and scale moves at most the few distances that sit on a bin boundary: here
  // at most 10 of the 4000 per row (L1 0.005).
  Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
  motion.translate (Eigen::Vector3f (5.f, -3.f, 2.f));
  motion.rotate (Eigen::AngleAxisf (0.7f, Eigen::Vector3f (1.f, 2.f, 3.f).normalized ()));
  motion.scale (3.7f);
  Cloud::Ptr moved (new Cloud);
  pcl::transformPointCloudWithNormals (*ellipsoid (), *moved, motion);
  const SignatureResult transformed = signatureOf (moved, parameters);
  ASSERT_EQ (transformed.reference_indices, original.reference_indices);
  ASSERT_EQ (transformed.signature.cols (), 16 * 3 + 8);
  EXPECT_LE (largestRowDifference (transformed.signature.leftCols (48), original.signature.leftCols (48)), 0.005f);
  EXPECT_LE (largestRowDifference (transformed.signature.rightCols (8), original.signature.rightCols (8)), 0.005f);
}

TEST (SignaturePipeline, SpectrumIsAppendedToEveryRow)
{
  SignatureParameters parameters = smallSignature ();
  parameters.histogram_source = HistogramSource::SURFACE;
  parameters.histogram_range = HistogramRange::MEAN;
  parameters.spectrum_values = 6;
  const SignatureResult result = signatureOf (ellipsoid (), parameters);
  ASSERT_EQ (result.signature.cols (), 16 + 6);
  const Eigen::RowVectorXf spectrum = gdmSpectrum (result.gdm, 6);
  for (Eigen::Index i = 0; i < result.signature.rows (); ++i)
    EXPECT_TRUE (result.signature.row (i).tail (6) == spectrum) << i;
  parameters.spectrum_values = 0;
  EXPECT_TRUE (signatureOf (ellipsoid (), parameters).signature == result.signature.leftCols (16));
}

TEST (SignaturePipeline, LocalBinsAndCentralityNeedTheSurfaceVariant)
{
  SignatureParameters parameters = smallSignature ();
  parameters.local_bins = 4;
  SignatureResult result;
  std::string error;
  EXPECT_FALSE (computeSignature (ellipsoid (), parameters, result, error));
  EXPECT_NE (error.find ("local_bins = 4"), std::string::npos) << error;
  parameters.local_bins = 0;
  parameters.centrality_classes = 2;
  EXPECT_FALSE (computeSignature (ellipsoid (), parameters, result, error));
  EXPECT_NE (error.find ("centrality = 2"), std::string::npos) << error;
  parameters.centrality_classes = 0;
  parameters.spectrum_values = 3;
  EXPECT_FALSE (computeSignature (ellipsoid (), parameters, result, error));
  EXPECT_NE (error.find ("spectrum = 3"), std::string::npos) << error;
}

TEST (GDMHistogramSignature, DefaultsAreThePipelinesAndTheApps)
{
  // The apps' defaults are SignatureParameters' (test_signature_option_parsing), so the Feature
  // without a setter computes what `pcl_isomatch_signature -method gdm` computes.
  GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal> feature;
  EXPECT_EQ (describeSignatureParameters (feature.getParameters ()), describeSignatureParameters ({}));
  feature.setInputCloud (ellipsoid ());
  feature.setInputNormals (ellipsoid ());
  pcl::PointCloud<GDMHistogram<kDefaultSignatureColumns>> output;
  feature.compute (output);
  const SignatureResult pipeline = signatureOf (ellipsoid (), SignatureParameters ());
  ASSERT_EQ (pipeline.signature.cols (), kDefaultSignatureColumns);
  EXPECT_TRUE (toSignatureMatrix (output) == pipeline.signature);
  EXPECT_EQ (feature.getReferenceIndices (), pipeline.reference_indices);
}
