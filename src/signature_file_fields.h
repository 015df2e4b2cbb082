#pragma once
// Signature files of every kind: one float field of a .pcd, one row per point; internal.

#include <pcl_isomatch/signature_matrix.h>

#include <string>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief The field of a GDM signature file (saveSignature) and of a spectral one. */
constexpr const char *kGDMSignatureField = "gdm_histogram";
constexpr const char *kSpectralSignatureField = "spectral_signature";

/** \brief The rows of the float field \a field_name of a .pcd, whatever their values; refused
  * with one line for a missing, unreadable, truncated or corrupt file or a missing field. */
bool
readSignatureField (const std::string &path, const char *field_name, RowMajorMatrixXf &signature, std::string &error);

/** \brief Write \a signature as a binary .pcd of one float field, atomically. */
bool
writeSignatureField (const std::string &path, const char *field_name, const RowMajorMatrixXf &signature,
                     std::string &error);
} // namespace detail
} // namespace isomatch
} // namespace pcl
