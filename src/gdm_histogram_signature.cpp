#include <pcl_isomatch/gdm_histogram_signature.h>
#include <pcl_isomatch/impl/gdm_histogram_signature.hpp>

#include <pcl/point_types.h>

template class pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal, pcl::isomatch::GDMHistogram<8>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal,
                                                    pcl::isomatch::GDMHistogram<16>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal,
                                                    pcl::isomatch::GDMHistogram<32>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal,
                                                    pcl::isomatch::GDMHistogram<48>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal,
                                                    pcl::isomatch::GDMHistogram<64>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointXYZ, pcl::Normal, pcl::isomatch::GDMHistogram<16>>;
template class pcl::isomatch::GDMHistogramSignature<pcl::PointXYZ, pcl::Normal, pcl::isomatch::GDMHistogram<48>>;
