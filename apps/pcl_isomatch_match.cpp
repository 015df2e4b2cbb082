// pcl_isomatch_match: two surfaces or signatures → their dissimilarity and correspondences.
#include "command_line.h"
#include "signature_option_parsing.h"

#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/signature_source.h>
#include <pcl_isomatch/spectral_matching.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <fstream>

using namespace pcl::console;

namespace
{
void
printHelp (const char *program)
{
  print_error ("Syntax is: %s A B <options>\n", program);
  print_info ("  A and B are meshes (.ply/.obj/.off), clouds (.pcd/.ply) or signatures (.pcd from\n");
  print_info ("  pcl_isomatch_signature, of the same -method). Prints 'dissimilarity: <value>'.\n");
  print_info ("  where options are:\n");
  pcl::isomatch::printSignatureMethodHelp ();
  pcl::isomatch::printSignatureOptionsHelp ();
  print_info ("  extra outputs:\n");
  print_info ("    -correspondences X = write the matched rows as CSV index_a,index_b,chi2 to X\n");
}

void
printSource (const std::string &path, const pcl::isomatch::SignatureSourceReport &report,
             const pcl::isomatch::RowMajorMatrixXf &signature)
{
  print_info ("%s: ", path.c_str ());
  if (report.from_signature_file)
  {
    print_info ("signature file, ");
    print_value ("%ld", static_cast<long> (signature.rows ()));
    print_info (" × ");
    print_value ("%ld", static_cast<long> (signature.cols ()));
    print_info ("\n");
    return;
  }
  print_info ("load ");
  print_value ("%.3f", report.surface.load_seconds);
  if (report.surface.from_mesh)
  {
    print_info (" s, sample ");
    print_value ("%zu", report.surface_points);
    print_info (" surfels ");
    print_value ("%.3f", report.surface.sampling_seconds);
  }
  else if (report.surface.normals_seconds > 0)
  {
    print_info (" s, normals ");
    print_value ("%.3f", report.surface.normals_seconds);
  }
  if (report.eigenpair_seconds > 0)
  {
    print_info (" s, eSIG + reference points ");
    print_value ("%.3f", report.reference_seconds);
    print_info (" s, Laplacian + eigenpairs ");
    print_value ("%.3f", report.eigenpair_seconds);
    print_info (" s\n");
    return;
  }
  print_info (" s, eSIG ");
  print_value ("%.3f", report.esig_seconds);
  print_info (" s, FPS + GDM ");
  print_value ("%.3f", report.fps_seconds);
  print_info (" s, histograms ");
  print_value ("%.3f", report.histogram_seconds);
  print_info (" s\n");
}

bool
cannotMatch (const std::vector<std::string> &files, std::string &error)
{
  error = "cannot match '" + files[0] + "' with '" + files[1] + "': " + error;
  return false;
}

// Both surfaces' signatures of the chosen method, matched.
bool
matchFiles (const std::vector<std::string> &files, const pcl::isomatch::SignatureOptions &options,
            pcl::isomatch::SignatureMatch &match, double &dissimilarity, std::string &error)
{
  const bool spectral = options.method != pcl::isomatch::SignatureMethod::GDM;
  pcl::isomatch::RowMajorMatrixXf signatures[2];
  pcl::isomatch::SpectralSignature spectral_signatures[2];
  for (int s = 0; s < 2; ++s)
  {
    const std::string &path = files[static_cast<std::size_t> (s)];
    pcl::isomatch::SignatureSourceReport report;
    const bool obtained =
        spectral ? pcl::isomatch::obtainSpectralSignature (path, options, spectral_signatures[s], report, error)
                 : pcl::isomatch::obtainSignature (path, options, signatures[s], report, error);
    if (!obtained)
      return false;
    printSource (path, report, spectral ? spectral_signatures[s].rows : signatures[s]);
  }

  pcl::console::TicToc matching;
  matching.tic ();
  if (spectral)
  {
    const auto weights = options.method == pcl::isomatch::SignatureMethod::SPECTRAL_SIZE
                             ? pcl::isomatch::sizeKeptSpectralWeights ()
                             : pcl::isomatch::SpectralMatchingWeights ();
    pcl::isomatch::SpectralMatch spectral_match;
    if (!pcl::isomatch::matchSpectralSignatures (spectral_signatures[0], spectral_signatures[1], weights,
                                                 spectral_match, error))
      return cannotMatch (files, error);
    print_info ("Terms: heat kernel rows (δh) ");
    print_value ("%.6g", spectral_match.rows.dissimilarity);
    print_info (", ShapeDNA distance ");
    print_value ("%.6g", spectral_match.spectrum_distance);
    print_info (" × ");
    print_value ("%g", weights.spectrum);
    print_info (", |ln size ratio| ");
    print_value ("%.6g", spectral_match.size_difference);
    print_info (" × ");
    print_value ("%g", weights.size);
    print_info ("\n");
    match = spectral_match.rows;
    dissimilarity = spectral_match.dissimilarity;
  }
  else
  {
    if (!pcl::isomatch::matchSignatures (signatures[0], signatures[1], match, error))
      return cannotMatch (files, error);
    dissimilarity = match.dissimilarity;
  }
  print_info ("Matching (χ² costs + exact assignment): ");
  print_value ("%.3f", matching.toc ());
  print_info (" ms\n");
  return true;
}

bool
saveCorrespondences (const std::string &path, const pcl::isomatch::SignatureMatch &match, std::string &error)
{
  return pcl::isomatch::writeFileAtomically (
      path,
      [&match] (const std::string &temporary) {
        std::ofstream out (temporary);
        out << "index_a,index_b,chi2\n";
        for (std::size_t i = 0; i < match.assignment.size (); ++i)
          out << i << ',' << match.assignment[i] << ',' << match.costs[i] << '\n';
        out.flush ();
        return static_cast<bool> (out);
      },
      error);
}
} // namespace

int
main (int argc, char **argv)
{
  print_info ("Match two surfaces isometry-invariantly (Ruggeri & Saupe 2008). For more information, use: %s -h\n",
              argv[0]);
  if (find_switch (argc, argv, "-h"))
  {
    printHelp (argv[0]);
    return 0;
  }
  std::vector<std::string> valued_options = pcl::isomatch::signatureOptionNames ();
  valued_options.insert (valued_options.end (), {"-method", "-correspondences"});
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, valued_options, files, error) || files.size () != 2)
  {
    print_error ("%s\n", error.empty () ? "expected two surfaces or signatures A B; see -h" : error.c_str ());
    return 1;
  }
  pcl::isomatch::SignatureOptions options;
  std::string correspondences_path;
  if (!pcl::isomatch::parseSignatureOptions (argc, argv, options, error, pcl::isomatch::MethodOption::ACCEPTED) ||
      !pcl::isomatch::parseOption (argc, argv, "-correspondences", correspondences_path, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }

  pcl::isomatch::SignatureMatch match;
  double dissimilarity = 0.0;
  if (!matchFiles (files, options, match, dissimilarity, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  if (!correspondences_path.empty () && !saveCorrespondences (correspondences_path, match, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  std::printf ("dissimilarity: %.9g\n", dissimilarity);
  return 0;
}
