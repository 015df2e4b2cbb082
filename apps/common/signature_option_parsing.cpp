#include "signature_option_parsing.h"
#include "command_line.h"

#include <pcl/console/parse.h>
#include <pcl/console/print.h>

#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace
{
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

// One -h line per setting of the table: "-name X = help (default: value)", the paper's
// value beside it where the paper's method differs.
void
printFieldHelp (const SignatureParameterField &field, const std::string &default_value)
{
  using pcl::console::print_info;
  using pcl::console::print_value;
  const std::string option = std::string ("-") + field.name + " X";
  std::string help = field.help;
  for (std::size_t at = help.find ('\n'); at != std::string::npos; at = help.find ('\n', at + 1))
    help.insert (at + 1, 20, ' ');
  print_info ("    %-13s = %s (default: ", option.c_str (), help.c_str ());
  print_value ("%s", default_value.c_str ());
  const std::string paper = field.value (paperSignatureParameters ());
  if (field.name != std::string ("variant") && paper != field.value (SignatureParameters ()))
  {
    print_info ("; -variant paper: ");
    print_value ("%s", paper.c_str ());
  }
  print_info (")\n");
}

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
  print_info ("    -normal_k X   = neighbours for normals of a cloud without them (default: ");
  print_value ("%d", defaults.surface.normal_k);
  print_info (")\n");
  print_info ("    -smoothing X  = smooth a cloud without normals (a noisy scan) by moving least squares within X\n");
  print_info ("                    times the distance to the normal_k-th neighbour; 0 = none (default: ");
  print_value ("%g", defaults.surface.smoothing);
  print_info (")\n");
  print_info ("  signature:\n");
  for (const SignatureParameterField &field : signatureParameterFields ())
    if (!field.gdm_only)
      printFieldHelp (field, field.name == std::string ("n")
                                 ? std::to_string (defaults.spectral.reference.reference_points) + " spectral, " +
                                       field.value (defaults.signature) + " gdm"
                                 : field.value (defaults.signature));
  print_info ("  GDM signature only (-method gdm or paper):\n");
  for (const SignatureParameterField &field : signatureParameterFields ())
    if (field.gdm_only)
      printFieldHelp (field, field.value (defaults.signature));
  print_info ("  input that is not used as it is (each case warns; see the README, \"Bad input\"):\n");
  print_info ("    points with NaN or infinite coordinates, or a zero, NaN or infinite normal, are dropped;\n");
  print_info ("    a surface in several separate parts (e.g. two spheres) is described by its largest part,\n");
  print_info ("    the others are left out with a warning saying how many points that drops.\n");
  print_info ("  Anything else that cannot be used stops with one error line and exit status 1.\n");
}

bool
parseSignatureOptions (int argc, char **argv, SignatureOptions &options, std::string &error, MethodOption method_option)
{
  const auto refuse = [&error] (const std::string &option, const std::string &allowed) {
    error = "option " + option + " must be " + allowed + "; see -h";
    return false;
  };
  SurfaceLoadingOptions &surface = options.surface;
  std::string method = methodName (options.method);
  if (!parseOption (argc, argv, "-samples", surface.samples, error) ||
      !parseOption (argc, argv, "-normal_k", surface.normal_k, error) ||
      !parseOption (argc, argv, "-smoothing", surface.smoothing, error) ||
      (method_option == MethodOption::ACCEPTED && !parseOption (argc, argv, "-method", method, error)))
    return false;
  if (surface.samples < 1)
    return refuse ("-samples", "a positive number of surfels");
  if (surface.normal_k < 3)
    return refuse ("-normal_k", "at least 3");
  if (!(surface.smoothing >= 0.0 && surface.smoothing <= 100.0))
    return refuse ("-smoothing", "between 0 (none) and 100");
  if (method != "spectral" && method != "spectral_size" && method != "gdm" && method != "paper")
    return refuse ("-method", "spectral, spectral_size, gdm or paper");
  const bool spectral = method_option == MethodOption::ACCEPTED && method != "gdm" && method != "paper";

  // The variant decides the defaults of the other settings: the paper's method has its own angle
  // and range, and neither local bins, classes nor spectrum.
  std::string variant;
  const bool variant_given = pcl::console::find_argument (argc, argv, "-variant") >= 0;
  if (!parseOption (argc, argv, "-variant", variant, error))
    return false;
  if (method == "paper" && variant_given && variant != "paper")
    return refuse ("-variant", "paper with -method paper (or use -method gdm)");
  SignatureParameters &signature = options.signature;
  signature = method == "paper" || variant == "paper" ? paperSignatureParameters () : SignatureParameters ();
  bool reference_points_given = false;
  for (const SignatureParameterField &field : signatureParameterFields ())
  {
    const std::string option = "-" + std::string (field.name);
    if (pcl::console::find_argument (argc, argv, option.c_str ()) < 0)
      continue;
    std::string text;
    if (!parseOption (argc, argv, option.c_str (), text, error))
      return false;
    const std::string expected = field.assign (text, signature);
    if (!expected.empty ())
    {
      error = "option " + option + " got '" + text + "' but needs " + expected + "; see -h";
      return false;
    }
    if (spectral && field.gdm_only)
    {
      error = "option " + option + " shapes the GDM signature only; give it with -method gdm or paper";
      return false;
    }
    reference_points_given |= option == "-n";
  }

  surface.seed = signature.seed;
  surface.threads = signature.threads;
  options.method = method == "spectral"        ? SignatureMethod::SPECTRAL
                   : method == "spectral_size" ? SignatureMethod::SPECTRAL_SIZE
                                               : SignatureMethod::GDM;
  // The spectral signature's reference points come from the same graph, farthest point sampled.
  options.spectral.reference = signature;
  options.spectral.reference.sampling = SamplingMethod::FARTHEST_POINT;
  if (!reference_points_given)
    options.spectral.reference.reference_points = SpectralSignatureParameters ().reference.reference_points;
  // A spectral method uses the graph and reference point settings alone, so the GDM rows' rules
  // (e.g. no more spectrum values than -n) do not apply to it.
  const SignatureParameters &checked = spectral ? spectralReferenceParameters (options.spectral) : signature;
  if (const ParameterProblem problem = checked.validate ())
    return refuse ("-" + problem.field, problem.requirement);
  return true;
}

std::vector<std::string>
signatureOptionNames ()
{
  std::vector<std::string> names = {"-samples", "-normal_k", "-smoothing"};
  for (const SignatureParameterField &field : signatureParameterFields ())
    names.push_back ("-" + std::string (field.name));
  return names;
}

namespace
{
/** " smoothing=X" for a smoothed cloud, nothing otherwise, so lines without it keep their text. */
std::string
describeSmoothing (const SurfaceLoadingOptions &surface)
{
  if (surface.smoothing <= 0.0)
    return "";
  std::ostringstream text;
  text << " smoothing=" << surface.smoothing;
  return text.str ();
}
} // namespace

std::string
describeSignatureMethod (const SignatureOptions &options)
{
  std::ostringstream line;
  line << "method=" << methodName (options.method) << " samples=" << options.surface.samples
       << " normal_k=" << options.surface.normal_k << describeSmoothing (options.surface) << " ";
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
  line << "samples=" << options.surface.samples << " normal_k=" << options.surface.normal_k
       << describeSmoothing (options.surface) << " " << describeSignatureParameters (options.signature);
  return line.str ();
}
} // namespace isomatch
} // namespace pcl
