#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/impl/esig_estimation.hpp>
#include <pcl_isomatch/point_types.h>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

#define PCL_INSTANTIATE_ESIGEstimationWithOwnNormals(T) template class pcl::isomatch::ESIGEstimation<T, T>;
PCL_INSTANTIATE (ESIGEstimationWithOwnNormals, PCL_ISOMATCH_ORIENTED_POINT_TYPES)
template class pcl::isomatch::ESIGEstimation<pcl::PointXYZ, pcl::Normal>;
