// End-to-end invariance of the dissimilarity (paper §5–§7): rigid motions, uniform scale and point
// order change nothing that matters, and an exact isometric bending stays far below the
// dissimilarity to another class.
#include <pcl_isomatch/retrieval/synthetic_shapes.h>
#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <pcl/common/transforms.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

namespace
{
using Cloud = pcl::PointCloud<pcl::PointNormal>;

// The sanitized build (PCL_ISOMATCH_SANITIZE=ON), several times slower, computes half the
// reference points; every other build runs the full size. The sampling density stays: on sparser
// samples the rolled sheets' δ jumps (measured with N = 64: 0.66 × the other class at 4000
// samples, 0.12 × at 7000).
constexpr int kSamples = 12000;
#ifdef PCL_ISOMATCH_SANITIZED_BUILD
constexpr int kReferencePoints = 64;
#else
constexpr int kReferencePoints = 128;
#endif

const std::vector<pcl::isomatch::SyntheticShape> &
collection ()
{
  static const auto shapes = [] {
    std::vector<pcl::isomatch::SyntheticShape> made;
    std::string error;
    EXPECT_TRUE (pcl::isomatch::makeSyntheticCollection ({}, made, error)) << error;
    return made;
  }();
  return shapes;
}

const pcl::isomatch::SyntheticShape &
shape (const std::string &name)
{
  for (const auto &s : collection ())
    if (s.name == name)
      return s;
  throw std::runtime_error ("no synthetic shape " + name);
}

Cloud::Ptr
sample (const std::string &name)
{
  pcl::isomatch::SurfelSampling sampler;
  sampler.setInputMesh (pcl::PolygonMesh::ConstPtr (new pcl::PolygonMesh (shape (name).mesh)));
  sampler.setNumberOfSamples (kSamples);
  Cloud::Ptr cloud (new Cloud);
  EXPECT_TRUE (sampler.compute (*cloud));
  return cloud;
}

/** The variants every test checks: the paper's method and the default (surface histograms). */
const std::map<std::string, pcl::isomatch::SignatureParameters> &
variants ()
{
  static const std::map<std::string, pcl::isomatch::SignatureParameters> all = {
      {"paper", pcl::isomatch::paperSignatureParameters ()}, {"default", pcl::isomatch::SignatureParameters ()}};
  return all;
}

pcl::isomatch::RowMajorMatrixXf
signatureOf (const Cloud::ConstPtr &cloud, const std::string &variant)
{
  pcl::isomatch::SignatureParameters parameters = variants ().at (variant);
  parameters.reference_points = kReferencePoints;
  pcl::isomatch::SignatureResult result;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::computeSignature (cloud, parameters, result, error)) << error;
  return result.signature;
}

double
dissimilarity (const pcl::isomatch::RowMajorMatrixXf &x, const pcl::isomatch::RowMajorMatrixXf &y)
{
  pcl::isomatch::SignatureMatch match;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::matchSignatures (x, y, match, error)) << error;
  return match.dissimilarity;
}

// The smallest dissimilarity from the flat sheet to any shape of another class: the scale against
// which "≈ 0" and "far below" are judged.
double
nearestOtherClass (const pcl::isomatch::RowMajorMatrixXf &sheet, const std::string &variant)
{
  double nearest = std::numeric_limits<double>::infinity ();
  for (const char *other : {"strip0", "tube0", "star0", "figure0", "quadruped0"})
    nearest = std::min (nearest, dissimilarity (sheet, signatureOf (sample (other), variant)));
  return nearest;
}

class Invariance : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite ()
  {
    flat_ = sample ("sheet0");
    for (const auto &variant : variants ())
    {
      flat_signature_[variant.first] = signatureOf (flat_, variant.first);
      other_class_[variant.first] = nearestOtherClass (flat_signature_[variant.first], variant.first);
    }
  }
  static Cloud::Ptr flat_;
  static std::map<std::string, pcl::isomatch::RowMajorMatrixXf> flat_signature_;
  static std::map<std::string, double> other_class_;
};
Cloud::Ptr Invariance::flat_;
std::map<std::string, pcl::isomatch::RowMajorMatrixXf> Invariance::flat_signature_;
std::map<std::string, double> Invariance::other_class_;

// Where "≈ 0" must fall: under 0.1 % of the distance to the nearest shape of another class. Rigid
// motions and scale only perturb float round-off, and the eSIG and FPS do not depend on the
// order of the points (measured: δ = 0 exactly for all three).
constexpr double kInvariantFraction = 0.001;
// Where an exact isometry must fall: under a tenth of that distance. The bending changes only the
// eSIG's approximation error, not the intrinsic geometry (measured: up to 4 % for the tightest roll).
constexpr double kIsometryFraction = 0.1;
} // namespace

TEST_F (Invariance, TheOtherClassIsFarAway)
{
  for (const auto &[variant, parameters] : variants ())
  {
    EXPECT_GT (other_class_[variant], 0.0) << variant;
    EXPECT_DOUBLE_EQ (dissimilarity (flat_signature_[variant], flat_signature_[variant]), 0.0) << variant;
  }
}

TEST_F (Invariance, RotationAndTranslation)
{
  Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
  motion.translate (Eigen::Vector3f (4.f, -2.5f, 7.f));
  motion.rotate (Eigen::AngleAxisf (1.1f, Eigen::Vector3f (0.3f, -0.8f, 0.5f).normalized ()));
  Cloud::Ptr moved (new Cloud);
  pcl::transformPointCloudWithNormals (*flat_, *moved, motion);
  for (const auto &[variant, parameters] : variants ())
  {
    const double d = dissimilarity (flat_signature_[variant], signatureOf (moved, variant));
    RecordProperty ("relative_" + variant, std::to_string (d / other_class_[variant]));
    EXPECT_LT (d, kInvariantFraction * other_class_[variant])
        << variant << ": δ = " << d << ", other class " << other_class_[variant];
  }
}

TEST_F (Invariance, UniformScale)
{
  for (float scale : {0.05f, 3.f, 250.f})
  {
    Eigen::Affine3f scaling = Eigen::Affine3f::Identity ();
    scaling.scale (scale);
    Cloud::Ptr scaled (new Cloud);
    pcl::transformPointCloud (*flat_, *scaled, scaling); // normals are copied unchanged
    for (const auto &[variant, parameters] : variants ())
    {
      const double d = dissimilarity (flat_signature_[variant], signatureOf (scaled, variant));
      EXPECT_LT (d, kInvariantFraction * other_class_[variant]) << variant << ", scale " << scale << ": δ = " << d;
    }
  }
}

TEST_F (Invariance, PointReordering)
{
  std::vector<std::size_t> order (flat_->size ());
  std::iota (order.begin (), order.end (), 0);
  std::mt19937 generator (7);
  std::shuffle (order.begin (), order.end (), generator);
  Cloud::Ptr shuffled (new Cloud);
  for (std::size_t i : order)
    shuffled->push_back ((*flat_)[i]);
  for (const auto &[variant, parameters] : variants ())
  {
    const double d = dissimilarity (flat_signature_[variant], signatureOf (shuffled, variant));
    EXPECT_LT (d, kInvariantFraction * other_class_[variant])
        << variant << ": δ = " << d << ", other class " << other_class_[variant];
  }
}

TEST_F (Invariance, RolledSheetIsAnIsometry)
{
  // sheet1–sheet3 are the flat sheet rolled onto cylinders (an exact isometry), each also moved
  // and scaled by the generator.
  for (const char *rolled : {"sheet1", "sheet2", "sheet3"})
  {
    const Cloud::Ptr cloud = sample (rolled);
    for (const auto &[variant, parameters] : variants ())
    {
      const double d = dissimilarity (flat_signature_[variant], signatureOf (cloud, variant));
      EXPECT_LT (d, kIsometryFraction * other_class_[variant])
          << variant << ", " << rolled << ": δ = " << d << ", other class " << other_class_[variant];
    }
  }
}
