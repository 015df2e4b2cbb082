#pragma once

#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surface_loading.h>

namespace pcl
{
namespace isomatch
{
/** \brief Which signature the apps compute and match (-method). */
enum class SignatureMethod
{
  /** The spectral signature, compared scale-invariantly (spectral_signature.h): the default,
    * because collections come in mixed units and it retrieves best of the scale-invariant ones. */
  SPECTRAL,
  /** The same signature, compared with its size term (for collections in one unit). */
  SPECTRAL_SIZE,
  /** The GDM histogram signature (signature_pipeline.h), the paper's with -variant paper. */
  GDM
};

/** \brief The options every app that computes signatures accepts, parsed once for all of them.
  *
  * -samples, -seed and -normal_k shape the surface; -n, -k, -angle, -graph_points and -threads
  * shape either signature; -bins, -sampling, -variant, -range, -local_bins, -centrality and
  * -spectrum only the GDM one. Defaults are those of SurfaceLoadingOptions, SignatureParameters
  * and SpectralSignatureParameters, so the apps and the library agree.
  */
struct SignatureOptions
{
  SurfaceLoadingOptions surface;
  /** The GDM signature's settings. */
  SignatureParameters signature;
  /** Read only by the apps that take -method (not the retrieval app, which takes -methods). */
  SignatureMethod method = SignatureMethod::SPECTRAL;
  /** The spectral signature's settings: the same graph settings, N = -n or its own default. */
  SpectralSignatureParameters spectral;
};

} // namespace isomatch
} // namespace pcl
