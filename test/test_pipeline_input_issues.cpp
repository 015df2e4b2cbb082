// computeSignature on clouds that loadSurface would have cleaned or refused, as a C++ caller who
// builds the cloud itself may pass them: non-finite and coincident points, extreme scales, too
// few points. Each is either refused with one error line (and nothing on stderr) or handled by
// the documented fallback, whose result is that of the clean cloud.
#include <pcl_isomatch/signature_pipeline.h>

#include "sampled_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
using Cloud = pcl::PointCloud<pcl::PointNormal>;

pcl::isomatch::SignatureParameters
smallSignature ()
{
  pcl::isomatch::SignatureParameters parameters;
  parameters.reference_points = 16;
  parameters.threads = 1;
  return parameters;
}

// Runs computeSignature and returns what it printed on stderr.
std::string
computeCapturingStderr (const Cloud::ConstPtr &cloud, const pcl::isomatch::SignatureParameters &parameters,
                        bool &computed, pcl::isomatch::SignatureResult &result, std::string &error)
{
  ::testing::internal::CaptureStderr ();
  computed = pcl::isomatch::computeSignature (cloud, parameters, result, error);
  return ::testing::internal::GetCapturedStderr ();
}

// computeSignature refuses \a cloud with one line that contains \a expected and prints nothing.
void
expectRefusedOnce (const Cloud::ConstPtr &cloud, const pcl::isomatch::SignatureParameters &parameters,
                   const std::string &expected)
{
  pcl::isomatch::SignatureResult result;
  std::string error;
  bool computed = true;
  const std::string printed = computeCapturingStderr (cloud, parameters, computed, result, error);
  EXPECT_FALSE (computed) << expected;
  EXPECT_NE (error.find (expected), std::string::npos) << error;
  EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
  EXPECT_EQ (printed, "") << expected;
}

void
expectSameSignature (const pcl::isomatch::SignatureResult &result, const pcl::isomatch::SignatureResult &expected)
{
  EXPECT_EQ (result.reference_indices, expected.reference_indices);
  ASSERT_EQ (result.signature.rows (), expected.signature.rows ());
  ASSERT_EQ (result.signature.cols (), expected.signature.cols ());
  EXPECT_TRUE ((result.signature.array () == expected.signature.array ()).all ());
}

TEST (PipelineInputIssues, CoincidentPointsAreRefused)
{
  Cloud::Ptr cloud = sampled_surfaces::sampleSphere (500, 1);
  for (auto &p : *cloud)
    p.getVector3fMap () = Eigen::Vector3f (1.f, 2.f, 3.f);
  expectRefusedOnce (cloud, smallSignature (), "all 500 usable points of the surface coincide");
}

// The fallback for coincident points: the first of each position stays, with its normal. Copies
// appended after the clean cloud therefore change nothing, however many and whatever their
// normals; a pile of thousands of copies would otherwise join each other pairwise.
TEST (PipelineInputIssues, CopiesOfAPointAreMergedIntoTheFirst)
{
  const Cloud::Ptr clean = sampled_surfaces::sampleSphere (1500, 2);
  pcl::isomatch::SignatureResult expected;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::computeSignature (clean, smallSignature (), expected, error)) << error;

  Cloud::Ptr copies (new Cloud (*clean));
  for (std::size_t i = 0; i < clean->size (); i += 3)
  {
    pcl::PointNormal copy = (*clean)[i];
    copy.getNormalVector3fMap () = -copy.getNormalVector3fMap ().unitOrthogonal ();
    copies->push_back (copy);
  }
  for (int pile = 0; pile < 3000; ++pile)
    copies->push_back ((*clean)[7]);
  pcl::isomatch::SignatureResult result;
  ASSERT_TRUE (pcl::isomatch::computeSignature (copies, smallSignature (), result, error)) << error;
  EXPECT_EQ (result.graph_vertices, clean->size ());
  expectSameSignature (result, expected);
}

TEST (PipelineInputIssues, FewerDistinctPointsThanNAreRefused)
{
  // 40 copies of each of 10 points of a sphere: 400 points, 10 places.
  const Cloud::Ptr ten = sampled_surfaces::sampleSphere (10, 3);
  Cloud::Ptr cloud (new Cloud);
  for (int copy = 0; copy < 40; ++copy)
    for (const auto &p : *ten)
      cloud->push_back (p);
  expectRefusedOnce (cloud, smallSignature (),
                     "only 10 distinct points with finite coordinates and normals "
                     "(of 400), fewer than the 16 reference points");
  pcl::isomatch::SignatureParameters few = smallSignature ();
  few.reference_points = 4;
  few.spectrum_values = 4;
  few.k = 12;
  expectRefusedOnce (cloud, few, "not more than k = 12");
}

// Points with NaN or infinite coordinates are left out before the graph is built; the signature
// is that of the finite points, and the reference indices still name points of the input.
TEST (PipelineInputIssues, NonFinitePointsAreLeftOut)
{
  const Cloud::Ptr clean = sampled_surfaces::sampleSphere (1500, 4);
  pcl::isomatch::SignatureResult expected;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::computeSignature (clean, smallSignature (), expected, error)) << error;

  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const float inf = std::numeric_limits<float>::infinity ();
  Cloud::Ptr dirty (new Cloud (*clean));
  for (int i = 0; i < 300; ++i)
  {
    pcl::PointNormal bad = (*clean)[i];
    (i % 2 == 0 ? bad.y : bad.z) = i % 3 == 0 ? nan : -inf;
    dirty->push_back (bad);
  }
  dirty->is_dense = false;
  pcl::isomatch::SignatureResult result;
  bool computed = false;
  const std::string printed = computeCapturingStderr (dirty, smallSignature (), computed, result, error);
  ASSERT_TRUE (computed) << error;
  EXPECT_EQ (printed, "");
  EXPECT_EQ (result.graph_vertices, clean->size ());
  EXPECT_EQ (result.dropped_vertices, 0u);
  expectSameSignature (result, expected);

  Cloud::Ptr none (new Cloud (*clean));
  for (auto &p : *none)
    p.x = nan;
  expectRefusedOnce (none, smallSignature (), "none of the surface's 1500 points has finite coordinates");
}

// A point whose normal is zero or not finite cannot be compared with its neighbours' normals:
// it is left out before the graph is built, as loadSurface leaves it out of a file.
TEST (PipelineInputIssues, PointsWithoutUsableNormalsAreLeftOut)
{
  const Cloud::Ptr clean = sampled_surfaces::sampleSphere (1500, 5);
  pcl::isomatch::SignatureResult expected;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::computeSignature (clean, smallSignature (), expected, error)) << error;

  Cloud::Ptr unoriented (new Cloud (*clean));
  for (int i = 0; i < 30; ++i)
  {
    pcl::PointNormal bad = (*clean)[i];
    bad.getVector3fMap () *= 1.01f; // a distinct position, just off the sphere
    if (i % 3 == 0)
      bad.getNormalVector3fMap ().setZero ();
    else
      (i % 3 == 1 ? bad.normal_x : bad.normal_z) = std::numeric_limits<float>::quiet_NaN ();
    unoriented->push_back (bad);
  }
  pcl::isomatch::SignatureResult result;
  bool computed = false;
  const std::string printed = computeCapturingStderr (unoriented, smallSignature (), computed, result, error);
  ASSERT_TRUE (computed) << error;
  EXPECT_EQ (printed, "");
  EXPECT_EQ (result.graph_vertices, clean->size ());
  expectSameSignature (result, expected);

  Cloud::Ptr none (new Cloud (*clean));
  for (auto &p : *none)
    p.getNormalVector3fMap ().setZero ();
  expectRefusedOnce (none, smallSignature (), "a finite, non-zero normal");
}

// The signature is scale invariant wherever float distances can measure the point spacing
// (scaling by 2⁻⁴⁰ or 2⁴⁰ is exact, so every bit must be the same); beyond the 1e-15 … 1e15
// units that loadSurface accepts, squared distances underflow or overflow and the cloud is refused.
TEST (PipelineInputIssues, ExtremeScalesGiveTheSameSignatureOrAnError)
{
  const Cloud::Ptr unit = sampled_surfaces::sampleSphere (2000, 1);
  pcl::isomatch::SignatureResult expected;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::computeSignature (unit, smallSignature (), expected, error)) << error;
  const auto scaled = [&] (float scale) {
    Cloud::Ptr cloud (new Cloud (*unit));
    for (auto &p : *cloud)
      p.getVector3fMap () *= scale;
    return cloud;
  };
  for (const int exponent : {-40, 40})
  {
    pcl::isomatch::SignatureResult result;
    ASSERT_TRUE (
        pcl::isomatch::computeSignature (scaled (std::ldexp (1.f, exponent)), smallSignature (), result, error))
        << error;
    expectSameSignature (result, expected);
  }
  for (const float scale : {1e-25f, 1e-17f, 1e17f, 1e20f})
    expectRefusedOnce (scaled (scale), smallSignature (), "rescale it");
}

TEST (PipelineInputIssues, FewerPointsThanNIsReportedOnce)
{
  expectRefusedOnce (sampled_surfaces::sampleSphere (12, 1), smallSignature (), "fewer than the 16 reference points");

  // Enough points, but in two parts that are each smaller than N.
  Cloud::Ptr parts = sampled_surfaces::sampleSphere (300, 6);
  const Cloud::Ptr second = sampled_surfaces::sampleSphere (300, 7);
  for (auto p : *second)
  {
    p.x += 5.f;
    parts->push_back (p);
  }
  pcl::isomatch::SignatureParameters many = smallSignature ();
  many.reference_points = 400;
  expectRefusedOnce (parts, many, "of the 600 points, fewer than the 400 reference points");
  expectRefusedOnce (parts, many, "the largest connected part of the surface graph has ");
}
} // namespace
