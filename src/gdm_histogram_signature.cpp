#include <pcl_isomatch/gdm_histogram_signature.h>
#include <pcl_isomatch/impl/gdm_histogram_signature.hpp>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

static_assert (pcl::isomatch::kDefaultSignatureColumns == 48,
               "PCL_ISOMATCH_GDM_ROW_TYPES and point_types.h must register the default rows' width");

#define PCL_INSTANTIATE_GDMHistogramSignatureWithOwnNormals(T, OutT)                                                   \
  template class pcl::isomatch::GDMHistogramSignature<T, T, OutT>;
#define PCL_INSTANTIATE_GDMHistogramSignature(T, NT, OutT)                                                             \
  template class pcl::isomatch::GDMHistogramSignature<T, NT, OutT>;
PCL_INSTANTIATE_PRODUCT (GDMHistogramSignatureWithOwnNormals,
                         (PCL_ISOMATCH_ORIENTED_POINT_TYPES)(PCL_ISOMATCH_GDM_ROW_TYPES))
PCL_INSTANTIATE_PRODUCT (GDMHistogramSignature, ((pcl::PointXYZ)) ((pcl::Normal)) (PCL_ISOMATCH_GDM_ROW_TYPES))
