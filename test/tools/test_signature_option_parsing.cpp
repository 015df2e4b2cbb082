// The signature options of the apps: the variants, their ranges, local bins and thinning.
#include "command_line_arguments.h"
#include "signature_option_parsing.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

namespace
{
using namespace pcl::isomatch;

bool
parse (std::vector<std::string> words, SignatureOptions &options, std::string &error)
{
  words.insert (words.begin (), "app");
  command_line_test::Arguments args (std::move (words));
  return parseSignatureOptions (args.argc (), args.argv (), options, error);
}
} // namespace

TEST (SignatureOptions, DefaultsAreTheLibrarys)
{
  SignatureOptions options;
  std::string error;
  ASSERT_TRUE (parse ({}, options, error)) << error;
  EXPECT_EQ (describeSignatureParameters (options.signature), describeSignatureParameters (SignatureParameters ()));
  EXPECT_EQ (options.signature.threads, SignatureParameters ().threads);
}

TEST (SignatureOptions, PaperVariantIsThePapersMethod)
{
  SignatureOptions options;
  std::string error;
  ASSERT_TRUE (parse ({"-variant", "paper"}, options, error)) << error;
  const SignatureParameters paper = paperSignatureParameters ();
  EXPECT_EQ (options.signature.histogram_source, paper.histogram_source);
  EXPECT_EQ (options.signature.histogram_range, paper.histogram_range);
  EXPECT_EQ (options.signature.max_normal_angle, paper.max_normal_angle);
  EXPECT_EQ (paper.max_normal_angle, kPaperMaxNormalAngle);
  EXPECT_EQ (describeSignatureParameters (options.signature), describeSignatureParameters (paper));
}

TEST (SignatureOptions, RangeLocalBinsAndGraphPoints)
{
  SignatureOptions options;
  std::string error;
  ASSERT_TRUE (
      parse ({"-variant", "surface", "-range", "max", "-local_bins", "8", "-graph_points", "100000"}, options, error))
      << error;
  EXPECT_EQ (options.signature.histogram_source, HistogramSource::SURFACE);
  EXPECT_EQ (options.signature.histogram_range, HistogramRange::MAXIMUM);
  EXPECT_EQ (options.signature.local_bins, 8);
  EXPECT_EQ (options.signature.max_graph_points, 100000u);
  ASSERT_TRUE (parse ({"-variant", "paper", "-range", "mean"}, options, error)) << error;
  EXPECT_EQ (options.signature.histogram_source, HistogramSource::REFERENCE_POINTS);
  EXPECT_EQ (options.signature.histogram_range, HistogramRange::MEAN);
}

TEST (SignatureOptions, EveryParameterReachesTheDescription)
{
  // The description keys cached results: two settings that differ anywhere must differ in it.
  const std::vector<std::vector<std::string>> settings = {{},
                                                          {"-variant", "paper"},
                                                          {"-range", "max"},
                                                          {"-local_bins", "4"},
                                                          {"-centrality", "3"},
                                                          {"-spectrum", "8"},
                                                          {"-graph_points", "50000"},
                                                          {"-samples", "20000"},
                                                          {"-n", "128"},
                                                          {"-bins", "8"},
                                                          {"-k", "5"},
                                                          {"-angle", "45"},
                                                          {"-sampling", "us"},
                                                          {"-seed", "3"},
                                                          {"-normal_k", "12"}};
  std::vector<std::string> descriptions;
  for (const auto &words : settings)
  {
    SignatureOptions options;
    std::string error;
    ASSERT_TRUE (parse (words, options, error)) << error;
    const std::string line = describeSignatureOptions (options);
    for (const auto &other : descriptions)
      EXPECT_NE (line, other);
    descriptions.push_back (line);
  }
}

TEST (SignatureOptions, RefusesBadValuesInOneLine)
{
  const std::vector<std::vector<std::string>> refused = {{"-variant", "exact"},
                                                         {"-variant", ""},
                                                         {"-bins", ""},
                                                         {"-range", "median"},
                                                         {"-local_bins", "-1"},
                                                         {"-variant", "paper", "-local_bins", "4"},
                                                         {"-graph_points", "100"},
                                                         {"-variant", "paper", "-centrality", "3"},
                                                         {"-variant", "paper", "-spectrum", "4"}};
  for (const auto &words : refused)
  {
    SignatureOptions options;
    std::string error;
    EXPECT_FALSE (parse (words, options, error)) << words[0];
    EXPECT_NE (error.find (words[words.size () - 2]), std::string::npos) << error;
    EXPECT_EQ (error.find ('\n'), std::string::npos) << error;
  }
}

TEST (SignatureOptions, ParsedOptionsDefaultToTheSpectralMethodWithItsOwnReferencePoints)
{
  const char *defaults[] = {"app"};
  SignatureOptions options;
  std::string error;
  ASSERT_TRUE (parseSignatureOptions (1, const_cast<char **> (defaults), options, error, MethodOption::ACCEPTED));
  EXPECT_EQ (options.method, SignatureMethod::SPECTRAL);
  EXPECT_EQ (options.spectral.reference.reference_points, kDefaultSpectralReferencePoints);
  EXPECT_EQ (describeSpectralSignatureParameters (options.spectral),
             describeSpectralSignatureParameters (SpectralSignatureParameters ()));
  EXPECT_EQ (describeSignatureMethod (options).rfind ("method=spectral ", 0), 0u) << describeSignatureMethod (options);

  const char *paper[] = {"app", "-method", "paper", "-n", "64"};
  ASSERT_TRUE (parseSignatureOptions (5, const_cast<char **> (paper), options, error, MethodOption::ACCEPTED));
  EXPECT_EQ (options.method, SignatureMethod::GDM);
  EXPECT_EQ (describeSignatureParameters (options.signature), [] {
    SignatureParameters expected = paperSignatureParameters ();
    expected.reference_points = 64;
    return describeSignatureParameters (expected);
  }());

  const char *bins_with_spectral[] = {"app", "-bins", "8"};
  SignatureOptions refused;
  EXPECT_FALSE (
      parseSignatureOptions (3, const_cast<char **> (bins_with_spectral), refused, error, MethodOption::ACCEPTED));
  EXPECT_EQ (error, "option -bins shapes the GDM signature only; give it with -method gdm or paper");
  // The retrieval app has no -method: there -bins shapes its GDM methods.
  EXPECT_TRUE (parseSignatureOptions (3, const_cast<char **> (bins_with_spectral), refused, error)) << error;

  // A spectral signature of few reference points is not held to the GDM rows' spectrum rule.
  const char *few[] = {"app", "-n", "8"};
  SignatureOptions spectral;
  ASSERT_TRUE (parseSignatureOptions (3, const_cast<char **> (few), spectral, error, MethodOption::ACCEPTED)) << error;
  EXPECT_EQ (spectral.spectral.reference.reference_points, 8);
  const char *few_gdm[] = {"app", "-method", "gdm", "-n", "8"};
  SignatureOptions gdm;
  EXPECT_FALSE (parseSignatureOptions (5, const_cast<char **> (few_gdm), gdm, error, MethodOption::ACCEPTED));
  EXPECT_NE (error.find ("-spectrum"), std::string::npos) << error;

  const char *unknown[] = {"app", "-method", "dna"};
  EXPECT_FALSE (parseSignatureOptions (3, const_cast<char **> (unknown), refused, error, MethodOption::ACCEPTED));
  EXPECT_EQ (error, "option -method must be spectral, spectral_size, gdm or paper; see -h");
}

TEST (SignatureOptions, TheOptionsAreTheLibrarysSettingTable)
{
  const std::vector<std::string> names = signatureOptionNames ();
  testing::internal::CaptureStdout ();
  printSignatureOptionsHelp ();
  const std::string help = testing::internal::GetCapturedStdout ();
  for (const SignatureParameterField &field : signatureParameterFields ())
  {
    const std::string option = "-" + std::string (field.name);
    EXPECT_NE (std::find (names.begin (), names.end (), option), names.end ()) << option;
    EXPECT_NE (help.find ("    " + option + " X"), std::string::npos) << option;
    // With a spectral method the GDM signature's own settings are refused, the shared ones taken.
    SignatureOptions options;
    std::string error;
    const std::string value = field.value (SignatureParameters ());
    const char *words[] = {"app", option.c_str (), value.c_str ()};
    EXPECT_EQ (parseSignatureOptions (3, const_cast<char **> (words), options, error, MethodOption::ACCEPTED),
               !field.gdm_only)
        << option << ": " << error;
  }
}

TEST (SignatureOptions, RefusalsNameTheOptionOfTheLibrarysRule)
{
  SignatureOptions options;
  std::string error;
  ASSERT_FALSE (parse ({"-n", "8", "-spectrum", "9"}, options, error));
  const ParameterProblem problem = [] {
    SignatureParameters parameters;
    parameters.reference_points = 8;
    parameters.spectrum_values = 9;
    return parameters.validate ();
  }();
  EXPECT_EQ (error, "option -" + problem.field + " must be " + problem.requirement + "; see -h");
}
