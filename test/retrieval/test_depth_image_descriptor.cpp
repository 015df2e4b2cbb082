#include <pcl_isomatch/retrieval/baselines/depth_image_descriptor.h>
#include <pcl_isomatch/retrieval/baselines/global_histograms.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>

#include "sampled_surfaces.h"
#include "temporary_folder.h"

#include <pcl/common/transforms.h>

#include <unsupported/Eigen/FFT>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

using pcl::isomatch::RowMajorMatrixXf;

namespace
{
// Uniform samples of the surface of the box [−a, a] × [−b, b] × [−c, c], faces chosen by area.
pcl::PointCloud<pcl::PointNormal>::Ptr
sampleBox (int points, float a, float b, float c, unsigned seed)
{
  std::mt19937 generator (seed);
  const float half[3] = {a, b, c};
  const float area[3] = {b * c, a * c, a * b}; // of the two faces across axis 0, 1, 2 (up to 4×)
  const float total = area[0] + area[1] + area[2];
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  for (int i = 0; i < points; ++i)
  {
    const float pick = total * sampled_surfaces::uniform (generator);
    const int axis = pick < area[0] ? 0 : pick < area[0] + area[1] ? 1 : 2;
    const float side = sampled_surfaces::uniform (generator) < 0.5f ? -1.f : 1.f;
    float p[3], n[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d)
      p[d] = half[d] * (2.f * sampled_surfaces::uniform (generator) - 1.f);
    p[axis] = side * half[axis];
    n[axis] = side;
    cloud->push_back (sampled_surfaces::surfel (p[0], p[1], p[2], n[0], n[1], n[2]));
  }
  return cloud;
}

// A box with a ball on one corner of its top: no symmetry, distinct variances.
pcl::PointCloud<pcl::PointNormal>::Ptr
sampleBoxWithBall (float b, unsigned seed)
{
  auto cloud = sampleBox (30000, 1.f, b, 0.25f, seed);
  const auto ball = sampled_surfaces::sampleSphere (8000, seed + 1);
  for (auto p : *ball)
  {
    p.x = 0.3f * p.x + 0.6f;
    p.y = 0.3f * p.y + 0.2f;
    p.z = 0.3f * p.z + 0.45f;
    cloud->push_back (p);
  }
  return cloud;
}

// The pixel centre of index i in [−1, 1], for an image of side n.
float
pixelCentre (int i, int n)
{
  return (static_cast<float> (i) + 0.5f) * 2.f / static_cast<float> (n) - 1.f;
}

pcl::isomatch::RowMajorMatrixXf
describe (const pcl::PointCloud<pcl::PointNormal> &cloud, pcl::isomatch::DepthImages *images = nullptr)
{
  pcl::isomatch::RowMajorMatrixXf descriptor;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::computeDepthImageDescriptor (cloud, {}, descriptor, error, images)) << error;
  return descriptor;
}
} // namespace

TEST (DepthImageDescriptor, FourierMagnitudesMatchEigensFFT)
{
  // A non-square image, so rows and columns cannot be confused.
  std::mt19937 generator (3);
  const int height = 20, width = 28, k = 4;
  RowMajorMatrixXf image (height, width);
  for (Eigen::Index i = 0; i < image.size (); ++i)
    image.data ()[i] = sampled_surfaces::uniform (generator);
  // The full 2-D DFT with Eigen's FFT (kissfft): rows, then columns.
  Eigen::FFT<double> fft;
  Eigen::MatrixXcd rows (height, width), full (height, width);
  for (int r = 0; r < height; ++r)
  {
    Eigen::VectorXd row = image.row (r).cast<double> ().transpose ();
    Eigen::VectorXcd transformed;
    fft.fwd (transformed, row);
    rows.row (r) = transformed.transpose ();
  }
  for (int c = 0; c < width; ++c)
  {
    Eigen::VectorXcd column = rows.col (c), transformed;
    fft.fwd (transformed, column);
    full.col (c) = transformed;
  }
  const Eigen::VectorXf magnitudes = pcl::isomatch::lowFrequencyMagnitudes (image, k);
  ASSERT_EQ (magnitudes.size (), k * k + k + 1);
  Eigen::Index next = 0;
  for (int v = 0; v <= k; ++v)
    for (int u = (v == 0 ? 0 : v - k); u <= k - v; ++u)
    {
      const double expected = std::abs (full ((v + height) % height, (u + width) % width)) / (width * height);
      EXPECT_NEAR (magnitudes (next++), expected, 1e-6) << "u " << u << " v " << v;
    }
  EXPECT_NEAR (magnitudes (0), image.mean (), 1e-6); // the DC term is the mean
  EXPECT_LE (magnitudes.maxCoeff (), magnitudes (0) + 1e-6f);
}

TEST (DepthImageDescriptor, FourierMagnitudesIgnoreCyclicShifts)
{
  std::mt19937 generator (5);
  RowMajorMatrixXf image (32, 32), shifted (32, 32);
  for (Eigen::Index i = 0; i < image.size (); ++i)
    image.data ()[i] = sampled_surfaces::uniform (generator);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c)
      shifted ((r + 7) % 32, (c + 5) % 32) = image (r, c);
  const Eigen::VectorXf a = pcl::isomatch::lowFrequencyMagnitudes (image, 8);
  const Eigen::VectorXf b = pcl::isomatch::lowFrequencyMagnitudes (shifted, 8);
  EXPECT_EQ (a.size (), 73);
  EXPECT_LT ((a - b).cwiseAbs ().maxCoeff (), 1e-6f);
}

TEST (DepthImageDescriptor, SphereImagesMatchTheHemisphereDepth)
{
  // A unit sphere in normalised pose: in every view the value at (a, b) is (1 + √(1 − a² − b²)) / 2
  // inside the unit disk and 0 outside.
  pcl::isomatch::DepthImages images;
  describe (*sampled_surfaces::sampleSphere (100000, 7), &images);
  const int n = 256;
  for (std::size_t view = 0; view < images.size (); ++view)
  {
    ASSERT_EQ (images[view].rows (), n);
    double error_sum = 0.0, worst = 0.0;
    int inside = 0, holes = 0, outside_marks = 0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
      {
        const float a = pixelCentre (c, n), b = pixelCentre (r, n), rho2 = a * a + b * b;
        const float value = images[view](r, c);
        if (rho2 < 0.6f)
        {
          const double error = std::fabs (value - 0.5f * (1.f + std::sqrt (1.f - rho2)));
          worst = std::max (worst, error);
          error_sum += error;
          ++inside;
        }
        if (rho2 < 0.95f && value < 0.5f) // the near hemisphere has values ≥ ½
          ++holes;
        if (rho2 > 1.1f && value != 0.f)
          ++outside_marks;
      }
    // Splats are flat, and the z-buffer keeps the nearest: on a slope s a splat of radius r
    // is too near by up to r s / 2 (r ≈ 0.02 here, s ≤ 1.3 inside ρ² < 0.6).
    EXPECT_LT (worst, 0.02) << "view " << view;
    EXPECT_LT (error_sum / inside, 0.008) << "view " << view;
    EXPECT_EQ (holes, 0) << "view " << view;
    EXPECT_EQ (outside_marks, 0) << "view " << view;
  }
}

TEST (DepthImageDescriptor, BoxImagesAreItsFacesAtTheirDepths)
{
  // The box [−1, 1] × [−0.5, 0.5] × [−0.25, 0.25] is already in normalised pose (up to signs,
  // which its symmetry hides). The view along +x sees the face x = 1 (value 1) over
  // |y| < 0.5, |z| < 0.25; the view along +z sees z = 0.25 (value 0.625) over |x| < 1, |y| < 0.5.
  pcl::isomatch::DepthImages images;
  describe (*sampleBox (60000, 1.f, 0.5f, 0.25f, 9), &images);
  const int n = 256;
  const float margin = 0.04f;
  const auto check = [&] (const RowMajorMatrixXf &image, float column_half, float row_half, float depth,
                          const char *view) {
    int wrong_face = 0, outside_marks = 0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
      {
        const float s = std::fabs (pixelCentre (c, n)), t = std::fabs (pixelCentre (r, n));
        if (s < column_half - margin && t < row_half - margin)
          wrong_face += std::fabs (image (r, c) - depth) > 0.01f;
        else if (s > column_half + margin || t > row_half + margin)
          outside_marks += image (r, c) != 0.f;
      }
    EXPECT_EQ (wrong_face, 0) << view;
    EXPECT_EQ (outside_marks, 0) << view;
  };
  check (images[0], 0.5f, 0.25f, 1.f, "+x");
  check (images[1], 0.5f, 0.25f, 1.f, "-x");
  check (images[4], 1.f, 0.5f, 0.625f, "+z");
  check (images[5], 1.f, 0.5f, 0.625f, "-z");
}

TEST (DepthImageDescriptor, IgnoresRotationTranslationAndScaleButNotShape)
{
  const auto shape = sampleBoxWithBall (0.5f, 11);
  Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
  motion.translate (Eigen::Vector3f (5.f, -3.f, 2.f));
  motion.rotate (Eigen::AngleAxisf (0.7f, Eigen::Vector3f (1.f, 2.f, 3.f).normalized ()));
  motion.scale (3.5f);
  pcl::PointCloud<pcl::PointNormal> moved;
  pcl::transformPointCloudWithNormals (*shape, moved, motion);

  const auto original = describe (*shape);
  ASSERT_EQ (original.rows (), 6);
  ASSERT_EQ (original.cols (), 73);
  EXPECT_GE (original.minCoeff (), 0.f);
  EXPECT_LE (original.maxCoeff (), 1.f);
  const double same = pcl::isomatch::l1Distance (original, describe (moved));
  const double resampled = pcl::isomatch::l1Distance (original, describe (*sampleBoxWithBall (0.5f, 12)));
  const double other = pcl::isomatch::l1Distance (original, describe (*sampleBoxWithBall (0.7f, 11)));
  // A rigid motion and scaling only moves points across pixel borders by rounding; a new sample
  // of the same shape changes the splats; another shape changes the images.
  EXPECT_LT (same, 0.01 * other) << same << " vs " << other;
  EXPECT_LT (resampled, 0.25 * other) << resampled << " vs " << other;
}

TEST (DepthImageDescriptor, RefusesTooFewPointsAndBadSettings)
{
  pcl::isomatch::RowMajorMatrixXf descriptor;
  std::string error;
  pcl::PointCloud<pcl::PointNormal> two;
  two.push_back (sampled_surfaces::surfel (0, 0, 0, 0, 0, 1));
  two.push_back (sampled_surfaces::surfel (1, 0, 0, 0, 0, 1));
  EXPECT_FALSE (pcl::isomatch::computeDepthImageDescriptor (two, {}, descriptor, error));
  EXPECT_FALSE (error.empty ());
  pcl::PointCloud<pcl::PointNormal> same_place;
  for (int i = 0; i < 5; ++i)
    same_place.push_back (sampled_surfaces::surfel (1, 2, 3, 0, 0, 1));
  error.clear ();
  EXPECT_FALSE (pcl::isomatch::computeDepthImageDescriptor (same_place, {}, descriptor, error));
  EXPECT_FALSE (error.empty ());
  pcl::isomatch::DepthImageParameters tiny;
  tiny.image_size = 8; // below 2k + 1 = 17
  error.clear ();
  EXPECT_FALSE (
      pcl::isomatch::computeDepthImageDescriptor (*sampled_surfaces::sampleSphere (100, 1), tiny, descriptor, error));
  EXPECT_FALSE (error.empty ());
}

TEST (DepthImageDescriptor, DepthMethodIsRegisteredAndSavesPictures)
{
  std::string error;
  const auto method = pcl::isomatch::makeRetrievalMethod ("depth", {}, error);
  ASSERT_NE (method, nullptr) << error;
  EXPECT_EQ (method->getTitle (), "Depth-images");
  pcl::isomatch::ShapeDescriptor descriptor;
  const pcl::isomatch::ShapeSurface sphere{sampled_surfaces::sampleSphere (5000, 2), 0.0, nullptr, nullptr, nullptr};
  ASSERT_TRUE (method->describe (sphere, descriptor, error)) << error;
  EXPECT_EQ (descriptor.rows.rows (), 6);

  pcl::isomatch::DepthImages images;
  describe (*sampleBoxWithBall (0.5f, 13), &images);
  const auto folder = pcl::isomatch::test::temporaryFolder ("depth_png");
  ASSERT_TRUE (pcl::isomatch::saveDepthImages ((folder / "shape").string (), images, error)) << error;
  for (const char *suffix : {"_px", "_nx", "_py", "_ny", "_pz", "_nz"})
    EXPECT_GT (std::filesystem::file_size (folder / (std::string ("shape") + suffix + ".png")), 0u) << suffix;
  EXPECT_FALSE (pcl::isomatch::saveDepthImages ((folder / "missing" / "shape").string (), images, error));
  std::filesystem::remove_all (folder);
}
