#include <pcl_isomatch/impl/laplace_beltrami_spectrum.hpp>

template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointXYZ, pcl::isomatch::ShapeDNASpectrum<20>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointXYZ, pcl::isomatch::ShapeDNASpectrum<30>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointXYZ, pcl::isomatch::ShapeDNASpectrum<50>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointXYZ, pcl::isomatch::ShapeDNASpectrum<100>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointNormal, pcl::isomatch::ShapeDNASpectrum<20>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointNormal, pcl::isomatch::ShapeDNASpectrum<30>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointNormal, pcl::isomatch::ShapeDNASpectrum<50>>;
template class pcl::isomatch::LaplaceBeltramiSpectrum<pcl::PointNormal, pcl::isomatch::ShapeDNASpectrum<100>>;
