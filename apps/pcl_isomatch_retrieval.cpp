// pcl_isomatch_retrieval: a collection → per method descriptors (cached), the all-against-all
// dissimilarity matrix (CSV and image), Table 1's measures, per-class scores and the PR plot; or,
// with -queries, every query ranked against the collection as a gallery.
#include "command_line.h"
#include "signature_option_parsing.h"

#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/retrieval/collection_description.h>
#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval_report.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

using namespace pcl::console;

namespace
{
// The best scale-invariant method of docs/RESULTS.md: collections come in mixed units.
const char *const kDefaultMethods = "spectral";

// Exit status of a run stopped by SIGINT or SIGTERM, as a shell reports a command killed by SIGINT.
constexpr int kInterruptedStatus = 130;

// Set by the signal handler; a lock-free atomic is safe to write from one.
std::atomic<bool> stop_requested (false);
static_assert (std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void
requestStop (int)
{
  stop_requested = true;
  const char message[] = "\nstopping: finishing the shapes in progress; interrupt again to stop at once\n";
  // write () is async-signal-safe, print_info is not; the result is of no use here.
  [[maybe_unused]] const ssize_t written = ::write (STDERR_FILENO, message, sizeof (message) - 1);
}

// The first SIGINT or SIGTERM asks for a clean stop (descriptors being computed are finished and
// cached); SA_RESETHAND restores the default action, so a second one ends the process at once.
void
installStopHandler ()
{
  struct sigaction action;
  std::memset (&action, 0, sizeof (action));
  action.sa_handler = requestStop;
  action.sa_flags = SA_RESETHAND | SA_RESTART; // SA_RESTART: file I/O in progress is not cut short
  sigemptyset (&action.sa_mask);
  sigaction (SIGINT, &action, nullptr);
  sigaction (SIGTERM, &action, nullptr);
}

double
peakMemoryMegabytes ()
{
  struct rusage usage;
  std::memset (&usage, 0, sizeof (usage));
  getrusage (RUSAGE_SELF, &usage);
  return static_cast<double> (usage.ru_maxrss) / 1024.0; // Linux reports kilobytes
}

void
printHelp (const char *program)
{
  std::string names;
  for (const auto &n : pcl::isomatch::retrievalMethodNames ())
    names += (names.empty () ? "" : ",") + n;
  print_error ("Syntax is: %s COLLECTION_DIR OUT_DIR <options>\n", program);
  print_info ("  Every .ply/.obj/.off/.pcd in COLLECTION_DIR is a shape; its class is the file name\n");
  print_info ("  without trailing digits. OUT_DIR receives metrics.csv (method,NN,FT,ST,P50,P100 in %%),\n");
  print_info ("  per_class.csv, timings.csv, dissimilarity_<method>.csv/.png, precision_recall.svg and cache/.\n");
  print_info ("  Every descriptor is cached as soon as it is computed: a run stopped with Ctrl-C (it\n");
  print_info ("  finishes the shapes in progress and exits with status 130) or killed resumes from\n");
  print_info ("  the cache when started again with the same options.\n");
  print_info ("  where options are:\n");
  print_info ("    -methods X    = comma-separated methods among %s (default: ", names.c_str ());
  print_value ("%s", kDefaultMethods);
  print_info ("; spectral_size where all shapes share a unit of length, fps the paper's\n");
  print_info ("                    method with its surface-histogram rows)\n");
  print_info ("    -queries X    = a folder of query shapes (e.g. depth scans), each ranked against the\n");
  print_info ("                    shapes of COLLECTION_DIR only; the relevant shapes of a query are the\n");
  print_info ("                    collection's members of its class. The matrices are queries × collection.\n");
  print_info ("    -labels X     = a CSV of name,class lines instead of the file names' classes (queries too)\n");
  print_info ("    -cache X      = the descriptor cache folder, shareable between runs (default: OUT_DIR/cache)\n");
  pcl::isomatch::printSignatureOptionsHelp ();
}

std::vector<std::string>
splitList (const std::string &list)
{
  std::vector<std::string> items;
  std::stringstream stream (list);
  std::string item;
  while (std::getline (stream, item, ','))
    if (!item.empty ())
      items.push_back (item);
  return items;
}

// Whether some query's class is in the gallery: checked before anything is described.
bool
sharesAClass (const std::vector<pcl::isomatch::CollectionEntry> &gallery,
              const std::vector<pcl::isomatch::CollectionEntry> &queries)
{
  std::set<std::string> classes;
  for (const auto &entry : gallery)
    classes.insert (entry.label);
  return std::any_of (queries.begin (), queries.end (),
                      [&classes] (const auto &query) { return classes.count (query.label) > 0; });
}

// A bar that redraws itself on a terminal, and prints every tenth of the way into a log.
void
showProgress (std::size_t done, std::size_t total)
{
  const bool terminal = ::isatty (fileno (stderr));
  const int width = 40;
  const int filled = static_cast<int> (width * done / std::max<std::size_t> (total, 1));
  if (terminal)
  {
    std::fprintf (stderr, "\r  [%-*s] %zu/%zu shapes", width,
                  std::string (static_cast<std::size_t> (filled), '#').c_str (), done, total);
    if (done == total)
      std::fprintf (stderr, "\n");
  }
  else if (done == total || (10 * done / total) != (10 * (done - 1) / total))
    std::fprintf (stderr, "  %zu/%zu shapes described\n", done, total);
  std::fflush (stderr);
}
} // namespace

int
main (int argc, char **argv)
{
  print_info ("Retrieval over a collection (Ruggeri & Saupe 2008, Table 1). For more information, use: %s -h\n",
              argv[0]);
  if (find_switch (argc, argv, "-h"))
  {
    printHelp (argv[0]);
    return 0;
  }
  std::vector<std::string> valued_options = pcl::isomatch::signatureOptionNames ();
  valued_options.insert (valued_options.end (), {"-methods", "-labels", "-cache", "-queries"});
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, valued_options, files, error) || files.size () != 2)
  {
    print_error ("%s\n", error.empty () ? "expected COLLECTION_DIR OUT_DIR; see -h" : error.c_str ());
    return 1;
  }
  const std::string collection_dir = files[0], out_dir = files[1];
  pcl::isomatch::SignatureOptions options;
  std::string methods_list = kDefaultMethods, labels_file, queries_dir;
  std::string cache_dir = (std::filesystem::path (out_dir) / "cache").string ();
  if (!pcl::isomatch::parseSignatureOptions (argc, argv, options, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-methods", methods_list, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-labels", labels_file, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-queries", queries_dir, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-cache", cache_dir, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  std::vector<pcl::isomatch::RetrievalMethod::Ptr> methods;
  for (const auto &name : splitList (methods_list))
  {
    auto method = pcl::isomatch::makeRetrievalMethod (name, options, error);
    if (!method)
    {
      print_error ("%s\n", error.c_str ());
      return 1;
    }
    methods.push_back (method);
  }
  if (methods.empty ())
  {
    print_error ("option -methods names no method; see -h\n");
    return 1;
  }

  // The gallery's shapes first, then the queries': described together, split for matching.
  std::vector<pcl::isomatch::CollectionEntry> entries, queries;
  if (!pcl::isomatch::listCollection (collection_dir, labels_file, entries, error) ||
      (!queries_dir.empty () && !pcl::isomatch::listCollection (queries_dir, labels_file, queries, error)))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  if (!queries.empty () && !sharesAClass (entries, queries))
  {
    print_error ("no query of '%s' has its class in '%s', so none has a relevant shape; give queries of the "
                 "collection's classes or a -labels file\n",
                 queries_dir.c_str (), collection_dir.c_str ());
    return 1;
  }
  const std::size_t gallery_size = entries.size ();
  entries.insert (entries.end (), queries.begin (), queries.end ());
  std::error_code ec;
  std::filesystem::create_directories (out_dir, ec);
  if (!std::filesystem::is_directory (out_dir, ec))
  {
    print_error ("cannot create the output folder '%s'; choose another OUT_DIR\n", out_dir.c_str ());
    return 1;
  }
  // A run killed midway may have left temporary files of its outputs; the cache cleans its own.
  pcl::isomatch::removeStaleTemporaries (out_dir);
  installStopHandler ();
  print_info ("Collection: ");
  print_value ("%zu", entries.size ());
  print_info (" shapes in ");
  print_value ("%s", collection_dir.c_str ());
  if (!queries.empty ())
  {
    print_info (" (");
    print_value ("%zu", queries.size ());
    print_info (" of them queries from ");
    print_value ("%s", queries_dir.c_str ());
    print_info (")");
  }
  print_info ("; %s\n", pcl::isomatch::describeSignatureOptions (options).c_str ());
  // Some methods use their own N (memoli05: 128 points, hamza03 and g2: 1024): each says its own.
  for (const auto &method : methods)
    print_info ("  %s\n", method->describeParameters ().c_str ());

  const auto out = [&out_dir] (const std::string &name) { return (std::filesystem::path (out_dir) / name).string (); };
  TicToc describing;
  describing.tic ();
  pcl::isomatch::CollectionDescriptors described;
  const auto interrupted = [] { return stop_requested.load (); };
  if (!pcl::isomatch::describeCollection (entries, methods, options, cache_dir, options.signature.threads, showProgress,
                                          interrupted, described, error))
  {
    print_error ("%s\n", error.c_str ());
    return described.interrupted ? kInterruptedStatus : 1;
  }
  const auto stopBeforeResults = [&cache_dir] {
    print_error ("interrupted before the results were written; every descriptor is in the cache '%s', "
                 "run again to finish\n",
                 cache_dir.c_str ());
    return kInterruptedStatus;
  };
  print_info ("Descriptors: ");
  print_value ("%zu", described.computed);
  print_info (" computed, ");
  print_value ("%zu", described.cached);
  print_info (" from the cache, in ");
  print_value ("%.2f", describing.toc () / 1000.0);
  print_info (" s\n");

  std::vector<std::string> names, labels;
  for (const auto &entry : entries)
  {
    names.push_back (entry.name);
    labels.push_back (entry.label);
  }
  const auto galleryPart = [gallery_size] (const auto &all) {
    return std::decay_t<decltype (all)> (all.begin (), all.begin () + static_cast<std::ptrdiff_t> (gallery_size));
  };
  const auto queryPart = [gallery_size] (const auto &all) {
    return std::decay_t<decltype (all)> (all.begin () + static_cast<std::ptrdiff_t> (gallery_size), all.end ());
  };
  const std::vector<std::string> gallery_names = galleryPart (names), gallery_labels = galleryPart (labels);
  const std::vector<std::string> query_names = queryPart (names), query_labels = queryPart (labels);
  const int image_cell = std::max (1, 600 / static_cast<int> (std::max (gallery_size, queries.size ())));
  std::vector<pcl::isomatch::MethodScores> table;
  for (std::size_t m = 0; m < methods.size (); ++m)
  {
    if (stop_requested)
      return stopBeforeResults ();
    TicToc matching;
    matching.tic ();
    Eigen::MatrixXd dissimilarity;
    const auto &descriptors = described.descriptors[m];
    const bool matched =
        queries.empty ()
            ? methods[m]->dissimilarityMatrix (descriptors, options.signature.threads, dissimilarity, error)
            : methods[m]->queryDissimilarityMatrix (queryPart (descriptors), galleryPart (descriptors),
                                                    options.signature.threads, dissimilarity, error);
    if (!matched)
    {
      print_error ("%s\n", error.c_str ());
      return 1;
    }
    const double matrix_seconds = matching.toc () / 1000.0;
    pcl::isomatch::MethodScores row{
        methods[m]->getName (), methods[m]->getTitle (), {}, described.describe_seconds[m], matrix_seconds};
    const std::string csv = out ("dissimilarity_" + row.name + ".csv"),
                      png = out ("dissimilarity_" + row.name + ".png");
    const bool reported =
        queries.empty ()
            ? pcl::isomatch::evaluateRetrieval (dissimilarity, labels, row.scores, error) &&
                  pcl::isomatch::saveDissimilarityMatrix (csv, dissimilarity, names, error) &&
                  pcl::isomatch::saveDissimilarityImage (png, dissimilarity, labels, image_cell, error)
            : pcl::isomatch::evaluateQueries (dissimilarity, query_labels, gallery_labels, row.scores, error) &&
                  pcl::isomatch::saveDissimilarityMatrix (csv, dissimilarity, query_names, gallery_names, error) &&
                  pcl::isomatch::saveDissimilarityImage (png, dissimilarity, query_labels, gallery_labels, image_cell,
                                                         error);
    if (!reported)
    {
      print_error ("%s\n", error.c_str ());
      return 1;
    }
    print_highlight ("%-16s", row.title.c_str ());
    print_info (" NN %5.1f  FT %5.1f  ST %5.1f  P50 %5.1f  P100 %5.1f   (describe %.1f s, matrix %.2f s)\n",
                100 * row.scores.nearest_neighbour, 100 * row.scores.first_tier, 100 * row.scores.second_tier,
                100 * row.scores.p50, 100 * row.scores.p100, described.describe_seconds[m], matrix_seconds);
    table.push_back (std::move (row));
  }
  if (stop_requested)
    return stopBeforeResults ();
  if (!pcl::isomatch::saveMetricsCSV (out ("metrics.csv"), table, error) ||
      !pcl::isomatch::savePerClassCSV (out ("per_class.csv"), table, error) ||
      !pcl::isomatch::saveTimingsCSV (out ("timings.csv"), table, error) ||
      !pcl::isomatch::savePrecisionRecallSVG (out ("precision_recall.svg"), table, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Wrote metrics.csv, per_class.csv, timings.csv, dissimilarity_*.csv/.png and precision_recall.svg to ");
  print_value ("%s", out_dir.c_str ());
  print_info ("; peak memory ");
  print_value ("%.0f", peakMemoryMegabytes ());
  print_info (" MB\n");
  return 0;
}
