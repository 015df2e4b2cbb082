#pragma once

#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/signature_options.h>
#include <pcl_isomatch/spectral_signature.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief What obtainSignature did to get a signature, and how long each stage took. */
struct SignatureSourceReport
{
  bool from_signature_file = false;
  SurfaceLoadingReport surface;
  std::size_t surface_points = 0;
  /** The GDM signature's stages. */
  double esig_seconds = 0, fps_seconds = 0, histogram_seconds = 0;
  /** The spectral signature's: eSIG with the reference points, Laplacian with its eigenpairs. */
  double reference_seconds = 0, eigenpair_seconds = 0;
};

/** \brief True when \a path is a .pcd whose header has the `gdm_histogram` field (a GDM
  * signature) or the `spectral_signature` field (a spectral one). */
bool
isSignatureFile (const std::string &path);

/** \brief Read a signature file, or load a mesh / cloud and compute its signature.
  * \param[in] path a signature .pcd, a mesh (.ply/.obj/.off) or a cloud (.pcd/.ply)
  * \param[in] options how to sample the surface and compute the signature
  * \param[out] signature the N×B signature
  * \param[out] report what was done and the time of each stage
  * \param[out] error one line: what failed, which file, what to do
  */
bool
obtainSignature (const std::string &path, const SignatureOptions &options, RowMajorMatrixXf &signature,
                 SignatureSourceReport &report, std::string &error);

/** \brief Read a spectral signature file, or load a mesh / cloud and compute its spectral
  * signature (options.spectral), with the mesh's own Laplacian and area for a mesh.
  * \param[in] path a spectral signature .pcd, a mesh (.ply/.obj/.off) or a cloud (.pcd/.ply)
  * \param[in] options how to sample the surface and compute the signature
  * \param[out] signature the signature (no reference indices when read from a file)
  * \param[out] report what was done and the time of each stage
  * \param[out] error one line: what failed, which file, what to do
  */
bool
obtainSpectralSignature (const std::string &path, const SignatureOptions &options, SpectralSignature &signature,
                         SignatureSourceReport &report, std::string &error);
} // namespace isomatch
} // namespace pcl
