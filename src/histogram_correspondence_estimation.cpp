#include <pcl_isomatch/histogram_correspondence_estimation.h>
#include <pcl_isomatch/impl/histogram_correspondence_estimation.hpp>
#include <pcl_isomatch/point_types.h>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HistogramCorrespondenceEstimation(T)                                                           \
  template class pcl::isomatch::HistogramCorrespondenceEstimation<T>;
PCL_INSTANTIATE (HistogramCorrespondenceEstimation, PCL_ISOMATCH_GDM_ROW_TYPES)
