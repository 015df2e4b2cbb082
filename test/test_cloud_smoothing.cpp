// Moving-least-squares smoothing of bare clouds: noise is removed, the surface and its area are
// kept, the order and the bits do not depend on the thread count.
#include <pcl_isomatch/cloud_smoothing.h>
#include <pcl_isomatch/surface_area.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using pcl::isomatch::smoothCloud;

namespace
{
using Cloud = pcl::PointCloud<pcl::PointNormal>;

/** A unit square in the plane z = 1, sampled uniformly, every coordinate moved by Gaussian noise
  * of σ. */
Cloud
noisySquare (std::size_t count, double sigma, unsigned seed)
{
  std::mt19937 rng (seed);
  std::uniform_real_distribution<float> uniform (0.f, 1.f);
  std::normal_distribution<float> noise (0.f, static_cast<float> (sigma));
  Cloud cloud;
  for (std::size_t i = 0; i < count; ++i)
  {
    pcl::PointNormal p;
    p.x = uniform (rng) + noise (rng);
    p.y = uniform (rng) + noise (rng);
    p.z = 1.f + noise (rng);
    cloud.push_back (p);
  }
  return cloud;
}

/** A unit sphere, sampled uniformly, moved radially by Gaussian noise of σ. */
Cloud
noisySphere (std::size_t count, double sigma, unsigned seed)
{
  std::mt19937 rng (seed);
  std::normal_distribution<float> normal;
  std::normal_distribution<float> noise (0.f, static_cast<float> (sigma));
  Cloud cloud;
  for (std::size_t i = 0; i < count; ++i)
  {
    pcl::PointNormal p;
    p.getVector3fMap () =
        Eigen::Vector3f (normal (rng), normal (rng), normal (rng)).normalized () * (1.f + noise (rng));
    cloud.push_back (p);
  }
  return cloud;
}

double
rms (const Cloud &cloud, const std::function<double (const pcl::PointNormal &)> &error)
{
  double sum = 0.;
  for (const auto &p : cloud)
    sum += error (p) * error (p);
  return std::sqrt (sum / static_cast<double> (cloud.size ()));
}

// The points away from the square's edges, where a fit has neighbours on every side.
Cloud
interior (const Cloud &cloud)
{
  Cloud inside;
  for (const auto &p : cloud)
    if (p.x > 0.1f && p.x < 0.9f && p.y > 0.1f && p.y < 0.9f)
      inside.push_back (p);
  return inside;
}
} // namespace

TEST (CloudSmoothing, FlattensANoisyPlaneAndOrientsItsNormalsTowardsTheOrigin)
{
  const Cloud noisy = noisySquare (20000, 0.003, 1);
  Cloud smoothed;
  ASSERT_GT (smoothCloud (noisy, 16, 2.0, 0, smoothed), 0.0);
  ASSERT_GT (smoothed.size (), noisy.size () * 99 / 100);
  const auto height = [] (const pcl::PointNormal &p) { return static_cast<double> (p.z) - 1.0; };
  EXPECT_LT (rms (interior (smoothed), height), 0.3 * rms (interior (noisy), height));
  std::size_t towards_origin = 0;
  for (const auto &p : interior (smoothed))
    towards_origin += -p.normal_z > std::cos (5.0 * M_PI / 180.0);
  EXPECT_GT (towards_origin, interior (smoothed).size () * 99 / 100);
}

TEST (CloudSmoothing, KeepsASpheresRadiusAndAreaAndRemovesItsNoise)
{
  const Cloud noisy = noisySphere (20000, 0.005, 2);
  Cloud smoothed;
  ASSERT_GT (smoothCloud (noisy, 16, 2.0, 0, smoothed), 0.0);
  const auto radial = [] (const pcl::PointNormal &p) { return p.getVector3fMap ().norm () - 1.0; };
  EXPECT_LT (rms (smoothed, radial), 0.4 * rms (noisy, radial));
  double mean = 0.;
  for (const auto &p : smoothed)
    mean += radial (p);
  EXPECT_LT (std::abs (mean / static_cast<double> (smoothed.size ())), 0.002) << "the sphere shrank or grew";
  // Oriented alike (inwards, to the origin at the centre), so the area estimate sees one surface.
  std::size_t inwards = 0;
  for (const auto &p : smoothed)
    inwards += p.getVector3fMap ().dot (p.getNormalVector3fMap ()) < 0.f;
  EXPECT_EQ (inwards, smoothed.size ());
  EXPECT_NEAR (pcl::isomatch::estimateSurfaceArea (smoothed), 4.0 * M_PI, 0.1 * 4.0 * M_PI);
}

TEST (CloudSmoothing, BringsTheEstimatedAreaOfANoisyPlaneBackToItsOwn)
{
  const Cloud noisy = noisySquare (20000, 0.003, 3);
  Cloud smoothed;
  ASSERT_GT (smoothCloud (noisy, 16, 2.0, 0, smoothed), 0.0);
  const double raw_error = std::abs (pcl::isomatch::estimateSurfaceArea (noisy) - 1.0);
  const double smoothed_error = std::abs (pcl::isomatch::estimateSurfaceArea (smoothed) - 1.0);
  EXPECT_LT (smoothed_error, 0.1);
  EXPECT_LT (smoothed_error, 0.5 * raw_error);
}

TEST (CloudSmoothing, SameBitsInTheInputsOrderForAnyThreadCount)
{
  const Cloud noisy = noisySquare (5000, 0.003, 4);
  Cloud one, two;
  ASSERT_GT (smoothCloud (noisy, 16, 2.0, 1, one), 0.0);
  ASSERT_GT (smoothCloud (noisy, 16, 2.0, 2, two), 0.0);
  ASSERT_GT (one.size (), 0u);
  ASSERT_EQ (one.size (), two.size ());
  // Field by field: a PointNormal's padding is not part of its value.
  for (std::size_t i = 0; i < one.size (); ++i)
    ASSERT_TRUE (one[i].getVector3fMap () == two[i].getVector3fMap () &&
                 one[i].getNormalVector3fMap () == two[i].getNormalVector3fMap () &&
                 one[i].curvature == two[i].curvature)
        << "point " << i;
  // Each output point lies near the input point of the same position in the order.
  std::size_t near = 0;
  for (std::size_t i = 0; i < std::min (one.size (), noisy.size ()); ++i)
    near += (one[i].getVector3fMap () - noisy[i].getVector3fMap ()).norm () < 0.02f;
  EXPECT_GT (near, one.size () * 99 / 100);
}

TEST (CloudSmoothing, TooFewPointsOrBadSettingsGiveNothing)
{
  const Cloud few = noisySquare (10, 0.003, 5);
  Cloud smoothed;
  smoothed.resize (3);
  EXPECT_EQ (smoothCloud (few, 16, 2.0, 0, smoothed), 0.0);
  EXPECT_TRUE (smoothed.empty ());
  const Cloud enough = noisySquare (500, 0.003, 6);
  EXPECT_EQ (smoothCloud (enough, 2, 2.0, 0, smoothed), 0.0);
  EXPECT_EQ (smoothCloud (enough, 16, 0.0, 0, smoothed), 0.0);
  EXPECT_EQ (smoothCloud (enough, 16, -1.0, 0, smoothed), 0.0);
}
