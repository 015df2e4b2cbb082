#pragma once

// Surfels of the test meshes with their mesh and area, and their spectral signatures.

#include "laplacian_test_surfaces.h"

#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace sampled_meshes
{
using laplacian_test::rolledSheet;
using pcl::isomatch::computeSpectralSignature;
using pcl::isomatch::SpectralSignature;
using pcl::isomatch::SpectralSignatureParameters;
using pcl::isomatch::SurfelSampling;

struct SampledMesh
{
  pcl::PointCloud<pcl::PointNormal>::Ptr points;
  pcl::PolygonMesh::ConstPtr mesh;
  double area = 0.0;
};

inline SampledMesh
sample (const pcl::PolygonMesh &mesh)
{
  SurfelSampling sampling;
  SampledMesh sampled{pcl::PointCloud<pcl::PointNormal>::Ptr (new pcl::PointCloud<pcl::PointNormal>),
                      std::make_shared<pcl::PolygonMesh> (mesh), 0.0};
  sampling.setInputMesh (sampled.mesh);
  sampling.setNumberOfSamples (4000);
  EXPECT_TRUE (sampling.compute (*sampled.points));
  sampled.area = sampling.getSurfaceArea ();
  return sampled;
}

inline SpectralSignature
signatureOf (const SampledMesh &sampled, const SpectralSignatureParameters &parameters = SpectralSignatureParameters ())
{
  SpectralSignature signature;
  std::string error;
  EXPECT_TRUE (computeSpectralSignature (sampled.points, sampled.mesh, sampled.area, parameters, signature, error))
      << error;
  return signature;
}

// The three sheets of the retrieval methods' test: flat, rolled (its class) and a square.
inline std::vector<SampledMesh>
threeSheets ()
{
  return {sample (rolledSheet (2.0, 1.0, 0.0)), sample (rolledSheet (2.0, 1.0, 2.1)),
          sample (rolledSheet (std::sqrt (2.0), std::sqrt (2.0), 0.0))};
}
} // namespace sampled_meshes
