#include "laplacian_test_surfaces.h"

#include <pcl_isomatch/laplace_beltrami_spectrum.h>
#include <pcl_isomatch/spectral_point_signature_estimation.h>

#include <gtest/gtest.h>

#include <numeric>

using namespace pcl::isomatch;
using namespace laplacian_test;

namespace
{
pcl::PointCloud<pcl::PointXYZ>::Ptr
verticesOf (const pcl::PolygonMesh &mesh, float scale = 1.f)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr vertices (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::fromPCLPointCloud2 (mesh.cloud, *vertices);
  for (auto &v : *vertices)
    v.getVector3fMap () *= scale;
  return vertices;
}

pcl::PointCloud<ShapeDNASpectrum<20>>
meshSpectrum (const pcl::PolygonMesh &mesh, float scale, bool scale_invariant)
{
  LaplaceBeltramiSpectrum<pcl::PointXYZ, ShapeDNASpectrum<20>> spectrum;
  spectrum.setInputCloud (verticesOf (mesh, scale));
  spectrum.setInputPolygons (mesh.polygons);
  spectrum.setScaleInvariant (scale_invariant);
  pcl::PointCloud<ShapeDNASpectrum<20>> output;
  spectrum.compute (output);
  return output;
}

// The unit sphere's heat kernel at every point, h (t) = Σ_l (2l + 1) / 4π exp (−l (l + 1) t),
// over l = 0 … L; in the unit-area form (λ·A, φ²·A, A = 4π) at unit-area time t̃.
double
sphereHeatKernelUnitArea (double t, int degrees)
{
  double sum = 0.0;
  for (int l = 0; l <= degrees; ++l)
    sum += (2 * l + 1) * std::exp (-l * (l + 1.0) * 4.0 * M_PI * t);
  return sum;
}
} // namespace

TEST (SpectralFeatures, SpectrumOfAMeshSphereIsAreaTimesLTimesLPlusOne)
{
  const auto output = meshSpectrum (icosphere (4), 1.f, true);
  ASSERT_EQ (output.size (), 1u);
  const std::vector<double> expected = sphereSpectrum (21);
  for (int k = 0; k < 20; ++k)
    EXPECT_NEAR (output[0].histogram[k], 4.0 * M_PI * expected[static_cast<std::size_t> (k + 1)],
                 0.01 * 4.0 * M_PI * expected[static_cast<std::size_t> (k + 1)]);
}

TEST (SpectralFeatures, ScaleInvariantSpectrumIgnoresScaleAndRawOneDividesBySquare)
{
  const pcl::PolygonMesh mesh = icosphere (3);
  const auto invariant = meshSpectrum (mesh, 1.f, true), invariant_scaled = meshSpectrum (mesh, 0.2f, true);
  const auto raw = meshSpectrum (mesh, 1.f, false), raw_scaled = meshSpectrum (mesh, 0.2f, false);
  for (int k = 0; k < 20; ++k)
  {
    EXPECT_NEAR (invariant_scaled[0].histogram[k], invariant[0].histogram[k], 1e-4 * invariant[0].histogram[k]);
    EXPECT_NEAR (raw_scaled[0].histogram[k], raw[0].histogram[k] * 25.f, 1e-4 * raw_scaled[0].histogram[k]);
  }
}

TEST (SpectralFeatures, CloudWithoutNormalsGivesTheSpectrumOfItsMesh)
{
  const pcl::PolygonMesh mesh = icosphere (4);
  const auto from_mesh = meshSpectrum (mesh, 1.f, true);
  LaplaceBeltramiSpectrum<pcl::PointXYZ, ShapeDNASpectrum<20>> spectrum;
  spectrum.setInputCloud (verticesOf (mesh)); // normals estimated
  pcl::PointCloud<ShapeDNASpectrum<20>> from_cloud;
  spectrum.compute (from_cloud);
  ASSERT_EQ (from_cloud.size (), 1u);
  for (int k = 0; k < 20; ++k)
    EXPECT_NEAR (from_cloud[0].histogram[k], from_mesh[0].histogram[k], 0.015 * from_mesh[0].histogram[k]);
}

TEST (SpectralFeatures, HeatKernelSignatureOfASphereIsItsClosedFormAtEveryChosenPoint)
{
  const pcl::PolygonMesh mesh = icosphere (4);
  HeatKernelSignatureEstimation<pcl::PointXYZ, HeatKernelSignature<8>> hks;
  hks.setInputCloud (verticesOf (mesh, 3.f)); // any scale: the unit-area form
  hks.setInputPolygons (mesh.polygons);
  hks.setNumberOfEigenpairs (49); // l = 0 … 6, whole multiplets
  auto indices = std::make_shared<pcl::Indices> (pcl::Indices{0, 17, 500, 2000});
  hks.setIndices (indices);
  Eigen::VectorXd times = Eigen::VectorXd::LinSpaced (8, std::log (1e-3), std::log (0.1)).array ().exp ();
  hks.setTimes (times);
  pcl::PointCloud<HeatKernelSignature<8>> output;
  hks.compute (output);
  ASSERT_EQ (output.size (), 4u);
  EXPECT_TRUE (output.is_dense);
  for (const auto &point : output)
    for (int t = 0; t < 8; ++t)
      EXPECT_NEAR (point.histogram[t], sphereHeatKernelUnitArea (times (t), 6),
                   0.02 * sphereHeatKernelUnitArea (times (t), 6));
}

TEST (SpectralFeatures, PointSignaturesShareEigenpairsAndMarkPointsLeftOut)
{
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal> (fibonacciSphere (2000)));
  cloud->push_back ((*cloud)[5]); // a copy, left out of the operator
  auto indices = std::make_shared<pcl::Indices> (pcl::Indices{3, 2000, 700});

  WaveKernelSignatureEstimation<pcl::PointNormal, WaveKernelSignature<16>> wks;
  wks.setInputCloud (cloud);
  wks.setIndices (indices);
  pcl::PointCloud<WaveKernelSignature<16>> waves;
  wks.compute (waves);
  ASSERT_EQ (waves.size (), 3u);
  EXPECT_FALSE (waves.is_dense);
  EXPECT_TRUE (std::isnan (waves[1].histogram[0]));
  // A sphere looks the same from every point.
  for (int e = 0; e < 16; ++e)
  {
    EXPECT_TRUE (std::isfinite (waves[0].histogram[e]));
    EXPECT_NEAR (waves[0].histogram[e], waves[2].histogram[e], 0.05 * waves[0].histogram[e]);
  }

  HeatKernelSignatureEstimation<pcl::PointNormal, HeatKernelSignature<16>> own, shared;
  own.setInputCloud (cloud);
  own.setIndices (indices);
  shared.setInputCloud (cloud);
  shared.setIndices (indices);
  shared.setEigenpairs (wks.getEigenpairs ());
  pcl::PointCloud<HeatKernelSignature<16>> a, b;
  own.compute (a);
  shared.compute (b);
  ASSERT_EQ (a.size (), 3u);
  ASSERT_EQ (b.size (), 3u);
  for (int t = 0; t < 16; ++t)
    EXPECT_FLOAT_EQ (a[0].histogram[t], b[0].histogram[t]);
}

TEST (SpectralFeatures, TooFewPointsLeaveAnEmptyOutput)
{
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal> (fibonacciSphere (40)));
  LaplaceBeltramiSpectrum<pcl::PointNormal, ShapeDNASpectrum<50>> spectrum;
  spectrum.setInputCloud (cloud);
  spectrum.setKSearch (10);
  pcl::PointCloud<ShapeDNASpectrum<50>> output;
  spectrum.compute (output);
  EXPECT_TRUE (output.empty ());
}
