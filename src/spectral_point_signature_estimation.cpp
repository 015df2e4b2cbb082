#include <pcl_isomatch/impl/spectral_point_signature_estimation.hpp>

template class pcl::isomatch::HeatKernelSignatureEstimation<pcl::PointXYZ, pcl::isomatch::HeatKernelSignature<8>>;
template class pcl::isomatch::HeatKernelSignatureEstimation<pcl::PointXYZ, pcl::isomatch::HeatKernelSignature<16>>;
template class pcl::isomatch::HeatKernelSignatureEstimation<pcl::PointNormal, pcl::isomatch::HeatKernelSignature<8>>;
template class pcl::isomatch::HeatKernelSignatureEstimation<pcl::PointNormal, pcl::isomatch::HeatKernelSignature<16>>;
template class pcl::isomatch::WaveKernelSignatureEstimation<pcl::PointXYZ, pcl::isomatch::WaveKernelSignature<16>>;
template class pcl::isomatch::WaveKernelSignatureEstimation<pcl::PointXYZ, pcl::isomatch::WaveKernelSignature<32>>;
template class pcl::isomatch::WaveKernelSignatureEstimation<pcl::PointNormal, pcl::isomatch::WaveKernelSignature<16>>;
template class pcl::isomatch::WaveKernelSignatureEstimation<pcl::PointNormal, pcl::isomatch::WaveKernelSignature<32>>;
