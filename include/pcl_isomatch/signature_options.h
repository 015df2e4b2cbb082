#pragma once

#include <pcl_isomatch/signature_pipeline.h>
#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surface_loading.h>

#include <string>
#include <vector>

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

/** \brief Print the lines of -h that describe SignatureOptions, with their defaults. */
void
printSignatureOptionsHelp ();

/** \brief Print the line of -h that describes -method, for the apps that take it. */
void
printSignatureMethodHelp ();

/** \brief Whether an app takes -method: the retrieval app names its methods with -methods. */
enum class MethodOption
{
  ABSENT,
  ACCEPTED
};

/** \brief Read SignatureOptions from the command line.
  * \param[in] argc, argv the program's arguments
  * \param[out] options the parsed options (defaults where an option is absent)
  * \param[out] error one line naming the bad option and its allowed values
  * \param[in] method_option ACCEPTED reads -method, and then refuses the GDM signature's own
  * options with a spectral method
  * \return false when a value is out of range or malformed
  */
bool
parseSignatureOptions (int argc, char **argv, SignatureOptions &options, std::string &error,
                       MethodOption method_option = MethodOption::ABSENT);

/** \brief The names of the options parseSignatureOptions reads, all of which take a value; an
  * app that takes -method adds it. */
std::vector<std::string>
signatureOptionNames ();

/** \brief One line describing the surface and GDM options, for logs and cached results. */
std::string
describeSignatureOptions (const SignatureOptions &options);

/** \brief One line naming options.method and every setting of that method's signature, for the
  * logs of the apps that take -method. */
std::string
describeSignatureMethod (const SignatureOptions &options);
} // namespace isomatch
} // namespace pcl
