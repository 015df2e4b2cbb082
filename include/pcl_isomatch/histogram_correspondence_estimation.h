#pragma once

#include <pcl_isomatch/signature_matching.h>

#include <pcl/correspondence.h>
#include <pcl/memory.h>
#include <pcl/point_cloud.h>

#include <limits>
#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Corresponds the histograms of two GDM signatures one to one, by the exact
  * minimum-cost perfect matching of their χ² distances (Ruggeri & Saupe 2008, §5).
  *
  * Used like pcl::registration::CorrespondenceEstimation:
  * \code
  * pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<16>> est;
  * est.setInputSource (source_signature);
  * est.setInputTarget (target_signature);
  * pcl::Correspondences correspondences;
  * est.determineCorrespondences (correspondences);
  * const double delta_h = est.getDissimilarity ();
  * \endcode
  * Each correspondence is {index_query = i, index_match = π(i), distance = χ² of the pair}.
  *
  * The class is standalone rather than derived from
  * pcl::registration::CorrespondenceEstimationBase: that base builds k-d trees over the source
  * and the target for nearest-neighbour queries, which a global assignment never makes, and it
  * would pull in pcl_registration and a FLANN instantiation for histogram points for nothing.
  *
  * PointT needs a `float histogram[]` field and a static `descriptorSize ()`, as
  * GDMHistogram<B> and pcl::Histogram<N> have. GDMHistogram<8>, <16>, <32>, <48> and <64> are
  * instantiated in the library; include the impl header for other types.
  */
template <typename PointT>
class HistogramCorrespondenceEstimation
{
public:
  using Ptr = shared_ptr<HistogramCorrespondenceEstimation<PointT>>;
  using ConstPtr = shared_ptr<const HistogramCorrespondenceEstimation<PointT>>;

  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief Provide the source signature (its rows are the correspondences' queries).
    * \param[in] cloud one histogram per reference point
    */
  inline void
  setInputSource (const PointCloudConstPtr &cloud)
  {
    source_ = cloud;
  }

  /** \brief Get the source signature. */
  inline PointCloudConstPtr
  getInputSource () const
  {
    return (source_);
  }

  /** \brief Provide the target signature (its rows are the correspondences' matches).
    * \param[in] cloud one histogram per reference point, as many as the source has
    */
  inline void
  setInputTarget (const PointCloudConstPtr &cloud)
  {
    target_ = cloud;
  }

  /** \brief Get the target signature. */
  inline PointCloudConstPtr
  getInputTarget () const
  {
    return (target_);
  }

  /** \brief Match all source histograms to all target histograms one to one, minimising the
    * sum of χ² distances, and report the matched pairs.
    *
    * The matching always runs over all rows; \a max_distance only filters what is reported.
    * It is compared with the χ² distance itself (unlike CorrespondenceEstimation, which
    * squares it to compare with squared Euclidean distances). On an error (no input, empty or
    * differently sized signatures, invalid bins) a PCL_ERROR is printed, \a correspondences is
    * left empty, getDissimilarity () returns NaN, and false is returned.
    * \param[out] correspondences {i, π(i), χ²} for every source row i with χ² ≤ max_distance
    * \param[in] max_distance the largest χ² distance to report
    * \return true on success
    */
  bool
  determineCorrespondences (pcl::Correspondences &correspondences,
                            double max_distance = std::numeric_limits<double>::max ());

  /** \brief Same as determineCorrespondences: a perfect matching is a bijection, so every pair
    * it contains is already reciprocal (target π(i) has source i as its only match).
    * \param[out] correspondences {i, π(i), χ²} for every source row i with χ² ≤ max_distance
    * \param[in] max_distance the largest χ² distance to report
    * \return true on success
    */
  bool
  determineReciprocalCorrespondences (pcl::Correspondences &correspondences,
                                      double max_distance = std::numeric_limits<double>::max ());

  /** \brief The dissimilarity δh (eq. 4) of the last determination: the sum of the χ²
    * distances of all matched pairs, whatever max_distance filtered; NaN before the first
    * determination and after a failed one.
    */
  inline double
  getDissimilarity () const
  {
    return (dissimilarity_);
  }

  /** \brief A copy of this estimator, sharing the input clouds. */
  inline Ptr
  clone () const
  {
    return (Ptr (new HistogramCorrespondenceEstimation<PointT> (*this)));
  }

  /** \brief The class name, used in error messages. */
  inline const std::string &
  getClassName () const
  {
    return (class_name_);
  }

protected:
  /** \brief The class name. */
  std::string class_name_ = "HistogramCorrespondenceEstimation";

  /** \brief The source signature. */
  PointCloudConstPtr source_;

  /** \brief The target signature. */
  PointCloudConstPtr target_;

  /** \brief δh of the last determination. */
  double dissimilarity_ = std::numeric_limits<double>::quiet_NaN ();
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/histogram_correspondence_estimation.hpp>
#endif
