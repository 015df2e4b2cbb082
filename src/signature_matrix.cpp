#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/signature_matrix.h>

#include "io_support.h"
#include "pcd_reading.h"
#include "signature_file_fields.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <new>

namespace pcl
{
namespace isomatch
{
namespace detail
{
bool
readSignatureField (const std::string &path, const char *field_name, RowMajorMatrixXf &signature, std::string &error)
{
  if (!detail::checkInputFile (path, "signature", error))
    return false;
  pcl::PCLPointCloud2 blob;
  std::string reason;
  bool read = false;
  try
  {
    const detail::QuietConsole quiet;
    read = detail::readPcd (path, blob, reason);
  }
  catch (const std::bad_alloc &)
  {
    reason = "not enough memory to hold it";
  }
  if (!read)
  {
    error = "cannot read signature '" + path + "': not a readable .pcd file (" + reason +
            "); regenerate it with pcl_isomatch_signature";
    return false;
  }
  const pcl::PCLPointField *field = nullptr;
  for (const auto &f : blob.fields)
    if (f.name == field_name)
      field = &f;
  if (field == nullptr || field->datatype != pcl::PCLPointField::FLOAT32 || field->count == 0)
  {
    error = "'" + path + "' is a .pcd file but not a signature (no float field '" + std::string (field_name) +
            "'); compute one with pcl_isomatch_signature";
    return false;
  }
  const std::size_t rows = static_cast<std::size_t> (blob.width) * blob.height;
  if (rows == 0)
  {
    error = "signature '" + path + "' holds no histograms; recompute it with pcl_isomatch_signature";
    return false;
  }
  // PCL takes the sizes of a header on trust: the histograms must lie inside each point and the
  // points inside the data (found by fuzzing: a SIZE smaller than the bins read past the end).
  const std::size_t bins = field->count, width = blob.width, height = blob.height;
  if (field->offset + sizeof (float) * bins > blob.point_step || width * blob.point_step > blob.row_step ||
      blob.data.size () < height * blob.row_step)
  {
    error = "cannot read signature '" + path +
            "': its header's sizes do not match its data; it is corrupt, "
            "regenerate it with pcl_isomatch_signature";
    return false;
  }
  RowMajorMatrixXf loaded (static_cast<Eigen::Index> (rows), static_cast<Eigen::Index> (bins));
  for (std::size_t i = 0; i < rows; ++i)
  {
    const std::uint8_t *point =
        blob.data.data () + (i / width) * blob.row_step + (i % width) * blob.point_step + field->offset;
    std::memcpy (loaded.row (static_cast<Eigen::Index> (i)).data (), point, sizeof (float) * bins);
  }
  signature = std::move (loaded);
  return true;
}

bool
writeSignatureField (const std::string &path, const char *field_name, const RowMajorMatrixXf &signature,
                     std::string &error)
{
  pcl::PCLPointCloud2 blob;
  blob.width = static_cast<std::uint32_t> (signature.rows ());
  blob.height = 1;
  blob.is_dense = true;
  pcl::PCLPointField field;
  field.name = field_name;
  field.offset = 0;
  field.datatype = pcl::PCLPointField::FLOAT32;
  field.count = static_cast<std::uint32_t> (signature.cols ());
  blob.fields.push_back (field);
  blob.point_step = static_cast<std::uint32_t> (sizeof (float) * signature.cols ());
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize (static_cast<std::size_t> (blob.row_step));
  std::memcpy (blob.data.data (), signature.data (), blob.data.size ());

  return writeFileAtomically (
      path,
      [&blob] (const std::string &temporary) {
        // The caller reports one line; PCL's own message would be a second.
        const QuietConsole quiet;
        pcl::PCDWriter writer;
        return writer.writeBinary (temporary, blob) == 0;
      },
      error);
}
} // namespace detail

bool
loadSignature (const std::string &path, RowMajorMatrixXf &signature, std::string &error)
{
  RowMajorMatrixXf loaded;
  if (!detail::readSignatureField (path, detail::kGDMSignatureField, loaded, error))
    return false;
  // Written as !(0 <= bin <= 1) so that NaN fails too. Signatures are normalised histograms;
  // larger values would overflow the χ² costs of matching.
  if (!(loaded.array () >= 0.f && loaded.array () <= 1.f).all ())
  {
    error = "signature '" + path +
            "' holds bins that are negative, above 1, NaN or infinite (its histograms "
            "must be normalised); recompute it with pcl_isomatch_signature";
    return false;
  }
  signature = std::move (loaded);
  return true;
}

bool
loadDescriptor (const std::string &path, RowMajorMatrixXf &descriptor, std::string &error)
{
  RowMajorMatrixXf loaded;
  if (!detail::readSignatureField (path, detail::kGDMSignatureField, loaded, error))
    return false;
  if (!loaded.allFinite ())
  {
    error = "descriptor '" + path + "' holds NaN or infinite values; delete it to have it computed again";
    return false;
  }
  descriptor = std::move (loaded);
  return true;
}

bool
saveSignature (const std::string &path, const RowMajorMatrixXf &signature, std::string &error)
{
  return detail::writeSignatureField (path, detail::kGDMSignatureField, signature, error);
}
} // namespace isomatch
} // namespace pcl
