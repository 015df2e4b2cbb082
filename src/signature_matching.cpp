#include <pcl_isomatch/chi_square_distance.h>
#include <pcl_isomatch/linear_assignment.h>
#include <pcl_isomatch/signature_matching.h>

#include "value_range.h"

namespace pcl
{
namespace isomatch
{
namespace
{
std::string
shapeOf (const RowMajorMatrixXf &signature)
{
  return std::to_string (signature.rows ()) + "×" + std::to_string (signature.cols ());
}

/** χ² compares histograms: a negative or non-finite bin would make eq. 3 meaningless. */
bool
holdsHistograms (const RowMajorMatrixXf &signature)
{
  const detail::ValueRange range = detail::valueRange (signature.data (), static_cast<std::size_t> (signature.size ()));
  return range.finite () && range.lowest >= 0.f;
}
} // namespace

bool
matchSignatures (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, SignatureMatch &match, std::string &error)
{
  if (x.size () == 0 || y.size () == 0)
  {
    error = "cannot match an empty signature (" + shapeOf (x) + " vs " + shapeOf (y) +
            "); compute it again with pcl_isomatch_signature";
    return false;
  }
  if (x.rows () != y.rows () || x.cols () != y.cols ())
  {
    error = "signatures differ in size: " + shapeOf (x) + " vs " + shapeOf (y) +
            "; compute both with the same -n and -bins";
    return false;
  }
  if (!holdsHistograms (x) || !holdsHistograms (y))
  {
    error = "a signature holds negative, NaN or infinite bins; compute it again with "
            "pcl_isomatch_signature";
    return false;
  }

  // Kept per thread: a fresh N × N matrix for every pair would take its page faults anew.
  thread_local RowMajorMatrixXf cost;
  chiSquareCostMatrix (x, y, cost);
  std::vector<int> assignment;
  double dissimilarity = 0.;
  if (!solveLinearAssignment (cost, assignment, dissimilarity, error))
  {
    // Only reachable when χ² overflows float, for bins far larger than a histogram's.
    error = "cannot match the signatures: " + error;
    return false;
  }

  match.costs.resize (assignment.size ());
  for (std::size_t i = 0; i < assignment.size (); ++i)
    match.costs[i] = cost (static_cast<Eigen::Index> (i), assignment[i]);
  match.assignment = std::move (assignment);
  match.dissimilarity = dissimilarity;
  return true;
}
} // namespace isomatch
} // namespace pcl
