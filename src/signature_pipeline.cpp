#include <pcl_isomatch/impl/signature_pipeline.hpp>
#include <pcl_isomatch/signature_pipeline.h>

#include <cmath>
#include <sstream>

namespace pcl
{
namespace isomatch
{
SignatureParameters
paperSignatureParameters ()
{
  SignatureParameters parameters;
  parameters.histogram_source = HistogramSource::REFERENCE_POINTS;
  parameters.histogram_range = HistogramRange::MAXIMUM;
  parameters.local_bins = 0;
  parameters.centrality_classes = 0;
  parameters.spectrum_values = 0;
  parameters.max_normal_angle = kDefaultMaxNormalAngle;
  return parameters;
}

std::string
describeSignatureParameters (const SignatureParameters &parameters)
{
  std::ostringstream line;
  line << "n=" << parameters.reference_points << " bins=" << parameters.bins << " k=" << parameters.k
       << " angle=" << parameters.max_normal_angle * 180.0 / M_PI
       << " sampling=" << (parameters.sampling == SamplingMethod::UNIFORM ? "us" : "fps") << " seed=" << parameters.seed
       << " graph_points=" << parameters.max_graph_points
       << " histograms=" << (parameters.histogram_source == HistogramSource::SURFACE ? "surface" : "reference")
       << " range=" << (parameters.histogram_range == HistogramRange::MEAN ? "mean" : "max")
       << " local_bins=" << parameters.local_bins << " centrality_classes=" << parameters.centrality_classes
       << " spectrum_values=" << parameters.spectrum_values;
  return line.str ();
}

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
