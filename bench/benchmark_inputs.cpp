#include "benchmark_inputs.h"

#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/surface_loading.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace fs = std::filesystem;

BenchmarkInputs::BenchmarkInputs (const BenchOptions &options) : options_ (options) {}

std::string
BenchmarkInputs::sourceName () const
{
  return hasData () ? "TOSCA" : "synthetic collection";
}

std::string
BenchmarkInputs::signatureShape () const
{
  return hasData () ? "cat0" : "figure0";
}

std::pair<std::string, std::string>
BenchmarkInputs::matchShapes () const
{
  return hasData () ? std::make_pair (std::string ("cat0"), std::string ("cat1"))
                    : std::make_pair (std::string ("figure0"), std::string ("figure1"));
}

bool
BenchmarkInputs::sampleShape (const std::string &shape, std::size_t points, pcl::PointCloud<pcl::PointNormal> &surface,
                              std::string &error)
{
  if (hasData ())
  {
    SurfaceLoadingOptions loading;
    loading.samples = points;
    return loadSurface ((fs::path (options_.data_folder) / (shape + ".ply")).string (), loading, surface, error);
  }

  if (synthetic_.empty () && !makeSyntheticCollection ({}, synthetic_, error))
    return false;
  const auto member = std::find_if (synthetic_.begin (), synthetic_.end (),
                                    [&shape] (const SyntheticShape &s) { return s.name == shape; });
  if (member == synthetic_.end ())
  {
    error = "the synthetic collection has no shape '" + shape + "'";
    return false;
  }
  SurfelSampling sampling;
  sampling.setInputMesh (pcl::make_shared<pcl::PolygonMesh> (member->mesh));
  sampling.setNumberOfSamples (points);
  if (!sampling.compute (surface))
  {
    error = "cannot sample the synthetic shape '" + shape + "'";
    return false;
  }
  return true;
}

bool
BenchmarkInputs::cachedSignature (const std::string &shape, int reference_points, bool paper_variant,
                                  RowMajorMatrixXf &signature, std::string &error)
{
  // The folder name holds every setting that shapes the signature, so no two settings share a file.
  const std::string source = hasData () ? fs::path (options_.data_folder).lexically_normal ().filename ().string ()
                                        : std::string ("synthetic");
  const fs::path folder = fs::path (options_.cache_folder) / (source + "_samples" + std::to_string (kSignatureSamples) +
                                                              "_n" + std::to_string (reference_points) + "_b" +
                                                              std::to_string (kBins) + (paper_variant ? "_paper" : ""));
  const std::string path = (folder / (shape + ".pcd")).string ();

  SignatureParameters parameters = paper_variant ? paperSignatureParameters () : SignatureParameters ();
  parameters.reference_points = reference_points;
  parameters.bins = kBins;
  // A row holds the B bins, then the local bins and the spectrum values of the default variant.
  const int columns = parameters.bins + parameters.local_bins + parameters.spectrum_values;
  std::error_code ec;
  if (fs::is_regular_file (path, ec) && loadSignature (path, signature, error) &&
      signature.rows () == reference_points && signature.cols () == columns)
    return true;

  std::fprintf (stderr, "pcl_isomatch_bench: computing the signature of %s (N = %d), cached in %s\n", shape.c_str (),
                reference_points, folder.string ().c_str ());
  pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
  if (!sampleShape (shape, kSignatureSamples, *surface, error))
    return false;
  SignatureResult result;
  if (!computeSignature (surface, parameters, result, error))
  {
    error = "cannot compute the signature of " + shape + ": " + error;
    return false;
  }
  signature = std::move (result.signature);

  fs::create_directories (folder, ec);
  if (ec)
  {
    error = "cannot create the cache folder '" + folder.string () + "': " + ec.message () +
            "; pass another with --cache=DIR";
    return false;
  }
  return saveSignature (path, signature, error);
}

bool
BenchmarkInputs::signatureESIG (std::size_t points, GeodesicGraph &graph, std::string &error)
{
  pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
  if (!sampleShape (signatureShape (), points, *surface, error))
    return false;
  const SignatureParameters defaults;
  ESIGEstimation<pcl::PointNormal, pcl::PointNormal> esig;
  esig.setInputCloud (surface);
  esig.setInputNormals (surface);
  esig.setKSearch (defaults.k);
  esig.setMaxNormalAngle (defaults.max_normal_angle);
  if (esig.compute (graph))
    return true;
  error = "the eSIG of the benchmark surface could not be built";
  return false;
}

bool
BenchmarkInputs::matchSignatures (int reference_points, bool paper_variant, const RowMajorMatrixXf *&x,
                                  const RowMajorMatrixXf *&y, std::string &error)
{
  const auto key = std::make_pair (reference_points, paper_variant);
  auto found = match_signatures_.find (key);
  if (found == match_signatures_.end ())
  {
    std::pair<RowMajorMatrixXf, RowMajorMatrixXf> pair;
    const auto shapes = matchShapes ();
    if (!cachedSignature (shapes.first, reference_points, paper_variant, pair.first, error) ||
        !cachedSignature (shapes.second, reference_points, paper_variant, pair.second, error))
      return false;
    found = match_signatures_.emplace (key, std::move (pair)).first;
  }
  x = &found->second.first;
  y = &found->second.second;
  return true;
}

bool
BenchmarkInputs::collectionSignatures (const std::vector<RowMajorMatrixXf> *&signatures,
                                       const std::vector<std::string> *&names, std::string &error)
{
  if (!hasData ())
  {
    error = "no TOSCA folder: pass --data=DIR or set PCL_ISOMATCH_DATA";
    return false;
  }
  if (collection_.empty ())
  {
    std::vector<std::string> stems;
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator (options_.data_folder, ec))
      if (entry.is_regular_file () && lowercaseExtension (entry.path ().string ()) == ".ply")
        stems.push_back (entry.path ().stem ().string ());
    if (ec || stems.empty ())
    {
      error = "no .ply mesh in '" + options_.data_folder + "'; pass the TOSCA folder with --data=DIR";
      return false;
    }
    std::sort (stems.begin (), stems.end ());

    std::vector<RowMajorMatrixXf> computed (stems.size ());
    for (std::size_t i = 0; i < stems.size (); ++i)
      if (!cachedSignature (stems[i], kCollectionReferencePoints, false, computed[i], error))
        return false;
    collection_ = std::move (computed);
    collection_names_ = std::move (stems);
  }
  signatures = &collection_;
  names = &collection_names_;
  return true;
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
