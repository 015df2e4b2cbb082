#include "signature_option_parsing.h"
#include "command_line.h"

#include <pcl/console/parse.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace
{
constexpr double kDegreesPerRadian = 180.0 / M_PI;

const char *
samplingName (SamplingMethod method)
{
  return method == SamplingMethod::UNIFORM ? "us" : "fps";
}

const char *
variantName (HistogramSource source)
{
  return source == HistogramSource::SURFACE ? "surface" : "paper";
}

const char *
methodName (SignatureMethod method)
{
  switch (method)
  {
  case SignatureMethod::SPECTRAL: return "spectral";
  case SignatureMethod::SPECTRAL_SIZE: return "spectral_size";
  case SignatureMethod::GDM: return "gdm";
  }
  return "";
}

// The options that shape the GDM histograms alone, which the spectral signature has none of.
const char *const kGDMOnlyOptions[] = {"-bins",       "-sampling",   "-variant", "-range",
                                       "-local_bins", "-centrality", "-spectrum"};

} // namespace

void
printSignatureMethodHelp ()
{
  using pcl::console::print_info;
  using pcl::console::print_value;
  print_info ("  method:\n");
  print_info ("    -method X     = spectral: heat kernel rows of N reference points matched one to one, plus the\n");
  print_info ("                    shapes' spectra; scale-invariant, for collections in mixed units (default: ");
  print_value ("%s", methodName (SignatureOptions ().method));
  print_info (")\n");
  print_info ("                    spectral_size: the same, also comparing the surface areas (one unit of length)\n");
  print_info ("                    gdm: the GDM histogram signature (-bins, -variant... below)\n");
  print_info ("                    paper: the paper's method exactly, i.e. gdm with -variant paper\n");
}

void
printSignatureOptionsHelp ()
{
  const SignatureOptions defaults;
  using pcl::console::print_info;
  using pcl::console::print_value;
  print_info ("  surface (meshes are sampled, clouds without normals get estimated ones):\n");
  print_info ("    -samples X    = surfels sampled from a mesh (default: ");
  print_value ("%zu", defaults.surface.samples);
  print_info (")\n");
  print_info ("    -seed X       = seed of every random choice (default: ");
  print_value ("%u", defaults.signature.seed);
  print_info (")\n");
  print_info ("    -normal_k X   = neighbours for normals of a cloud without them (default: ");
  print_value ("%d", defaults.surface.normal_k);
  print_info (")\n");
  print_info ("  signature:\n");
  print_info ("    -n X          = number of reference points N (default: ");
  print_value ("%d", defaults.spectral.reference.reference_points);
  print_info (" spectral, ");
  print_value ("%d", defaults.signature.reference_points);
  print_info (" gdm)\n");
  print_info ("  GDM signature only (-method gdm or paper):\n");
  print_info ("    -bins X       = histogram bins B per row (default: ");
  print_value ("%d", defaults.signature.bins);
  print_info (")\n");
  print_info ("    -k X          = k-th neighbour radius of the eSIG spheres (default: ");
  print_value ("%d", defaults.signature.k);
  print_info (")\n");
  print_info ("    -angle X      = max angle between surfel normals of an eSIG edge, degrees (default: ");
  print_value ("%g", defaults.signature.max_normal_angle * kDegreesPerRadian);
  print_info ("; -variant paper: ");
  print_value ("%g", paperSignatureParameters ().max_normal_angle * kDegreesPerRadian);
  print_info (")\n");
  print_info ("    -sampling X   = reference points by fps (geodesic farthest point) or us (uniform) (default: ");
  print_value ("%s", samplingName (defaults.signature.sampling));
  print_info (")\n");
  print_info ("    -variant X    = paper (histograms of the GDM rows, bins over [0, max]: the paper's method)\n");
  print_info ("                    or surface (histograms of the distances to every surface point, bins over\n");
  print_info ("                    [0, %g × mean distance]) (default: ", kMeanRangeFactor);
  print_value ("%s", variantName (defaults.signature.histogram_source));
  print_info (")\n");
  print_info ("    -range X      = max or mean: overrides where the variant's bins end\n");
  print_info ("    -local_bins X = with -variant surface, append a histogram of X bins of the distances below\n");
  print_info ("                    %g × mean distance to each row (default: ", kLocalRangeFactor);
  print_value ("%d", defaults.signature.local_bins);
  print_info (")\n");
  print_info ("    -centrality X = with -variant surface, split each distance bin into X classes of how central the\n");
  print_info ("                    points are (X > 1; default: ");
  print_value ("%d", defaults.signature.centrality_classes);
  print_info (")\n");
  print_info ("    -spectrum X   = with -variant surface, append the GDM's X largest normalised eigenvalue\n");
  print_info ("                    magnitudes to every row (default: ");
  print_value ("%d", defaults.signature.spectrum_values);
  print_info (")\n");
  print_info ("    -graph_points X = thin larger clouds to X points before the eSIG, 0 = never (default: ");
  print_value ("%zu", defaults.signature.max_graph_points);
  print_info (")\n");
  print_info ("    -threads X    = threads, 0 = all cores; results do not depend on it (default: ");
  print_value ("%d", defaults.signature.threads);
  print_info (")\n");
  print_info ("  input that is not used as it is (each case warns; see the README, \"Bad input\"):\n");
  print_info ("    points with NaN or infinite coordinates, or a zero, NaN or infinite normal, are dropped;\n");
  print_info ("    a surface in several separate parts (e.g. two spheres) is described by its largest part,\n");
  print_info ("    the others are left out with a warning saying how many points that drops.\n");
  print_info ("  Anything else that cannot be used stops with one error line and exit status 1.\n");
}

bool
parseSignatureOptions (int argc, char **argv, SignatureOptions &options, std::string &error, MethodOption method_option)
{
  const auto out_of_range = [&error] (const std::string &option, const std::string &allowed) {
    error = "option " + option + " must be " + allowed + "; see -h";
    return false;
  };
  SurfaceLoadingOptions &surface = options.surface;
  SignatureParameters &signature = options.signature;
  double angle_degrees = -1.0; // absent: the variant decides
  std::string sampling = samplingName (signature.sampling);
  std::string variant = variantName (signature.histogram_source);
  std::string range;
  std::string method = methodName (options.method);
  // Absent, the variant decides: the paper's method has neither local bins nor classes.
  constexpr int kAbsent = std::numeric_limits<int>::min ();
  int reference_points = kAbsent;
  int local_bins = kAbsent, centrality = kAbsent, spectrum = kAbsent;
  if (!parseOption (argc, argv, "-samples", surface.samples, error) ||
      !parseOption (argc, argv, "-seed", signature.seed, error) ||
      !parseOption (argc, argv, "-normal_k", surface.normal_k, error) ||
      !parseOption (argc, argv, "-n", reference_points, error) ||
      (method_option == MethodOption::ACCEPTED && !parseOption (argc, argv, "-method", method, error)) ||
      !parseOption (argc, argv, "-bins", signature.bins, error) ||
      !parseOption (argc, argv, "-k", signature.k, error) ||
      !parseOption (argc, argv, "-angle", angle_degrees, error) ||
      !parseOption (argc, argv, "-sampling", sampling, error) ||
      !parseOption (argc, argv, "-variant", variant, error) || !parseOption (argc, argv, "-range", range, error) ||
      !parseOption (argc, argv, "-graph_points", signature.max_graph_points, error) ||
      !parseOption (argc, argv, "-local_bins", local_bins, error) ||
      !parseOption (argc, argv, "-centrality", centrality, error) ||
      !parseOption (argc, argv, "-spectrum", spectrum, error) ||
      !parseOption (argc, argv, "-threads", signature.threads, error))
    return false;

  if (surface.samples < 1)
    return out_of_range ("-samples", "a positive number of surfels");
  if (surface.normal_k < 3)
    return out_of_range ("-normal_k", "at least 3");
  if (method != "spectral" && method != "spectral_size" && method != "gdm" && method != "paper")
    return out_of_range ("-method", "spectral, spectral_size, gdm or paper");
  if (method_option == MethodOption::ACCEPTED && (method == "spectral" || method == "spectral_size"))
    for (const char *option : kGDMOnlyOptions)
      if (pcl::console::find_argument (argc, argv, option) >= 0)
      {
        error = std::string ("option ") + option + " shapes the GDM signature only; give it with -method gdm or paper";
        return false;
      }
  if (method == "paper")
  {
    if (variant != "paper" && pcl::console::find_argument (argc, argv, "-variant") >= 0)
      return out_of_range ("-variant", "paper with -method paper (or use -method gdm)");
    variant = "paper";
  }
  if (reference_points != kAbsent && reference_points < 2)
    return out_of_range ("-n", "at least 2 reference points");
  if (reference_points != kAbsent)
    signature.reference_points = reference_points;
  if (signature.bins < 1 || signature.bins > 1024)
    return out_of_range ("-bins", "between 1 and 1024");
  if (signature.k < 1)
    return out_of_range ("-k", "at least 1");
  if (angle_degrees == -1.0)
    angle_degrees = (variant == "paper" ? paperSignatureParameters () : SignatureParameters ()).max_normal_angle *
                    kDegreesPerRadian;
  if (!(angle_degrees > 0.0 && angle_degrees <= 180.0))
    return out_of_range ("-angle", "in (0, 180] degrees");
  if (sampling != "fps" && sampling != "us")
    return out_of_range ("-sampling", "fps or us");
  if (signature.threads < 0)
    return out_of_range ("-threads", "0 (all cores) or a positive count");
  if (variant != "paper" && variant != "surface")
    return out_of_range ("-variant", "paper or surface");
  if (range.empty ())
    range = variant == "paper" ? "max" : "mean";
  if (range != "max" && range != "mean")
    return out_of_range ("-range", "max or mean");
  const SignatureParameters defaults;
  if (local_bins == kAbsent)
    local_bins = variant == "surface" ? defaults.local_bins : 0;
  if (centrality == kAbsent)
    centrality = variant == "surface" ? defaults.centrality_classes : 0;
  if (spectrum == kAbsent)
    spectrum = variant == "surface" ? defaults.spectrum_values : 0;
  if (spectrum < 0 || spectrum > signature.reference_points || (spectrum > 0 && variant != "surface"))
    return out_of_range ("-spectrum", "between 0 and -n, and above 0 only with -variant surface");
  if (local_bins < 0 || local_bins > 1024 || (local_bins > 0 && variant != "surface"))
    return out_of_range ("-local_bins", "between 0 and 1024, and above 0 only with -variant surface");
  if (centrality < 0 || centrality > 64 || (centrality > 1 && variant != "surface"))
    return out_of_range ("-centrality", "between 0 and 64, and above 1 only with -variant surface");
  if (signature.max_graph_points != 0 &&
      signature.max_graph_points < std::max<std::size_t> (signature.reference_points, signature.k + 1))
    return out_of_range ("-graph_points", "0 (never thin) or at least -n and above -k");

  signature.max_normal_angle = static_cast<float> (angle_degrees / kDegreesPerRadian);
  signature.sampling = sampling == "us" ? SamplingMethod::UNIFORM : SamplingMethod::FARTHEST_POINT;
  signature.histogram_source = variant == "surface" ? HistogramSource::SURFACE : HistogramSource::REFERENCE_POINTS;
  signature.histogram_range = range == "mean" ? HistogramRange::MEAN : HistogramRange::MAXIMUM;
  signature.local_bins = local_bins;
  signature.centrality_classes = centrality;
  signature.spectrum_values = spectrum;
  surface.seed = signature.seed;
  surface.threads = signature.threads;
  options.method = method == "spectral"        ? SignatureMethod::SPECTRAL
                   : method == "spectral_size" ? SignatureMethod::SPECTRAL_SIZE
                                               : SignatureMethod::GDM;
  // The spectral signature's reference points come from the same graph, farthest point sampled.
  options.spectral.reference = signature;
  options.spectral.reference.sampling = SamplingMethod::FARTHEST_POINT;
  options.spectral.reference.reference_points =
      reference_points != kAbsent ? reference_points : SpectralSignatureParameters ().reference.reference_points;
  return true;
}

std::vector<std::string>
signatureOptionNames ()
{
  return {"-samples", "-seed",  "-normal_k",     "-n",          "-bins",       "-k",        "-angle",  "-sampling",
          "-variant", "-range", "-graph_points", "-local_bins", "-centrality", "-spectrum", "-threads"};
}

std::string
describeSignatureMethod (const SignatureOptions &options)
{
  std::ostringstream line;
  line << "method=" << methodName (options.method) << " samples=" << options.surface.samples
       << " normal_k=" << options.surface.normal_k << " ";
  if (options.method == SignatureMethod::GDM)
    line << describeSignatureParameters (options.signature);
  else
    line << describeSpectralSignatureParameters (options.spectral);
  return line.str ();
}

std::string
describeSignatureOptions (const SignatureOptions &options)
{
  std::ostringstream line;
  line << "samples=" << options.surface.samples << " normal_k=" << options.surface.normal_k << " "
       << describeSignatureParameters (options.signature);
  return line.str ();
}
} // namespace isomatch
} // namespace pcl
