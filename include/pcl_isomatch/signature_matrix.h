#pragma once

#include <pcl_isomatch/point_types.h>
#include <pcl_isomatch/row_major_matrix.h>

#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Copy a cloud of histogram points into an N×B matrix.
  *
  * A signature is an N×B RowMajorMatrixXf whose row i is the histogram of reference point i. The
  * matching and retrieval code works on this run-time sized form, so a collection can be
  * processed with any bin count; the pcl::Feature classes produce PointCloud<GDMHistogram<B>>,
  * which converts to and from it.
  */
template <typename PointT>
RowMajorMatrixXf
toSignatureMatrix (const pcl::PointCloud<PointT> &cloud)
{
  constexpr int bins = PointT::descriptorSize ();
  RowMajorMatrixXf matrix (static_cast<Eigen::Index> (cloud.size ()), bins);
  for (std::size_t i = 0; i < cloud.size (); ++i)
    for (int b = 0; b < bins; ++b)
      matrix (static_cast<Eigen::Index> (i), b) = cloud[i].histogram[b];
  return matrix;
}

/** \brief Copy an N×B matrix into a cloud of histogram points; B must equal the point's size.
  * \return false (and an untouched cloud) when the column count does not match.
  */
template <typename PointT>
bool
fromSignatureMatrix (const RowMajorMatrixXf &matrix, pcl::PointCloud<PointT> &cloud)
{
  constexpr int bins = PointT::descriptorSize ();
  if (matrix.cols () != bins)
    return false;
  cloud.resize (static_cast<std::size_t> (matrix.rows ()));
  cloud.width = static_cast<std::uint32_t> (matrix.rows ());
  cloud.height = 1;
  cloud.is_dense = true;
  for (Eigen::Index i = 0; i < matrix.rows (); ++i)
    for (int b = 0; b < bins; ++b)
      cloud[static_cast<std::size_t> (i)].histogram[b] = matrix (i, b);
  return true;
}

/** \brief Read a signature .pcd (field `gdm_histogram`, any registered or unregistered count).
  *
  * Its rows are normalised histograms, so a file with a bin outside [0, 1] (negative, too large,
  * NaN or infinite) is refused, as is one with no rows or a header declaring more data than the
  * file holds.
  * \param[in] path the .pcd file
  * \param[out] signature the N×B matrix
  * \param[out] error a one-line reason when reading fails: what, which file, what to do
  * \return true on success
  */
bool
loadSignature (const std::string &path, RowMajorMatrixXf &signature, std::string &error);

/** \brief Read a descriptor that saveSignature wrote: a signature file whose values may be any
  * finite numbers (a retrieval method's descriptor need not be a histogram, e.g. it may carry a
  * surface area). Refused like loadSignature, except that only NaN and infinite values are.
  * \param[in] path the .pcd file
  * \param[out] descriptor the matrix
  * \param[out] error a one-line reason when reading fails: what, which file, what to do
  * \return true on success
  */
bool
loadDescriptor (const std::string &path, RowMajorMatrixXf &descriptor, std::string &error);

/** \brief Write a signature as a binary .pcd of GDMHistogram points, atomically.
  * \return true on success; on failure \a error says why and no file is left at \a path.
  */
bool
saveSignature (const std::string &path, const RowMajorMatrixXf &signature, std::string &error);
} // namespace isomatch
} // namespace pcl
