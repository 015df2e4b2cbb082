// The settings of the GDM signature: one set of rules, and one table naming every setting.
#include <pcl_isomatch/signature_parameters.h>

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace
{
using namespace pcl::isomatch;

// One broken setting and the field validate () must name for it.
struct BrokenSetting
{
  std::function<void (SignatureParameters &)> change;
  std::string field;
};
} // namespace

TEST (SignatureParameters, DefaultsAndThePapersSettingsAreValid)
{
  EXPECT_FALSE (SignatureParameters ().validate ()) << SignatureParameters ().validate ().field;
  EXPECT_FALSE (paperSignatureParameters ().validate ()) << paperSignatureParameters ().validate ().field;
  EXPECT_EQ (signatureColumns (SignatureParameters ()), kDefaultSignatureColumns);
  EXPECT_EQ (signatureColumns (paperSignatureParameters ()), paperSignatureParameters ().bins);
}

TEST (SignatureParameters, ValidateNamesTheBrokenSetting)
{
  const std::vector<BrokenSetting> broken = {
      {[] (SignatureParameters &p) { p.reference_points = 1; }, "n"},
      {[] (SignatureParameters &p) { p.bins = 0; }, "bins"},
      {[] (SignatureParameters &p) { p.bins = 1025; }, "bins"},
      {[] (SignatureParameters &p) { p.k = 0; }, "k"},
      {[] (SignatureParameters &p) { p.max_normal_angle = 0.f; }, "angle"},
      {[] (SignatureParameters &p) { p.max_normal_angle = 4.f; }, "angle"},
      {[] (SignatureParameters &p) { p.threads = -1; }, "threads"},
      {[] (SignatureParameters &p) { p.spectrum_values = p.reference_points + 1; }, "spectrum"},
      {[] (SignatureParameters &p) { p.local_bins = -1; }, "local_bins"},
      {[] (SignatureParameters &p) { p.centrality_classes = 65; }, "centrality"},
      {[] (SignatureParameters &p) { p.max_graph_points = p.reference_points - 1; }, "graph_points"},
      {[] (SignatureParameters &p) { p.histogram_source = HistogramSource::REFERENCE_POINTS; }, "spectrum"},
  };
  for (const BrokenSetting &setting : broken)
  {
    SignatureParameters parameters;
    setting.change (parameters);
    const ParameterProblem problem = parameters.validate ();
    EXPECT_EQ (problem.field, setting.field) << problem.requirement;
    EXPECT_FALSE (problem.requirement.empty ());
    EXPECT_NE (findSignatureParameterField (problem.field), nullptr) << problem.field;
  }
  // The surface-only parts are refused one by one without the surface histograms.
  SignatureParameters paper = paperSignatureParameters ();
  paper.local_bins = 4;
  EXPECT_EQ (paper.validate ().field, "local_bins");
  paper = paperSignatureParameters ();
  paper.centrality_classes = 2;
  EXPECT_EQ (paper.validate ().field, "centrality");
}

TEST (SignatureParameters, EveryFieldReadsBackWhatItWrites)
{
  std::set<std::string> names;
  for (const SignatureParameterField &field : signatureParameterFields ())
  {
    EXPECT_TRUE (names.insert (field.name).second) << field.name;
    EXPECT_FALSE (field.help.empty ()) << field.name;
    for (const SignatureParameters &parameters : {SignatureParameters (), paperSignatureParameters ()})
    {
      SignatureParameters copy;
      EXPECT_EQ (field.assign (field.value (parameters), copy), "") << field.name;
      EXPECT_EQ (field.value (copy), field.value (parameters)) << field.name;
    }
    SignatureParameters unchanged;
    EXPECT_NE (field.assign ("not-a-value", unchanged), "") << field.name;
  }
}

TEST (SignatureParameters, EverySettingButTheThreadsReachesTheDescription)
{
  // The description keys cached results: a change of any setting the signature depends on must
  // show in it, and the thread count, which changes no bit, must not.
  const std::string defaults = describeSignatureParameters (SignatureParameters ());
  for (const SignatureParameterField &field : signatureParameterFields ())
  {
    SignatureParameters changed;
    const std::string other = field.name == std::string ("variant")    ? "paper"
                              : field.name == std::string ("range")    ? "max"
                              : field.name == std::string ("sampling") ? "us"
                              : field.name == std::string ("angle")    ? "45"
                                                                       : "7";
    ASSERT_EQ (field.assign (other, changed), "") << field.name;
    if (field.described)
      EXPECT_NE (describeSignatureParameters (changed), defaults) << field.name;
    else
      EXPECT_EQ (describeSignatureParameters (changed), defaults) << field.name;
  }
  EXPECT_EQ (defaults, "n=256 bins=16 k=6 angle=30 sampling=fps seed=0 graph_points=30000 histograms=surface "
                       "range=mean local_bins=16 centrality_classes=0 spectrum_values=16");
}
