#pragma once

#include <pcl_isomatch/histogram_correspondence_estimation.h>
#include <pcl_isomatch/signature_matrix.h>

#include <pcl/console/print.h>

namespace pcl
{
namespace isomatch
{
template <typename PointT>
bool
HistogramCorrespondenceEstimation<PointT>::determineCorrespondences (pcl::Correspondences &correspondences,
                                                                     double max_distance)
{
  correspondences.clear ();
  dissimilarity_ = std::numeric_limits<double>::quiet_NaN ();
  if (!source_ || !target_)
  {
    PCL_ERROR ("[pcl::isomatch::%s::determineCorrespondences] no input %s; call %s first\n", getClassName ().c_str (),
               source_ ? "target" : "source", source_ ? "setInputTarget" : "setInputSource");
    return (false);
  }

  SignatureMatch match;
  std::string error;
  if (!matchSignatures (toSignatureMatrix (*source_), toSignatureMatrix (*target_), match, error))
  {
    PCL_ERROR ("[pcl::isomatch::%s::determineCorrespondences] %s\n", getClassName ().c_str (), error.c_str ());
    return (false);
  }

  correspondences.reserve (match.assignment.size ());
  for (std::size_t i = 0; i < match.assignment.size (); ++i)
    if (match.costs[i] <= max_distance)
      correspondences.emplace_back (static_cast<pcl::index_t> (i), static_cast<pcl::index_t> (match.assignment[i]),
                                    match.costs[i]);
  dissimilarity_ = match.dissimilarity;
  return (true);
}

template <typename PointT>
bool
HistogramCorrespondenceEstimation<PointT>::determineReciprocalCorrespondences (pcl::Correspondences &correspondences,
                                                                               double max_distance)
{
  return (determineCorrespondences (correspondences, max_distance));
}
} // namespace isomatch
} // namespace pcl
