#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/signature_source.h>

#include "pcd_reading.h"
#include "signature_file_fields.h"

#include <algorithm>
#include <filesystem>

namespace pcl
{
namespace isomatch
{
bool
isSignatureFile (const std::string &path)
{
  std::error_code ec;
  if (!isPCDPath (path) || !std::filesystem::is_regular_file (path, ec))
    return false;

  std::vector<std::string> fields;
  // Read without PCL, so a corrupt signature is still recognised and reported as one.
  if (!detail::readPcdFieldNames (path, fields))
    return false;
  return std::find (fields.begin (), fields.end (), detail::kGDMSignatureField) != fields.end () ||
         std::find (fields.begin (), fields.end (), detail::kSpectralSignatureField) != fields.end ();
}

namespace
{
bool
isSpectralSignatureFile (const std::string &path)
{
  std::vector<std::string> fields;
  return isSignatureFile (path) && detail::readPcdFieldNames (path, fields) &&
         std::find (fields.begin (), fields.end (), detail::kSpectralSignatureField) != fields.end ();
}

// The surface a signature is computed from, with what loading it did in the report; null on failure.
pcl::PointCloud<pcl::PointNormal>::Ptr
loadSignatureSurface (const std::string &path, const SignatureOptions &options, SignatureSourceReport &report,
                      std::string &error)
{
  pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
  if (!loadSurface (path, options.surface, *surface, error, &report.surface))
    return nullptr;
  report.surface_points = surface->size ();
  return surface;
}
} // namespace

bool
obtainSignature (const std::string &path, const SignatureOptions &options, RowMajorMatrixXf &signature,
                 SignatureSourceReport &report, std::string &error)
{
  report = SignatureSourceReport ();
  if (isSpectralSignatureFile (path))
  {
    error = "'" + path +
            "' is a spectral signature, not a GDM histogram one; match it with -method spectral (the "
            "default), or compute a GDM one with pcl_isomatch_signature -method gdm";
    return false;
  }
  if (isSignatureFile (path))
  {
    report.from_signature_file = true;
    return loadSignature (path, signature, error);
  }

  const pcl::PointCloud<pcl::PointNormal>::Ptr surface = loadSignatureSurface (path, options, report, error);
  if (!surface)
    return false;
  SignatureResult result;
  if (!computeSignature (surface, options.signature, result, error))
  {
    error = "cannot compute the signature of '" + path + "': " + error;
    return false;
  }
  report.esig_seconds = result.esig_seconds;
  report.fps_seconds = result.fps_seconds;
  report.histogram_seconds = result.histogram_seconds;
  signature = std::move (result.signature);
  return true;
}

bool
obtainSpectralSignature (const std::string &path, const SignatureOptions &options, SpectralSignature &signature,
                         SignatureSourceReport &report, std::string &error)
{
  report = SignatureSourceReport ();
  if (isSignatureFile (path))
  {
    report.from_signature_file = true;
    return loadSpectralSignature (path, signature, error);
  }

  const pcl::PointCloud<pcl::PointNormal>::Ptr surface = loadSignatureSurface (path, options, report, error);
  if (!surface)
    return false;
  if (!computeSpectralSignature (surface, report.surface.mesh, report.surface.mesh_area, options.spectral, signature,
                                 error))
  {
    error = "cannot compute the spectral signature of '" + path + "': " + error;
    return false;
  }
  report.reference_seconds = signature.reference_seconds;
  report.eigenpair_seconds = signature.eigenpair_seconds;
  return true;
}
} // namespace isomatch
} // namespace pcl
