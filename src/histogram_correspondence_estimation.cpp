#include <pcl_isomatch/histogram_correspondence_estimation.h>
#include <pcl_isomatch/impl/histogram_correspondence_estimation.hpp>
#include <pcl_isomatch/point_types.h>

template class pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<8>>;
template class pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<16>>;
template class pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<32>>;
template class pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<48>>;
template class pcl::isomatch::HistogramCorrespondenceEstimation<pcl::isomatch::GDMHistogram<64>>;
