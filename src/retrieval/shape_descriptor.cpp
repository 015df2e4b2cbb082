#include <pcl_isomatch/retrieval/shape_descriptor.h>

namespace pcl
{
namespace isomatch
{
RowMajorMatrixXf
storedDescriptor (const ShapeDescriptor &descriptor)
{
  const Eigen::Index rows = descriptor.rows.rows ();
  RowMajorMatrixXf stored = RowMajorMatrixXf::Zero (rows + descriptor.global.size (), descriptor.rows.cols ());
  stored.topRows (rows) = descriptor.rows;
  for (Eigen::Index g = 0; g < descriptor.global.size (); ++g)
    stored (rows + g, 0) = descriptor.global (g);
  return stored;
}

bool
descriptorFromStored (const RowMajorMatrixXf &stored, int global_values, ShapeDescriptor &descriptor,
                      std::string &error)
{
  const Eigen::Index rows = stored.rows () - global_values;
  if (global_values < 0 || rows < 1 || stored.cols () < 1)
  {
    error = "a descriptor of " + std::to_string (stored.rows ()) + " rows cannot hold " +
            std::to_string (global_values) + " global values after its rows";
    return false;
  }
  if (stored.cols () > 1 && !stored.bottomRightCorner (global_values, stored.cols () - 1).isZero (0.f))
  {
    error = "the last " + std::to_string (global_values) + " rows of the descriptor are not global values";
    return false;
  }
  descriptor.rows = stored.topRows (rows);
  descriptor.global = stored.bottomLeftCorner (global_values, 1).transpose ();
  return true;
}
} // namespace isomatch
} // namespace pcl
