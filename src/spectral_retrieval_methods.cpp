#include "spectral_retrieval_methods.h"

#include <pcl_isomatch/dissimilarity_matrix.h>
#include <pcl_isomatch/mesh_laplacian.h>
#include <pcl_isomatch/point_cloud_laplacian.h>
#include <pcl_isomatch/poisson_disk_thinning.h>
#include <pcl_isomatch/spectral_descriptors.h>

#include "retrieval_method_support.h"

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/search/kdtree.h>

#include <cmath>

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
// Reuter et al.'s ShapeDNA and the baseline: the 50 smallest non-zero eigenvalues.
constexpr int kShapeDNAEigenvalues = 50;
// Every spectral method shares one set of eigenpairs per shape: the zero one and 50 more.
constexpr int kSpectralPairs = kShapeDNAEigenvalues + 1;
// A cloud's Laplacian is built on at most this many of its points (PoissonDiskThinning): twice a
// TOSCA mesh's vertices, at about a quarter of a 30,000-point cloud's eigenpair time
// (BM_LaplacianEigenpairs in docs/BENCHMARKS.md).
constexpr std::size_t kSpectralMaxPoints = 10000;
// The spectral matching method's global term: ShapeDNA of the 20 smallest, which ranks TOSCA-76
// better than the 50 (shapedna20 against shapedna in docs/RESULTS.md; chosen on all 76 shapes,
// so not a held-out choice).
constexpr int kGlobalSpectrumEigenvalues = 20;
// Reference points of the spectral matching method, fixed from a prototype on the even-numbered
// TOSCA shapes; the parameter study does not sweep them yet.
constexpr int kSpectralReferencePoints = 128;
// Diffusion times of its heat kernel rows, log-spaced in the unit-area form between the times at
// which the 50th and, times kLongestTimeShare, the first eigenfunction have decayed by 10⁻⁴ (Sun
// et al.'s 4 ln 10 / λ), with λ̃ₖ from Weyl's law, 4πk on a surface of unit area: the same times
// for every shape, so that rows of different shapes compare.
constexpr int kHeatKernelTimes = 8;
constexpr double kLongestTimeShare = 0.25;
// The weights of the global spectrum and of size against δh: the middle of the weights with the
// highest first tier on the even-numbered shapes of TOSCA-76 (bench/spectral_weights.py, whose
// table docs/RESULTS.md holds, with the odd-numbered shapes' scores).
constexpr double kSpectrumWeight = 8.0;
constexpr double kSizeWeight = 256.0;

// The eigenpairs of a shape: of its mesh's cotangent Laplacian, or of its points' own.
bool
sharedEigenpairs (const ShapeSurface &surface, LaplacianEigenpairs &eigenpairs, std::string &error)
{
  if (surface.eigenpairs)
  {
    const auto found = surface.eigenpairs->find (kSpectralPairs);
    if (found != surface.eigenpairs->end ())
    {
      eigenpairs = found->second;
      return true;
    }
  }
  LaplaceBeltramiOperator laplacian;
  pcl::Indices kept;
  if (surface.mesh)
  {
    if (!buildMeshLaplacian (*surface.mesh, laplacian, error))
      return false;
  }
  else
  {
    PoissonDiskThinning<pcl::PointNormal> thinning;
    thinning.setInputCloud (surface.points);
    thinning.setMaxPoints (kSpectralMaxPoints);
    pcl::PointCloud<pcl::PointNormal> thinned;
    if (!thinning.compute (kept))
    {
      error = "the cloud could not be thinned for its Laplacian";
      return false;
    }
    pcl::copyPointCloud (*surface.points, kept, thinned);
    if (!buildPointCloudLaplacian (thinned, kDefaultLaplacianNeighbours, laplacian, error))
      return false;
    // Rows name the surface's own points, as for a cloud used whole.
    for (int &vertex : laplacian.vertices)
      vertex = static_cast<int> (kept[static_cast<std::size_t> (vertex)]);
  }
  if (!computeLaplacianEigenpairs (laplacian, kSpectralPairs, eigenpairs, error))
    return false;
  if (surface.eigenpairs)
    surface.eigenpairs->emplace (kSpectralPairs, eigenpairs);
  return true;
}

// How sharedEigenpairs computes them, for the descriptor cache's key.
std::string
describeEigenpairSource ()
{
  return "laplacian=mesh_cotangent,else_cloud_k=" + std::to_string (kDefaultLaplacianNeighbours) + "_plane30_thinned_to=" +
         std::to_string (kSpectralMaxPoints) +
         " eigenpairs=" + std::to_string (kSpectralPairs);
}

// The eigenpairs' row nearest to each of \a points: the operator is on the mesh's vertices, or on
// the points it kept, and the reference points are surfels.
std::vector<int>
nearestRows (const ShapeSurface &surface, const LaplacianEigenpairs &eigenpairs, const pcl::Indices &points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr rows (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  if (surface.mesh)
    pcl::fromPCLPointCloud2 (surface.mesh->cloud, vertices);
  else
    pcl::copyPointCloud (*surface.points, vertices);
  for (const int v : eigenpairs.vertices)
    rows->push_back (vertices[static_cast<std::size_t> (v)]);
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud (rows);
  std::vector<int> nearest;
  pcl::Indices found (1);
  std::vector<float> squared_distances (1);
  for (const pcl::index_t p : points)
  {
    pcl::PointXYZ query;
    query.getVector3fMap () = (*surface.points)[static_cast<std::size_t> (p)].getVector3fMap ();
    tree.nearestKSearch (query, 1, found, squared_distances);
    nearest.push_back (found[0]);
  }
  return nearest;
}

Eigen::VectorXd
heatKernelRowTimes ()
{
  const double first = 4.0 * std::log (10.0) / (4.0 * M_PI * kShapeDNAEigenvalues);
  const double last = kLongestTimeShare * 4.0 * std::log (10.0) / (4.0 * M_PI);
  return Eigen::VectorXd::LinSpaced (kHeatKernelTimes, std::log (first), std::log (last)).array ().exp ();
}

// Reuter et al.'s ShapeDNA: the first eigenvalues, compared by the Euclidean distance of λᵢ / i.
class ShapeDNAMethod : public DescriptorDistanceMethod
{
public:
  ShapeDNAMethod (std::string name, std::string title, int count, bool scale_invariant)
  : DescriptorDistanceMethod ([] (const SignatureMatrix &a, const SignatureMatrix &b) {
      return shapeDNADistance (a.row (0).transpose ().cast<double> (), b.row (0).transpose ().cast<double> ());
    }),
    name_ (std::move (name)), title_ (std::move (title)), count_ (count), scale_invariant_ (scale_invariant)
  {}
  std::string getName () const override { return name_; }
  std::string getTitle () const override { return title_; }
  std::string
  describeParameters () const override
  {
    return name_ + " " + describeEigenpairSource () + " eigenvalues=" + std::to_string (count_) +
           (scale_invariant_ ? " times_area" : " raw");
  }
  bool
  describe (const ShapeSurface &surface, SignatureMatrix &descriptor, std::string &error) const override
  {
    LaplacianEigenpairs eigenpairs;
    if (!sharedEigenpairs (surface, eigenpairs, error))
      return false;
    descriptor = shapeDNA (eigenpairs, count_, scale_invariant_).transpose ().cast<float> ();
    return true;
  }

private:
  std::string name_, title_;
  int count_;
  bool scale_invariant_;
};

// The paper's architecture with spectral rows: N farthest reference points, each described by its
// unit-area heat kernel signature normalised to sum 1, compared by χ² and exact matching (δh), plus
// spectrum_weight × the ShapeDNA distance of the 20 smallest eigenvalues times the area, plus
// size_weight × |ln (√A₁ / √A₂)| when size is kept.
//
// The descriptor's rows: N heat kernel rows, then the 20 eigenvalues row after row (the last row
// padded with zeros), then one row holding the area in its first column.
class SpectralMatchingMethod : public RetrievalMethod
{
public:
  SpectralMatchingMethod (std::string name, std::string title, const SignatureParameters &parameters,
                          double spectrum_weight, double size_weight)
  : name_ (std::move (name)), title_ (std::move (title)),
    parameters_ (gdmOnly (parameters, kSpectralReferencePoints)), spectrum_weight_ (spectrum_weight),
    size_weight_ (size_weight)
  {}
  std::string getName () const override { return name_; }
  std::string getTitle () const override { return title_; }
  std::string
  describeParameters () const override
  {
    // The weights only enter the dissimilarity, so descriptors are shared across weights.
    return "spectral_matching " + describeSignatureParameters (parameters_) + " " + describeEigenpairSource () +
           " hks_times=" + std::to_string (kHeatKernelTimes) + "x" + std::to_string (kLongestTimeShare) +
           " unit_area row_sum_1 shapedna=" + std::to_string (kGlobalSpectrumEigenvalues) + " " + describeAreaSource ();
  }

  bool
  describe (const ShapeSurface &surface, SignatureMatrix &descriptor, std::string &error) const override
  {
    SignatureResult result;
    LaplacianEigenpairs eigenpairs;
    double area = 0.0;
    if (!sharedSignature (surface, parameters_, result, error) || !sharedEigenpairs (surface, eigenpairs, error) ||
        !describeArea (surface, area, error))
      return false;
    Eigen::MatrixXd rows = heatKernelSignature (eigenpairs, nearestRows (surface, eigenpairs, result.reference_indices),
                                                heatKernelRowTimes (), SpectralScale::UNIT_AREA);
    rows = rows.array ().colwise () / rows.rowwise ().sum ().array ();
    const Eigen::VectorXd spectrum = shapeDNA (eigenpairs, kGlobalSpectrumEigenvalues, true);
    const Eigen::Index n = rows.rows (), spectrum_rows = spectrumRows ();
    descriptor = SignatureMatrix::Zero (n + spectrum_rows + 1, kHeatKernelTimes);
    descriptor.topRows (n) = rows.cast<float> ();
    for (Eigen::Index k = 0; k < spectrum.size (); ++k)
      descriptor (n + k / kHeatKernelTimes, k % kHeatKernelTimes) = static_cast<float> (spectrum (k));
    descriptor (n + spectrum_rows, 0) = static_cast<float> (area);
    return true;
  }

  bool
  dissimilarityMatrix (const std::vector<SignatureMatrix> &descriptors, int threads,
                       Eigen::MatrixXd &dissimilarity, std::string &error) const override
  {
    const Eigen::Index extra = spectrumRows () + 1;
    std::vector<SignatureMatrix> rows;
    std::vector<Eigen::VectorXd> spectra;
    std::vector<double> areas;
    for (const auto &d : descriptors)
    {
      if (d.rows () <= extra || d.cols () != kHeatKernelTimes || !(d (d.rows () - 1, 0) > 0.f))
      {
        error = name_ + " descriptors are not of this version's layout; delete the cache folder and run again";
        return false;
      }
      const Eigen::Index n = d.rows () - extra;
      rows.push_back (d.topRows (n));
      Eigen::VectorXd spectrum (kGlobalSpectrumEigenvalues);
      for (Eigen::Index k = 0; k < spectrum.size (); ++k)
        spectrum (k) = d (n + k / kHeatKernelTimes, k % kHeatKernelTimes);
      spectra.push_back (spectrum);
      areas.push_back (d (d.rows () - 1, 0));
    }
    if (!computeDissimilarityMatrix (rows, threads, dissimilarity, error))
      return false;
    for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
      for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
        if (i != j)
          dissimilarity (i, j) += spectrum_weight_ * shapeDNADistance (spectra[i], spectra[j]) +
                                  size_weight_ * logSizeDifference (areas[i], areas[j]);
    return true;
  }

private:
  static Eigen::Index
  spectrumRows ()
  {
    return (kGlobalSpectrumEigenvalues + kHeatKernelTimes - 1) / kHeatKernelTimes;
  }

  std::string name_, title_;
  SignatureParameters parameters_;
  double spectrum_weight_, size_weight_;
};
} // namespace

std::vector<std::string>
spectralRetrievalMethodNames ()
{
  return {"spectral", "spectral_size", "hks", "shapedna", "shapedna_size", "shapedna20"};
}

RetrievalMethod::Ptr
makeSpectralRetrievalMethod (const std::string &name, const SignatureOptions &options)
{
  SignatureParameters fps = options.signature;
  fps.sampling = SamplingMethod::FARTHEST_POINT;
  if (name == "spectral")
    return std::make_shared<SpectralMatchingMethod> ("spectral", "Spectral matching", fps, kSpectrumWeight, 0.0);
  if (name == "spectral_size")
    return std::make_shared<SpectralMatchingMethod> ("spectral_size", "Spectral matching + area", fps, kSpectrumWeight,
                                                     kSizeWeight);
  if (name == "hks")
    return std::make_shared<SpectralMatchingMethod> ("hks", "HKS rows alone", fps, 0.0, 0.0);
  if (name == "shapedna")
    return std::make_shared<ShapeDNAMethod> ("shapedna", "ShapeDNA", kShapeDNAEigenvalues, true);
  if (name == "shapedna_size")
    return std::make_shared<ShapeDNAMethod> ("shapedna_size", "ShapeDNA, size kept", kShapeDNAEigenvalues, false);
  if (name == "shapedna20")
    return std::make_shared<ShapeDNAMethod> ("shapedna20", "ShapeDNA K = 20", kGlobalSpectrumEigenvalues, true);
  return nullptr;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
