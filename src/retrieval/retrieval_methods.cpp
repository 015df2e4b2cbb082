#include <pcl_isomatch/retrieval/baselines/depth_image_descriptor.h>
#include <pcl_isomatch/retrieval/baselines/global_histograms.h>
#include <pcl_isomatch/retrieval/baselines/gromov_hausdorff.h>
#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>
#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/surface_area.h>

#include "retrieval_method_support.h"
#include "spectral_retrieval_methods.h"

#include <pcl/common/io.h>
#include <pcl/features/esf.h>

#include <cmath>
#include <functional>

namespace pcl
{
namespace isomatch
{
namespace
{
using detail::describeArea;
using detail::describeAreaSource;
using detail::DescriptorDistanceMethod;
using detail::descriptorRows;
using detail::gdmOnly;
using detail::sharedSignature;

// Bins of the global distributions (D2, G2, μ2): Osada et al. use 64.
constexpr int kGlobalHistogramBins = 64;
// Random point pairs of D2 come from this many points (Osada et al. and the paper: 1000).
constexpr int kD2Points = 1000;
// Reference points of G2 and Hamza03: the paper's Hamza03 uses 1024 FPS points.
constexpr int kGeodesicDistributionPoints = 1024;
// FPS points of Memoli05's metric spaces. A comparison costs O(n³) per seed: on TOSCA-76,
// n = 256 took several times as long for the matrix as n = 128 without a higher first tier or
// P100, so the cheaper one.
constexpr int kGromovHausdorffPoints = 128;
// fps_area adds this much per histogram row for each unit of |ln (√A₁ / √A₂)|. Of the weights
// docs/RESULTS.md tabulates (bench/table1.sh, from the fps and area matrices of its run), 1.5
// and 2 share the highest first tier on TOSCA-76, 1.5 to 2.5 on TOSCA-24: the middle of both.
constexpr double kAreaWeightPerRow = 2.0;

// Ruggeri & Saupe: one histogram per GDM row, compared by χ² and exact matching. With an area
// weight the descriptor also holds the surface area as its global value, and
// weight × N × |ln (√A₁ / √A₂)| is added to each dissimilarity: shapes of other sizes differ.
class MatchingMethod : public RetrievalMethod
{
public:
  MatchingMethod (std::string name, std::string title, SignatureParameters parameters, double area_weight = 0.0)
      : name_ (std::move (name)), title_ (std::move (title)), parameters_ (parameters), area_weight_ (area_weight)
  {
    parameters_.threads = 1; // shapes are described in parallel, one per thread
  }
  std::string
  getName () const override
  {
    return name_;
  }
  std::string
  getTitle () const override
  {
    return title_;
  }
  std::string
  describeParameters () const override
  {
    std::string parameters = name_ + " " + describeSignatureParameters (parameters_);
    // The weight only enters the dissimilarity, so descriptors are shared across weights.
    if (area_weight_ > 0.0)
      parameters += " " + describeAreaSource ();
    return parameters;
  }

  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    SignatureResult result;
    if (!sharedSignature (surface, parameters_, result, error))
      return false;
    double area = 0.0;
    if (area_weight_ > 0.0 && !describeArea (surface, area, error))
      return false;
    descriptor.rows = std::move (result.signature);
    descriptor.global.resize (getGlobalValueCount ());
    if (area_weight_ > 0.0)
      descriptor.global (0) = static_cast<float> (area);
    return true;
  }

  int
  getGlobalValueCount () const override
  {
    return area_weight_ > 0.0 ? 1 : 0;
  }

  bool
  dissimilarityMatrix (const std::vector<ShapeDescriptor> &descriptors, int threads, Eigen::MatrixXd &dissimilarity,
                       std::string &error) const override
  {
    if (!computeDissimilarityMatrix (descriptorRows (descriptors), threads, dissimilarity, error))
      return false;
    if (area_weight_ <= 0.0)
      return true;
    if (!haveAreas (descriptors, error))
      return false;
    for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
      for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
        if (i != j)
          dissimilarity (i, j) +=
              sizeTerm (descriptors[static_cast<std::size_t> (i)], descriptors[static_cast<std::size_t> (j)]);
    return true;
  }

  bool
  queryDissimilarityMatrix (const std::vector<ShapeDescriptor> &queries, const std::vector<ShapeDescriptor> &gallery,
                            int threads, Eigen::MatrixXd &dissimilarity, std::string &error) const override
  {
    if (!computeQueryDissimilarityMatrix (descriptorRows (queries), descriptorRows (gallery), threads, dissimilarity,
                                          error))
      return false;
    if (area_weight_ <= 0.0)
      return true;
    if (!haveAreas (queries, error) || !haveAreas (gallery, error))
      return false;
    for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
      for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
        dissimilarity (i, j) += sizeTerm (queries[static_cast<std::size_t> (i)], gallery[static_cast<std::size_t> (j)]);
    return true;
  }

private:
  bool
  haveAreas (const std::vector<ShapeDescriptor> &descriptors, std::string &error) const
  {
    for (const ShapeDescriptor &d : descriptors)
      if (d.global.size () != 1 || !(d.global (0) > 0.f))
      {
        error = name_ + " descriptors lack their surface area; delete the cache folder and run again";
        return false;
      }
    return true;
  }

  /** The size cue: the weight per row of \a a times |ln (√A_a / √A_b)|. */
  double
  sizeTerm (const ShapeDescriptor &a, const ShapeDescriptor &b) const
  {
    return area_weight_ * static_cast<double> (a.rows.rows ()) * logSizeDifference (a.global (0), b.global (0));
  }

  std::string name_, title_;
  SignatureParameters parameters_;
  double area_weight_;
};

class D2Method : public DescriptorDistanceMethod
{
public:
  explicit D2Method (unsigned seed) : DescriptorDistanceMethod (l1Distance), seed_ (seed) {}
  std::string
  getName () const override
  {
    return "d2";
  }
  std::string
  getTitle () const override
  {
    return "Osada02 D2";
  }
  std::string
  describeParameters () const override
  {
    return "d2 points=" + std::to_string (kD2Points) + " bins=" + std::to_string (kGlobalHistogramBins) +
           " seed=" + std::to_string (seed_);
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    if (surface.points->empty ())
    {
      error = "the surface is empty";
      return false;
    }
    descriptor.rows = computeD2Histogram (*surface.points, kD2Points, kGlobalHistogramBins, seed_);
    return true;
  }

private:
  unsigned seed_;
};

// Distributions over the GDM of many reference points: Osada's G2 and Hamza & Krim's μ2.
class GeodesicDistributionMethod : public DescriptorDistanceMethod
{
public:
  using FromGDM = std::function<RowMajorMatrixXf (const Eigen::MatrixXf &, int)>;
  GeodesicDistributionMethod (std::string name, std::string title, SignatureParameters parameters, FromGDM from_gdm,
                              Distance distance)
      : DescriptorDistanceMethod (std::move (distance)), name_ (std::move (name)), title_ (std::move (title)),
        parameters_ (gdmOnly (parameters, kGeodesicDistributionPoints)), from_gdm_ (std::move (from_gdm))
  {}
  std::string
  getName () const override
  {
    return name_;
  }
  std::string
  getTitle () const override
  {
    return title_;
  }
  std::string
  describeParameters () const override
  {
    return name_ + " " + describeSignatureParameters (parameters_) +
           " distribution_bins=" + std::to_string (kGlobalHistogramBins);
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    SignatureResult result;
    if (!sharedSignature (surface, parameters_, result, error))
      return false;
    descriptor.rows = from_gdm_ (result.gdm, kGlobalHistogramBins);
    return true;
  }

private:
  std::string name_, title_;
  SignatureParameters parameters_;
  FromGDM from_gdm_;
};

// PCL's Ensemble of Shape Functions, what a PCL user would reach for today, compared by L1.
class ESFMethod : public DescriptorDistanceMethod
{
public:
  ESFMethod () : DescriptorDistanceMethod (l1Distance) {}
  std::string
  getName () const override
  {
    return "esf";
  }
  std::string
  getTitle () const override
  {
    return "PCL ESF";
  }
  std::string
  describeParameters () const override
  {
    return "esf pcl-1.13 default";
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr points (new pcl::PointCloud<pcl::PointXYZ>);
    pcl::copyPointCloud (*surface.points, *points);
    // PCL 1.13's ESF seeds rand () from the clock, so its descriptor differs from run to run;
    // the cache keeps a run's descriptors fixed.
    pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> estimation;
    estimation.setInputCloud (points);
    pcl::PointCloud<pcl::ESFSignature640> signature;
    estimation.compute (signature);
    if (signature.size () != 1)
    {
      error = "PCL's ESF returned no descriptor";
      return false;
    }
    descriptor.rows = RowMajorMatrixXf::Map (signature[0].histogram, 1, pcl::ESFSignature640::descriptorSize ());
    return true;
  }
};
// Mémoli & Sapiro 2005: the shape as the metric space of n FPS points with geodesic distances,
// divided by their largest (the approximate diameter, as our histograms' range), compared by an
// approximation of the Gromov–Hausdorff distance (gromovHausdorffUpperBound).
class GromovHausdorffMethod : public DescriptorDistanceMethod
{
public:
  explicit GromovHausdorffMethod (SignatureParameters parameters)
      : DescriptorDistanceMethod (
            [] (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b) { return gromovHausdorffUpperBound (a, b); }),
        parameters_ (gdmOnly (parameters, kGromovHausdorffPoints))
  {
    parameters_.sampling = SamplingMethod::FARTHEST_POINT;
  }
  std::string
  getName () const override
  {
    return "memoli05";
  }
  std::string
  getTitle () const override
  {
    return "Memoli05";
  }
  std::string
  describeParameters () const override
  {
    return "memoli05 " + describeSignatureParameters (parameters_) + " normalisation=diameter";
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    SignatureResult result;
    if (!sharedSignature (surface, parameters_, result, error))
      return false;
    const float diameter = result.gdm.maxCoeff ();
    if (!(diameter > 0.f))
    {
      error = "all reference points are at geodesic distance 0; sample the surface more densely";
      return false;
    }
    descriptor.rows = result.gdm / diameter;
    return true;
  }

private:
  SignatureParameters parameters_;
};

// Vranić's depth buffer: Fourier magnitudes of 6 depth images after pose normalisation, by L1.
class DepthImageMethod : public DescriptorDistanceMethod
{
public:
  DepthImageMethod () : DescriptorDistanceMethod (l1Distance) {}
  std::string
  getName () const override
  {
    return "depth";
  }
  std::string
  getTitle () const override
  {
    return "Depth-images";
  }
  std::string
  describeParameters () const override
  {
    return "depth size=" + std::to_string (parameters_.image_size) +
           " k=" + std::to_string (parameters_.max_frequency) +
           " splat_neighbours=" + std::to_string (parameters_.splat_neighbours) + " pose=pca-centroid-box";
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    return computeDepthImageDescriptor (*surface.points, parameters_, descriptor.rows, error);
  }

private:
  DepthImageParameters parameters_;
};

// The surface area alone, compared by |ln (√A₁ / √A₂)|: how far size by itself tells the
// classes of a collection apart.
class AreaMethod : public DescriptorDistanceMethod
{
public:
  AreaMethod ()
      : DescriptorDistanceMethod ([] (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b) {
          return logSizeDifference (a (0, 0), b (0, 0));
        })
  {}
  std::string
  getName () const override
  {
    return "area";
  }
  std::string
  getTitle () const override
  {
    return "Surface area alone";
  }
  std::string
  describeParameters () const override
  {
    return "area " + describeAreaSource ();
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    double area = 0.0;
    if (!describeArea (surface, area, error))
      return false;
    descriptor.rows = RowMajorMatrixXf::Constant (1, 1, static_cast<float> (area));
    return true;
  }
};
} // namespace

std::vector<std::string>
retrievalMethodNames ()
{
  std::vector<std::string> names = {"fps",   "us", "g2fps", "hamza03",  "memoli05", "g2",
                                    "depth", "d2", "esf",   "fps_area", "area"};
  for (const std::string &name : detail::spectralRetrievalMethodNames ())
    names.push_back (name);
  return names;
}

RetrievalMethod::Ptr
makeRetrievalMethod (const std::string &name, const SignatureOptions &options, std::string &error)
{
  SignatureParameters fps = options.signature;
  fps.sampling = SamplingMethod::FARTHEST_POINT;
  SignatureParameters uniform = options.signature;
  uniform.sampling = SamplingMethod::UNIFORM;
  if (name == "fps")
    return std::make_shared<MatchingMethod> ("fps", "Our method FPS", fps);
  if (name == "us")
    return std::make_shared<MatchingMethod> ("us", "Our method US", uniform);
  if (name == "fps_area")
    return std::make_shared<MatchingMethod> ("fps_area", "Our method FPS + area", fps, kAreaWeightPerRow);
  if (name == "area")
    return std::make_shared<AreaMethod> ();
  if (name == "g2fps")
    return std::make_shared<GeodesicDistributionMethod> ("g2fps", "Osada02 G2 FPS", fps, computeG2Histogram,
                                                         l1Distance);
  if (name == "g2")
    return std::make_shared<GeodesicDistributionMethod> ("g2", "Osada02 G2", uniform, computeG2Histogram, l1Distance);
  if (name == "hamza03")
    return std::make_shared<GeodesicDistributionMethod> ("hamza03", "Hamza03", fps, computeMu2Histogram,
                                                         jensenShannonDivergence);
  if (name == "memoli05")
    return std::make_shared<GromovHausdorffMethod> (options.signature);
  if (name == "depth")
    return std::make_shared<DepthImageMethod> ();
  if (name == "d2")
    return std::make_shared<D2Method> (options.signature.seed);
  if (name == "esf")
    return std::make_shared<ESFMethod> ();
  if (auto spectral = detail::makeSpectralRetrievalMethod (name, options))
    return spectral;
  std::string known;
  for (const auto &n : retrievalMethodNames ())
    known += (known.empty () ? "" : ",") + n;
  error = "unknown method '" + name + "'; -methods takes a comma-separated list of " + known;
  return nullptr;
}
} // namespace isomatch
} // namespace pcl
