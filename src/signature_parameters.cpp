#include <pcl_isomatch/detail/text_values.h>
#include <pcl_isomatch/signature_parameters.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace pcl
{
namespace isomatch
{
namespace
{
constexpr double kDegreesPerRadian = 180.0 / M_PI;

template <typename Value>
std::string
text (const Value &value)
{
  std::ostringstream line;
  line << value;
  return line.str ();
}

// Field accessors, one set per kind of setting: a member pointer picks the setting.
template <int SignatureParameters::*Member>
std::string
integerValue (const SignatureParameters &parameters)
{
  return text (parameters.*Member);
}

template <int SignatureParameters::*Member>
std::string
assignInteger (const std::string &words, SignatureParameters &parameters)
{
  return detail::parseWholeInteger (words.c_str (), parameters.*Member) ? "" : "an integer";
}

std::string
seedValue (const SignatureParameters &parameters)
{
  return text (parameters.seed);
}

std::string
assignSeed (const std::string &words, SignatureParameters &parameters)
{
  return detail::parseWholeInteger (words.c_str (), parameters.seed) ? "" : "a non-negative integer";
}

std::string
graphPointsValue (const SignatureParameters &parameters)
{
  return text (parameters.max_graph_points);
}

std::string
assignGraphPoints (const std::string &words, SignatureParameters &parameters)
{
  return detail::parseWholeInteger (words.c_str (), parameters.max_graph_points) ? "" : "a non-negative integer";
}

std::string
angleValue (const SignatureParameters &parameters)
{
  return text (parameters.max_normal_angle * 180.0 / M_PI);
}

std::string
assignAngle (const std::string &words, SignatureParameters &parameters)
{
  double degrees = 0.0;
  if (!detail::parseFiniteNumber (words.c_str (), degrees))
    return "a finite number";
  parameters.max_normal_angle = static_cast<float> (degrees / kDegreesPerRadian);
  return {};
}

std::string
samplingValue (const SignatureParameters &parameters)
{
  return parameters.sampling == SamplingMethod::UNIFORM ? "us" : "fps";
}

std::string
assignSampling (const std::string &words, SignatureParameters &parameters)
{
  if (words != "fps" && words != "us")
    return "fps or us";
  parameters.sampling = words == "us" ? SamplingMethod::UNIFORM : SamplingMethod::FARTHEST_POINT;
  return {};
}

std::string
variantValue (const SignatureParameters &parameters)
{
  return parameters.histogram_source == HistogramSource::SURFACE ? "surface" : "paper";
}

std::string
describedVariant (const SignatureParameters &parameters)
{
  return parameters.histogram_source == HistogramSource::SURFACE ? "surface" : "reference";
}

std::string
assignVariant (const std::string &words, SignatureParameters &parameters)
{
  if (words != "paper" && words != "surface")
    return "paper or surface";
  parameters.histogram_source = words == "surface" ? HistogramSource::SURFACE : HistogramSource::REFERENCE_POINTS;
  return {};
}

std::string
rangeValue (const SignatureParameters &parameters)
{
  return parameters.histogram_range == HistogramRange::MEAN ? "mean" : "max";
}

std::string
assignRange (const std::string &words, SignatureParameters &parameters)
{
  if (words != "max" && words != "mean")
    return "max or mean";
  parameters.histogram_range = words == "mean" ? HistogramRange::MEAN : HistogramRange::MAXIMUM;
  return {};
}

template <int SignatureParameters::*Member>
SignatureParameterField
integerField (const char *name, const char *key, std::string help, bool gdm_only)
{
  return {name, key, std::move (help), gdm_only, integerValue<Member>, integerValue<Member>, assignInteger<Member>};
}
} // namespace

SignatureParameters
paperSignatureParameters ()
{
  SignatureParameters parameters;
  parameters.histogram_source = HistogramSource::REFERENCE_POINTS;
  parameters.histogram_range = HistogramRange::MAXIMUM;
  parameters.local_bins = 0;
  parameters.centrality_classes = 0;
  parameters.spectrum_values = 0;
  parameters.max_normal_angle = kPaperMaxNormalAngle;
  return parameters;
}

const std::vector<SignatureParameterField> &
signatureParameterFields ()
{
  // In the order of describeSignatureParameters, which keys cached results; threads last, as
  // the only setting the signature does not depend on.
  static const std::vector<SignatureParameterField> fields = {
      integerField<&SignatureParameters::reference_points> ("n", "n", "number of reference points N", false),
      integerField<&SignatureParameters::bins> ("bins", "bins", "histogram bins B per row", true),
      integerField<&SignatureParameters::k> ("k", "k", "k-th neighbour radius of the eSIG spheres", false),
      {"angle", "angle", "max angle between surfel normals of an eSIG edge, degrees", false, angleValue, angleValue,
       assignAngle},
      {"sampling", "sampling", "reference points by fps (geodesic farthest point) or us (uniform)", true, samplingValue,
       samplingValue, assignSampling},
      {"seed", "seed", "seed of every random choice (the surfels, uniform sampling)", false, seedValue, seedValue,
       assignSeed},
      {"graph_points", "graph_points", "thin larger clouds to X points before the eSIG, 0 = never", false,
       graphPointsValue, graphPointsValue, assignGraphPoints},
      {"variant", "histograms",
       "paper (histograms of the GDM rows, bins over [0, max]: the paper's method)\n"
       "or surface (histograms of the distances to every surface point, bins over\n"
       "[0, " +
           text (kMeanRangeFactor) + " × mean distance])",
       true, variantValue, describedVariant, assignVariant},
      {"range", "range", "max or mean: overrides where the variant's bins end", true, rangeValue, rangeValue,
       assignRange},
      integerField<&SignatureParameters::local_bins> (
          "local_bins", "local_bins",
          std::string ("with -variant surface, append a histogram of X bins of the distances below\n") +
              text (kLocalRangeFactor) + " × mean distance to each row",
          true),
      integerField<&SignatureParameters::centrality_classes> (
          "centrality", "centrality_classes",
          "with -variant surface, split each distance bin into X classes of how central the\n"
          "points are (X > 1)",
          true),
      integerField<&SignatureParameters::spectrum_values> (
          "spectrum", "spectrum_values",
          "with -variant surface, append the GDM's X largest normalised eigenvalue\n"
          "magnitudes to every row",
          true),
      {"threads", nullptr, "threads, 0 = all cores; results do not depend on it", false,
       integerValue<&SignatureParameters::threads>, nullptr, assignInteger<&SignatureParameters::threads>},
  };
  return fields;
}

const SignatureParameterField *
findSignatureParameterField (const std::string &name)
{
  const auto &fields = signatureParameterFields ();
  const auto found = std::find_if (fields.begin (), fields.end (),
                                   [&name] (const SignatureParameterField &field) { return name == field.name; });
  return found == fields.end () ? nullptr : &*found;
}

ParameterProblem
SignatureParameters::validate () const
{
  const bool surface = histogram_source == HistogramSource::SURFACE;
  if (reference_points < 2)
    return {"n", "at least 2 reference points"};
  if (bins < 1 || bins > 1024)
    return {"bins", "between 1 and 1024"};
  if (k < 1)
    return {"k", "at least 1"};
  if (!(max_normal_angle > 0.f && max_normal_angle <= static_cast<float> (M_PI)))
    return {"angle", "in (0, 180] degrees"};
  if (threads < 0)
    return {"threads", "0 (all cores) or a positive count"};
  if (spectrum_values < 0 || spectrum_values > reference_points || (spectrum_values > 0 && !surface))
    return {"spectrum", "between 0 and -n, and above 0 only with -variant surface"};
  if (local_bins < 0 || local_bins > 1024 || (local_bins > 0 && !surface))
    return {"local_bins", "between 0 and 1024, and above 0 only with -variant surface"};
  if (centrality_classes < 0 || centrality_classes > 64 || (centrality_classes > 1 && !surface))
    return {"centrality", "between 0 and 64, and above 1 only with -variant surface"};
  if (max_graph_points != 0 &&
      max_graph_points < std::max (static_cast<std::size_t> (reference_points), static_cast<std::size_t> (k) + 1))
    return {"graph_points", "0 (never thin) or at least -n and above -k"};
  return {};
}

std::string
describeSignatureParameters (const SignatureParameters &parameters)
{
  std::string line;
  for (const SignatureParameterField &field : signatureParameterFields ())
    if (field.described)
      line += (line.empty () ? "" : " ") + std::string (field.key) + "=" + field.described (parameters);
  return line;
}
} // namespace isomatch
} // namespace pcl
