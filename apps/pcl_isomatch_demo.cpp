// pcl_isomatch_demo: the main job on the embedded synthetic collection — signatures, the
// all-against-all dissimilarity matrix and the retrieval measures NN / first tier / second tier.
#include "command_line.h"
#include "signature_option_parsing.h"

#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval.h>
#include <pcl_isomatch/retrieval/synthetic_shapes.h>
#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/surfel_sampling.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <omp.h>

#include <cstdio>
#include <filesystem>

using namespace pcl::console;

namespace
{
void
printHelp (const char *program)
{
  const pcl::isomatch::SyntheticCollectionOptions collection;
  print_error ("Syntax is: %s OUT_DIR <options>\n", program);
  print_info ("  Generates the synthetic collection, computes every signature and the all-against-all\n");
  print_info ("  dissimilarity matrix, prints NN / FT / ST and writes OUT_DIR/dissimilarity.csv.\n");
  print_info ("  where options are:\n");
  print_info ("  collection:\n");
  print_info ("    -members X    = members per class (default: ");
  print_value ("%d", collection.members_per_class);
  print_info (")\n");
  print_info ("    -shape_seed X = seed of the poses, rigid motions and scales (default: ");
  print_value ("%u", collection.seed);
  print_info (")\n");
  pcl::isomatch::printSignatureMethodHelp ();
  pcl::isomatch::printSignatureOptionsHelp ();
}

void
printScore (const char *name, double fraction)
{
  print_info ("%s: ", name);
  print_value ("%.1f", 100.0 * fraction);
  print_info (" %%\n");
}
} // namespace

int
main (int argc, char **argv)
{
  print_info ("pcl_isomatch on its synthetic collection. For more information, use: %s -h\n", argv[0]);
  if (find_switch (argc, argv, "-h"))
  {
    printHelp (argv[0]);
    return 0;
  }
  std::vector<std::string> valued_options = pcl::isomatch::signatureOptionNames ();
  valued_options.insert (valued_options.end (), {"-method", "-members", "-shape_seed"});
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, valued_options, files, error) || files.size () != 1)
  {
    print_error ("%s\n", error.empty () ? "expected one output folder OUT_DIR; see -h" : error.c_str ());
    return 1;
  }
  const std::string out_dir = files[0];
  pcl::isomatch::SignatureOptions options;
  pcl::isomatch::SyntheticCollectionOptions collection_options;
  if (!pcl::isomatch::parseSignatureOptions (argc, argv, options, error, pcl::isomatch::MethodOption::ACCEPTED) ||
      !pcl::isomatch::parseOption (argc, argv, "-members", collection_options.members_per_class, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-shape_seed", collection_options.seed, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  if (collection_options.members_per_class < 2)
  {
    print_error ("option -members must be at least 2 so that every class has a relevant shape; see -h\n");
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories (out_dir, ec);
  if (!std::filesystem::is_directory (out_dir))
  {
    print_error ("cannot create the output folder '%s'; choose another OUT_DIR\n", out_dir.c_str ());
    return 1;
  }

  pcl::console::TicToc total;
  total.tic ();
  std::vector<pcl::isomatch::SyntheticShape> shapes;
  if (!pcl::isomatch::makeSyntheticCollection (collection_options, shapes, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  pcl::console::TicToc signing;
  signing.tic ();
  print_info ("Generated ");
  print_value ("%zu", shapes.size ());
  print_info (" shapes in ");
  print_value ("%.3f", total.toc () / 1000.0);
  print_info (" s; %s\n", pcl::isomatch::describeSignatureMethod (options).c_str ());

  // Shapes are independent: one per thread, each signature itself single-threaded. The results
  // do not depend on the thread count, only the wall time does.
  const bool spectral = options.method != pcl::isomatch::SignatureMethod::GDM;
  std::vector<pcl::isomatch::RowMajorMatrixXf> signatures (shapes.size ());
  std::vector<pcl::isomatch::SpectralSignature> spectral_signatures (shapes.size ());
  std::vector<std::string> names, labels;
  for (const auto &shape : shapes)
  {
    names.push_back (shape.name);
    labels.push_back (shape.class_name);
  }
  pcl::isomatch::SignatureParameters per_shape = options.signature;
  per_shape.threads = 1;
  pcl::isomatch::SpectralSignatureParameters spectral_per_shape = options.spectral;
  spectral_per_shape.reference.threads = 1;
  const int shape_threads = options.signature.threads > 0 ? options.signature.threads : omp_get_num_procs ();
  double sampling_seconds = 0, esig_seconds = 0, fps_seconds = 0, histogram_seconds = 0, eigenpair_seconds = 0;
  std::size_t done = 0;
  bool failed = false;
#pragma omp parallel for num_threads(shape_threads) schedule(dynamic, 1) reduction(+ : sampling_seconds)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t> (shapes.size ()); ++s)
  {
    const auto &shape = shapes[static_cast<std::size_t> (s)];
    pcl::console::TicToc sampling;
    sampling.tic ();
    pcl::isomatch::SurfelSampling sampler;
    const pcl::PolygonMesh::ConstPtr mesh (new pcl::PolygonMesh (shape.mesh));
    sampler.setInputMesh (mesh);
    sampler.setNumberOfSamples (options.surface.samples);
    sampler.setSeed (options.surface.seed + static_cast<unsigned> (s));
    pcl::PointCloud<pcl::PointNormal>::Ptr surface (new pcl::PointCloud<pcl::PointNormal>);
    pcl::isomatch::SignatureResult result;
    pcl::isomatch::SpectralSignature spectral_result;
    std::string shape_error;
    if (!sampler.compute (*surface))
      shape_error = "cannot sample synthetic shape '" + shape.name + "'";
    sampling_seconds += sampling.toc () / 1000.0;
    const bool computed =
        shape_error.empty () &&
        (spectral ? pcl::isomatch::computeSpectralSignature (surface, mesh, sampler.getSurfaceArea (),
                                                             spectral_per_shape, spectral_result, shape_error)
                  : pcl::isomatch::computeSignature (surface, per_shape, result, shape_error));
    if (shape_error.empty () && !computed)
      shape_error = "cannot compute the signature of synthetic shape '" + shape.name + "': " + shape_error;
#pragma omp critical(pcl_isomatch_demo_progress)
    {
      if (!shape_error.empty ())
      {
        failed = true;
        error = shape_error;
      }
      else
      {
        print_info ("  [%2zu/%zu] ", ++done, shapes.size ());
        print_value ("%-10s", shape.name.c_str ());
        if (spectral)
        {
          esig_seconds += spectral_result.reference_seconds;
          eigenpair_seconds += spectral_result.eigenpair_seconds;
          print_info (" eSIG + FPS %.2f s, Laplacian + eigenpairs %.2f s\n", spectral_result.reference_seconds,
                      spectral_result.eigenpair_seconds);
          spectral_signatures[static_cast<std::size_t> (s)] = std::move (spectral_result);
        }
        else
        {
          esig_seconds += result.esig_seconds;
          fps_seconds += result.fps_seconds;
          histogram_seconds += result.histogram_seconds;
          print_info (" eSIG %.2f s, FPS + GDM %.2f s\n", result.esig_seconds, result.fps_seconds);
          signatures[static_cast<std::size_t> (s)] = std::move (result.signature);
        }
      }
    }
  }
  if (failed)
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Signatures: ");
  print_value ("%.2f", signing.toc () / 1000.0);
  print_info (" s on ");
  print_value ("%d", shape_threads);
  print_info (" threads\n");
  print_info ("Stage times summed over shapes: sampling ");
  print_value ("%.2f", sampling_seconds);
  if (spectral)
  {
    print_info (" s, eSIG + FPS ");
    print_value ("%.2f", esig_seconds);
    print_info (" s, Laplacian + eigenpairs ");
    print_value ("%.2f", eigenpair_seconds);
    print_info (" s\n");
  }
  else
  {
    print_info (" s, eSIG ");
    print_value ("%.2f", esig_seconds);
    print_info (" s, FPS + GDM ");
    print_value ("%.2f", fps_seconds);
    print_info (" s, histograms ");
    print_value ("%.3f", histogram_seconds);
    print_info (" s\n");
  }

  pcl::console::TicToc matching;
  matching.tic ();
  Eigen::MatrixXd dissimilarity;
  const auto weights = options.method == pcl::isomatch::SignatureMethod::SPECTRAL_SIZE
                           ? pcl::isomatch::sizeKeptSpectralWeights ()
                           : pcl::isomatch::SpectralMatchingWeights ();
  if (!(spectral
            ? pcl::isomatch::computeSpectralDissimilarityMatrix (spectral_signatures, weights,
                                                                 options.signature.threads, dissimilarity, error)
            : pcl::isomatch::computeDissimilarityMatrix (signatures, options.signature.threads, dissimilarity, error)))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  const std::size_t pairs = shapes.size () * (shapes.size () - 1) / 2;
  print_info ("Dissimilarity matrix: ");
  print_value ("%zu", pairs);
  print_info (" matches in ");
  print_value ("%.3f", matching.toc () / 1000.0);
  print_info (" s\n");

  const std::string matrix_path = (std::filesystem::path (out_dir) / "dissimilarity.csv").string ();
  if (!pcl::isomatch::saveDissimilarityMatrix (matrix_path, dissimilarity, names, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }

  pcl::isomatch::RetrievalScores scores;
  if (!pcl::isomatch::evaluateRetrieval (dissimilarity, labels, scores, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_highlight ("Retrieval on %zu shapes (%s written):\n", shapes.size (), matrix_path.c_str ());
  printScore ("NN", scores.nearest_neighbour);
  printScore ("FT", scores.first_tier);
  printScore ("ST", scores.second_tier);
  printScore ("P50", scores.p50);
  printScore ("P100", scores.p100);
  for (const auto &[class_name, class_scores] : scores.per_class)
    print_info ("  %-10s NN %5.1f  FT %5.1f  ST %5.1f\n", class_name.c_str (), 100.0 * class_scores.nearest_neighbour,
                100.0 * class_scores.first_tier, 100.0 * class_scores.second_tier);
  print_info ("Total time: ");
  print_value ("%.2f", total.toc () / 1000.0);
  print_info (" s\n");
  return 0;
}
