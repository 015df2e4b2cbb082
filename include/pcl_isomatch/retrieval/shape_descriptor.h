#pragma once
// What a retrieval method keeps of one shape, and how the descriptor cache lays it out.
#include <pcl_isomatch/row_major_matrix.h>

#include <Eigen/Core>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief One shape's descriptor under a retrieval method: the rows it compares (histograms,
  * eigenvalues, a depth image…) and, apart from them, values of the whole shape that only
  * enter the dissimilarity (fps_area's surface area). */
struct ShapeDescriptor
{
  RowMajorMatrixXf rows;
  /** Empty for most methods; RetrievalMethod::getGlobalValueCount () values otherwise. */
  Eigen::RowVectorXf global;
};

/** \brief The descriptor as the cache stores it: the rows, then one row per global value, the
  * value in its first column and zeros after it. */
RowMajorMatrixXf
storedDescriptor (const ShapeDescriptor &descriptor);

/** \brief The descriptor of a stored matrix (storedDescriptor) whose last \a global_values rows
  * are global values.
  * \param[in] stored the matrix as read from the cache
  * \param[in] global_values how many of its last rows hold global values
  * \param[out] descriptor the rows and the global values
  * \param[out] error one line, set when the matrix has no rows left for them or a global row
  * is not one value followed by zeros
  */
bool
descriptorFromStored (const RowMajorMatrixXf &stored, int global_values, ShapeDescriptor &descriptor,
                      std::string &error);
} // namespace isomatch
} // namespace pcl
