#pragma once

#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

namespace pcl
{
namespace isomatch
{
/** \brief One row of a shape's GDM signature: the normalised histogram of the geodesic distances
  * from one reference point to all others (Ruggeri & Saupe 2008, §5), followed by any local bins
  * and spectrum values (SignatureParameters).
  *
  * The number of values is a template parameter, as in pcl::Histogram<N>; the field is named
  * `gdm_histogram`, so a signature .pcd cannot be mistaken for another descriptor's file.
  * GDMHistogram<8>, <16> (the paper's rows), <32>, <48> (the default rows,
  * kDefaultSignatureColumns) and <64> are registered with PCL.
  */
template <int Bins>
struct GDMHistogram
{
  static_assert (Bins > 0, "a histogram needs at least one bin");
  float histogram[Bins] = {};
  static constexpr int
  descriptorSize ()
  {
    return Bins;
  }
};

/** \brief A shape's Laplace–Beltrami spectrum, ShapeDNA (Reuter et al. 2006): its K smallest
  * non-zero eigenvalues, ascending (LaplaceBeltramiSpectrum). The field is `shapedna`;
  * ShapeDNASpectrum<20>, <30>, <50> and <100> are registered with PCL.
  */
template <int Count>
struct ShapeDNASpectrum
{
  static_assert (Count > 0, "a spectrum needs at least one eigenvalue");
  float histogram[Count] = {};
  static constexpr int
  descriptorSize ()
  {
    return Count;
  }
};

/** \brief A point's heat kernel signature at T diffusion times (Sun et al. 2009;
  * HeatKernelSignatureEstimation). The field is `hks`; HeatKernelSignature<8> and <16> are
  * registered with PCL.
  */
template <int Times>
struct HeatKernelSignature
{
  static_assert (Times > 0, "a signature needs at least one time");
  float histogram[Times] = {};
  static constexpr int
  descriptorSize ()
  {
    return Times;
  }
};

/** \brief A point's wave kernel signature at E energies (Aubry et al. 2011;
  * WaveKernelSignatureEstimation). The field is `wks`; WaveKernelSignature<16> and <32> are
  * registered with PCL.
  */
template <int Energies>
struct WaveKernelSignature
{
  static_assert (Energies > 0, "a signature needs at least one energy");
  float histogram[Energies] = {};
  static constexpr int
  descriptorSize ()
  {
    return Energies;
  }
};
} // namespace isomatch
} // namespace pcl

/** \brief The point types that carry their own normals for which the library precompiles its
  * classes (PCL_INSTANTIATE in src/): ESIGEstimation<T, T>, GDMHistogramSignature<T, T, Row>.
  * pcl::PointXYZ with separate pcl::Normal is precompiled too. PCL's whole XYZ × normal product
  * would multiply the library's build time; for another type define PCL_NO_PRECOMPILE before
  * including the headers, as with PCL's own features. */
#define PCL_ISOMATCH_ORIENTED_POINT_TYPES (pcl::PointNormal) (pcl::PointXYZRGBNormal) (pcl::PointXYZINormal)

/** \brief The signature row types the library precompiles: the paper's 16 bins, the default
  * rows (kDefaultSignatureColumns), and other bin counts. */
#define PCL_ISOMATCH_GDM_ROW_TYPES                                                                                     \
  (pcl::isomatch::GDMHistogram<8>)(pcl::isomatch::GDMHistogram<16>)(pcl::isomatch::GDMHistogram<                       \
                                                                    32>)(pcl::isomatch::                               \
                                                                             GDMHistogram<                             \
                                                                                 48>)(pcl::isomatch::GDMHistogram<64>)

POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::GDMHistogram<8>, (float[8], histogram, gdm_histogram))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::GDMHistogram<16>, (float[16], histogram, gdm_histogram))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::GDMHistogram<32>, (float[32], histogram, gdm_histogram))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::GDMHistogram<48>, (float[48], histogram, gdm_histogram))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::GDMHistogram<64>, (float[64], histogram, gdm_histogram))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::ShapeDNASpectrum<20>, (float[20], histogram, shapedna))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::ShapeDNASpectrum<30>, (float[30], histogram, shapedna))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::ShapeDNASpectrum<50>, (float[50], histogram, shapedna))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::ShapeDNASpectrum<100>, (float[100], histogram, shapedna))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::HeatKernelSignature<8>, (float[8], histogram, hks))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::HeatKernelSignature<16>, (float[16], histogram, hks))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::WaveKernelSignature<16>, (float[16], histogram, wks))
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl::isomatch::WaveKernelSignature<32>, (float[32], histogram, wks))
