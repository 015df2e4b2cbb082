#include <pcl_isomatch/impl/signature_pipeline.hpp>
#include <pcl_isomatch/signature_pipeline.h>

namespace pcl
{
namespace isomatch
{
bool
computeSignature (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &surface, const SignatureParameters &parameters,
                  SignatureResult &result, std::string &error)
{
  return computeSignatureStages<pcl::PointNormal, pcl::PointNormal> (surface, nullptr, surface, nullptr, parameters,
                                                                     result, error);
}

template bool
computeSignatureStages<pcl::PointNormal, pcl::PointNormal> (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &,
                                                            const pcl::IndicesConstPtr &,
                                                            const pcl::PointCloud<pcl::PointNormal>::ConstPtr &,
                                                            const pcl::search::Search<pcl::PointNormal>::Ptr &,
                                                            const SignatureParameters &, SignatureResult &,
                                                            std::string &);
template bool
computeSignatureStages<pcl::PointXYZ, pcl::Normal> (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr &,
                                                    const pcl::IndicesConstPtr &,
                                                    const pcl::PointCloud<pcl::Normal>::ConstPtr &,
                                                    const pcl::search::Search<pcl::PointXYZ>::Ptr &,
                                                    const SignatureParameters &, SignatureResult &, std::string &);
} // namespace isomatch
} // namespace pcl
