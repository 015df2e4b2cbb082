#include "spectral_retrieval_methods.h"

#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/spectral_descriptors.h>
#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/spectral_signature.h>

#include "retrieval_method_support.h"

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

// The eigenpairs of a shape, shared by every spectral method (all use the same count): of its
// mesh's cotangent Laplacian, or of its points' own.
bool
sharedEigenpairs (const ShapeSurface &surface, const SpectralSignatureParameters &parameters,
                  LaplacianEigenpairs &eigenpairs, std::string &error)
{
  if (surface.eigenpairs)
  {
    const auto found = surface.eigenpairs->find (parameters.eigenpairs);
    if (found != surface.eigenpairs->end ())
    {
      eigenpairs = found->second;
      return true;
    }
  }
  if (!computeSurfaceEigenpairs (surface.points, surface.mesh, parameters, eigenpairs, error))
    return false;
  if (surface.eigenpairs)
    surface.eigenpairs->emplace (parameters.eigenpairs, eigenpairs);
  return true;
}

// Reuter et al.'s ShapeDNA: the first eigenvalues, compared by the Euclidean distance of λᵢ / i.
class ShapeDNAMethod : public DescriptorDistanceMethod
{
public:
  ShapeDNAMethod (std::string name, std::string title, const SpectralSignatureParameters &parameters, int count,
                  bool scale_invariant)
      : DescriptorDistanceMethod ([] (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b) {
          return shapeDNADistance (a.row (0).transpose ().cast<double> (), b.row (0).transpose ().cast<double> ());
        }),
        name_ (std::move (name)), title_ (std::move (title)), parameters_ (parameters), count_ (count),
        scale_invariant_ (scale_invariant)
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
    return name_ + " " + describeSurfaceEigenpairs (parameters_) + " eigenvalues=" + std::to_string (count_) +
           (scale_invariant_ ? " times_area" : " raw");
  }
  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    LaplacianEigenpairs eigenpairs;
    if (!sharedEigenpairs (surface, parameters_, eigenpairs, error))
      return false;
    descriptor.rows = shapeDNA (eigenpairs, count_, scale_invariant_).transpose ().cast<float> ();
    return true;
  }

private:
  std::string name_, title_;
  SpectralSignatureParameters parameters_;
  int count_;
  bool scale_invariant_;
};

// The spectral signature (spectral_signature.h) as a retrieval method, its descriptor packed
// (packSpectralSignature) and compared by computeSpectralDissimilarityMatrix.
class SpectralMatchingMethod : public RetrievalMethod
{
public:
  SpectralMatchingMethod (std::string name, std::string title, const SpectralSignatureParameters &parameters,
                          const SpectralMatchingWeights &weights)
      : name_ (std::move (name)), title_ (std::move (title)), parameters_ (parameters), weights_ (weights)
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
    // The weights only enter the dissimilarity, so descriptors are shared across weights.
    return describeSpectralSignatureParameters (parameters_);
  }

  bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const override
  {
    SignatureResult reference;
    LaplacianEigenpairs eigenpairs;
    double area = 0.0;
    // One shape per thread: the retrieval parallelises over shapes.
    SignatureParameters reference_parameters = spectralReferenceParameters (parameters_);
    reference_parameters.threads = 1;
    if (!sharedSignature (surface, reference_parameters, reference, error) ||
        !sharedEigenpairs (surface, parameters_, eigenpairs, error) || !describeArea (surface, area, error))
      return false;
    SpectralSignature signature;
    assembleSpectralSignature (*surface.points, surface.mesh, eigenpairs, reference.reference_indices, area,
                               parameters_, signature);
    descriptor.rows = packSpectralSignature (signature);
    return true;
  }

  bool
  dissimilarityMatrix (const std::vector<ShapeDescriptor> &descriptors, int threads, Eigen::MatrixXd &dissimilarity,
                       std::string &error) const override
  {
    std::vector<SpectralSignature> signatures;
    return unpack (descriptors, signatures, error) &&
           computeSpectralDissimilarityMatrix (signatures, weights_, threads, dissimilarity, error);
  }

  bool
  queryDissimilarityMatrix (const std::vector<ShapeDescriptor> &queries, const std::vector<ShapeDescriptor> &gallery,
                            int threads, Eigen::MatrixXd &dissimilarity, std::string &error) const override
  {
    std::vector<SpectralSignature> query_signatures, gallery_signatures;
    return unpack (queries, query_signatures, error) && unpack (gallery, gallery_signatures, error) &&
           computeSpectralQueryDissimilarityMatrix (query_signatures, gallery_signatures, weights_, threads,
                                                    dissimilarity, error);
  }

private:
  bool
  unpack (const std::vector<ShapeDescriptor> &descriptors, std::vector<SpectralSignature> &signatures,
          std::string &error) const
  {
    signatures.resize (descriptors.size ());
    for (std::size_t d = 0; d < descriptors.size (); ++d)
      if (!unpackSpectralSignature (descriptors[d].rows, signatures[d], error))
      {
        error =
            name_ + " descriptor " + std::to_string (d) + " is " + error + "; delete the cache folder and run again";
        return false;
      }
    return true;
  }

  std::string name_, title_;
  SpectralSignatureParameters parameters_;
  SpectralMatchingWeights weights_;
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
  const SpectralSignatureParameters &spectral = options.spectral;
  SpectralMatchingWeights rows_alone;
  rows_alone.spectrum = 0.0;
  if (name == "spectral")
    return std::make_shared<SpectralMatchingMethod> ("spectral", "Spectral matching", spectral,
                                                     SpectralMatchingWeights ());
  if (name == "spectral_size")
    return std::make_shared<SpectralMatchingMethod> ("spectral_size", "Spectral matching + area", spectral,
                                                     sizeKeptSpectralWeights ());
  if (name == "hks")
    return std::make_shared<SpectralMatchingMethod> ("hks", "HKS rows alone", spectral, rows_alone);
  if (name == "shapedna")
    return std::make_shared<ShapeDNAMethod> ("shapedna", "ShapeDNA", spectral, kShapeDNAEigenvalues, true);
  if (name == "shapedna_size")
    return std::make_shared<ShapeDNAMethod> ("shapedna_size", "ShapeDNA, size kept", spectral, kShapeDNAEigenvalues,
                                             false);
  if (name == "shapedna20")
    return std::make_shared<ShapeDNAMethod> ("shapedna20", "ShapeDNA K = 20", spectral, kDefaultSpectrumEigenvalues,
                                             true);
  return nullptr;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
