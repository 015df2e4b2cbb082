// pcl_isomatch_signature: a mesh or cloud → its spectral or GDM histogram signature (.pcd).
#include "command_line.h"
#include "signature_option_parsing.h"

#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/spectral_signature.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/io/pcd_io.h>

#include <cstdio>

using namespace pcl::console;

namespace
{
void
printHelp (const char *program)
{
  print_error ("Syntax is: %s input.{ply,obj,off,pcd} output.pcd <options>\n", program);
  print_info ("  Computes the isometry-invariant signature of a surface: N heat kernel rows and the spectrum\n");
  print_info ("  (-method spectral), or N histograms of B bins (-method gdm or paper).\n");
  print_info ("  where options are:\n");
  pcl::isomatch::printSignatureMethodHelp ();
  pcl::isomatch::printSignatureOptionsHelp ();
  print_info ("  extra outputs:\n");
  print_info ("    -references X = also write the reference points, coloured by their FPS order, to the .pcd X\n");
  print_info ("    -surface X    = also write the sampled surface with normals to the .pcd X\n");
}

// The reference points coloured from red (first chosen) to blue (last), so pcl_viewer shows both
// where they are and in which order farthest point sampling picked them.
pcl::PointCloud<pcl::PointXYZRGB>
colourReferencePoints (const pcl::PointCloud<pcl::PointNormal> &surface,
                       const std::vector<pcl::index_t> &reference_indices)
{
  pcl::PointCloud<pcl::PointXYZRGB> coloured;
  const float last = static_cast<float> (std::max<std::size_t> (reference_indices.size (), 2) - 1);
  for (std::size_t order = 0; order < reference_indices.size (); ++order)
  {
    const auto &p = surface[static_cast<std::size_t> (reference_indices[order])];
    const float t = static_cast<float> (order) / last;
    coloured.push_back (pcl::PointXYZRGB (p.x, p.y, p.z, static_cast<std::uint8_t> (255.f * (1.f - t)),
                                          static_cast<std::uint8_t> (64), static_cast<std::uint8_t> (255.f * t)));
  }
  return coloured;
}

template <typename PointT>
bool
saveCloudAtomically (const std::string &path, const pcl::PointCloud<PointT> &cloud, std::string &error)
{
  return pcl::isomatch::writeFileAtomically (
      path,
      [&cloud] (const std::string &temporary) {
        // The app reports one line on failure; PCL's own message would be a second.
        const auto verbosity = getVerbosityLevel ();
        setVerbosityLevel (L_ALWAYS);
        const bool written = pcl::io::savePCDFileBinary (temporary, cloud) == 0;
        setVerbosityLevel (verbosity);
        return written;
      },
      error);
}
void
printWritten (const std::string &output, const pcl::isomatch::RowMajorMatrixXf &rows)
{
  print_info ("Wrote ");
  print_value ("%s", output.c_str ());
  print_info (" (");
  print_value ("%ld", static_cast<long> (rows.rows ()));
  print_info (" × ");
  print_value ("%ld", static_cast<long> (rows.cols ()));
  print_info (" rows)");
}

bool
writeGDMSignature (const std::string &input, const std::string &output, const pcl::isomatch::SignatureOptions &options,
                   const pcl::PointCloud<pcl::PointNormal> &surface, const std::string &references_path,
                   pcl::console::TicToc &writing, std::string &error)
{
  pcl::isomatch::SignatureResult result;
  if (!pcl::isomatch::computeSignature (surface.makeShared (), options.signature, result, error))
  {
    error = "cannot compute the signature of '" + input + "': " + error;
    return false;
  }
  print_info ("eSIG: ");
  print_value ("%zu", result.graph_edges);
  print_info (" edges in ");
  print_value ("%.3f", result.esig_seconds);
  print_info (" s");
  if (result.dropped_vertices > 0)
  {
    print_info (" (");
    print_value ("%zu", result.dropped_vertices);
    print_info (" points outside the largest connected component left out)");
  }
  print_info ("\nFPS + GDM: ");
  print_value ("%d", options.signature.reference_points);
  print_info (" reference points in ");
  print_value ("%.3f", result.fps_seconds);
  print_info (" s\n");
  print_info ("Histograms: ");
  print_value ("%d", options.signature.bins);
  print_info (" bins in ");
  print_value ("%.3f", result.histogram_seconds);
  print_info (" s\n");
  writing.tic ();
  if (!pcl::isomatch::saveSignature (output, result.signature, error) ||
      (!references_path.empty () &&
       !saveCloudAtomically (references_path, colourReferencePoints (surface, result.reference_indices), error)))
    return false;
  printWritten (output, result.signature);
  return true;
}

bool
writeSpectralSignature (const std::string &input, const std::string &output,
                        const pcl::isomatch::SignatureOptions &options,
                        const pcl::PointCloud<pcl::PointNormal>::ConstPtr &surface,
                        const pcl::isomatch::SurfaceLoadingReport &loading, const std::string &references_path,
                        pcl::console::TicToc &writing, std::string &error)
{
  pcl::isomatch::SpectralSignature signature;
  if (!pcl::isomatch::computeSpectralSignature (surface, loading.mesh, loading.mesh_area, options.spectral, signature,
                                                error))
  {
    error = "cannot compute the spectral signature of '" + input + "': " + error;
    return false;
  }
  print_info ("eSIG + FPS: ");
  print_value ("%zu", signature.reference_indices.size ());
  print_info (" reference points in ");
  print_value ("%.3f", signature.reference_seconds);
  print_info (" s\nLaplacian (");
  print_value ("%s", loading.mesh ? "the mesh's" : "the cloud's");
  print_info (") + ");
  print_value ("%d", options.spectral.eigenpairs);
  print_info (" eigenpairs in ");
  print_value ("%.3f", signature.eigenpair_seconds);
  print_info (" s\n");
  writing.tic ();
  if (!pcl::isomatch::saveSpectralSignature (output, signature, error) ||
      (!references_path.empty () &&
       !saveCloudAtomically (references_path, colourReferencePoints (*surface, signature.reference_indices), error)))
    return false;
  printWritten (output, signature.rows);
  print_info (" + ");
  print_value ("%ld", static_cast<long> (signature.spectrum.size ()));
  print_info (" eigenvalues and the area");
  return true;
}
} // namespace

int
main (int argc, char **argv)
{
  print_info ("Compute the isometry-invariant signature of a surface. For more information, use: %s -h\n", argv[0]);
  if (find_switch (argc, argv, "-h"))
  {
    printHelp (argv[0]);
    return 0;
  }
  std::vector<std::string> valued_options = pcl::isomatch::signatureOptionNames ();
  valued_options.insert (valued_options.end (), {"-method", "-references", "-surface"});
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, valued_options, files, error) || files.size () != 2)
  {
    print_error ("%s\n", error.empty () ? "expected an input surface and an output .pcd; see -h" : error.c_str ());
    return 1;
  }
  const std::string input = files[0];
  const std::string output = files[1];
  if (!pcl::isomatch::isPCDPath (output))
  {
    print_error ("output '%s' must be a .pcd file\n", output.c_str ());
    return 1;
  }

  pcl::isomatch::SignatureOptions options;
  std::string references_path, surface_path;
  if (!pcl::isomatch::parseSignatureOptions (argc, argv, options, error, pcl::isomatch::MethodOption::ACCEPTED) ||
      !pcl::isomatch::parseOption (argc, argv, "-references", references_path, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-surface", surface_path, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }

  pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
  pcl::isomatch::SurfaceLoadingReport loading;
  if (!pcl::isomatch::loadSurface (input, options.surface, *surface, error, &loading))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Loaded ");
  print_value ("%s", input.c_str ());
  print_info (" in ");
  print_value ("%.3f", loading.load_seconds);
  print_info (" s");
  if (loading.from_mesh)
  {
    print_info (" (mesh: ");
    print_value ("%zu", loading.mesh_vertices);
    print_info (" vertices, ");
    print_value ("%zu", loading.mesh_faces);
    print_info (" faces); sampled ");
    print_value ("%zu", surface->size ());
    print_info (" surfels in ");
    print_value ("%.3f", loading.sampling_seconds);
    print_info (" s");
  }
  else if (loading.normals_seconds > 0)
  {
    print_info ("; estimated normals in ");
    print_value ("%.3f", loading.normals_seconds);
    print_info (" s");
  }
  print_info ("\n");

  pcl::console::TicToc writing;
  const bool written =
      options.method == pcl::isomatch::SignatureMethod::GDM
          ? writeGDMSignature (input, output, options, *surface, references_path, writing, error)
          : writeSpectralSignature (input, output, options, surface, loading, references_path, writing, error);
  if (!written || (!surface_path.empty () && !saveCloudAtomically (surface_path, *surface, error)))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info (" in ");
  print_value ("%.3f", writing.toc () / 1000.0);
  print_info (" s\n");
  return 0;
}
