#pragma once

#include <pcl_isomatch/gdm_histogram_signature.h>
#include <pcl_isomatch/impl/signature_pipeline.hpp>

#include <pcl/console/print.h>

#include <string>

namespace pcl
{
namespace isomatch
{
template <typename PointInT, typename PointNT, typename PointOutT>
void
GDMHistogramSignature<PointInT, PointNT, PointOutT>::compute (PointCloudOut &output)
{
  // Like ESFEstimation: a global descriptor sizes the output itself (N points, not one per
  // input point), so Feature::compute's resizing is bypassed.
  last_ = SignatureResult ();
  output.clear ();
  output.is_dense = false;
  // initCompute creates a k-d tree when none is given; the eSIG's own grid answers the same
  // queries faster, so only a structure the user gave is passed on.
  user_search_ = tree_ && tree_ != made_search_;
  if (!pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>::initCompute ())
    return;
  if (!user_search_)
    made_search_ = tree_;
  output.header = input_->header;
  computeFeature (output);
  pcl::Feature<PointInT, PointOutT>::deinitCompute ();
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
GDMHistogramSignature<PointInT, PointNT, PointOutT>::computeFeature (PointCloudOut &output)
{
  if (surface_ != input_)
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] a search surface other than the input is not supported; describe the "
               "surface itself with setInputCloud ().\n",
               getClassName ().c_str ());
    return;
  }
  const SignatureParameters parameters = getParameters ();
  if (const ParameterProblem problem = parameters.validate ())
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the setting %s must be %s.\n", getClassName ().c_str (),
               problem.field.c_str (), problem.requirement.c_str ());
    return;
  }
  if (signatureColumns (parameters) != PointOutT::descriptorSize ())
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] the settings give rows of %lld values (%d bins, %d centrality classes, "
               "%d local bins, %d spectrum values), but the output point type holds %d; use "
               "GDMHistogram<%lld> or settings whose rows fit it.\n",
               getClassName ().c_str (), signatureColumns (parameters), parameters.bins, parameters.centrality_classes,
               parameters.local_bins, parameters.spectrum_values, PointOutT::descriptorSize (),
               signatureColumns (parameters));
    return;
  }
  std::string error;
  SignatureResult result;
  if (!computeSignatureStages<PointInT, PointNT> (input_, fake_indices_ ? pcl::IndicesConstPtr () : indices_, normals_,
                                                  user_search_ ? tree_ : nullptr, parameters, result, error))
  {
    PCL_ERROR ("[pcl::isomatch::%s::compute] %s.\n", getClassName ().c_str (), error.c_str ());
    return;
  }
  fromSignatureMatrix (result.signature, output);
  last_ = std::move (result);
}
} // namespace isomatch
} // namespace pcl
