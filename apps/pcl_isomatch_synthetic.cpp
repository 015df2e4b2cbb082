#include <pcl_isomatch/retrieval/synthetic_shapes.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
const pcl::isomatch::SyntheticCollectionOptions defaults;
// Every shape is held in memory until written: resolution 4 already needs ~0.8 GB.
constexpr int max_resolution = 4;
const std::set<std::string> valued_options{"-members", "-seed", "-resolution"};

void
printHelp (int, char **argv)
{
  print_error ("Syntax is: %s output_folder <options>\n", argv[0]);
  print_info ("  Writes the synthetic collection (classes of near-isometric deformations, each\n"
              "  shape rotated, scaled and translated at random) as\n"
              "  output_folder/<class><member>.ply.\n");
  print_info ("  where options are:\n");
  print_info ("                     -members X    = members per class, at least 1 (default: ");
  print_value ("%d", defaults.members_per_class);
  print_info (")\n");
  print_info ("                     -seed X       = random seed, 0 … 4294967295 (default: ");
  print_value ("%u", defaults.seed);
  print_info (")\n");
  print_info ("                     -resolution X = mesh density multiplier, 1 … %d; vertices grow "
              "as X² (default: ",
              max_resolution);
  print_value ("%d", defaults.resolution);
  print_info (")\n");
  print_info ("                     -h            = this help\n");
}

/** Parse option \a name into \a value when it is given; false (with one error line) when its
  * value is missing, not a number or outside [low, high]. */
bool
parseOption (int argc, char **argv, const char *name, long low, long high, long &value)
{
  if (find_argument (argc, argv, name) < 0)
    return true;
  long parsed = 0;
  if (parse_argument (argc, argv, name, parsed) < 0 || parsed < low || parsed > high)
  {
    print_error ("%s needs a whole number from %ld to %ld; run with -h for help\n", name, low, high);
    return false;
  }
  value = parsed;
  return true;
}
} // namespace

int
main (int argc, char **argv)
{
  print_info ("Write the synthetic shape collection. For more information, use: %s -h\n", argv[0]);
  if (find_switch (argc, argv, "-h"))
  {
    printHelp (argc, argv);
    return 0;
  }

  // The output folder is the one argument that is neither an option nor an option's value.
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    if (valued_options.count (argv[i]))
      ++i;
    else if (argv[i][0] == '-')
    {
      print_error ("unknown option %s; run with -h for the list of options\n", argv[i]);
      return 1;
    }
    else
      positional.push_back (argv[i]);
  }
  if (positional.size () != 1)
  {
    print_error ("give exactly one output folder (got %zu); run with -h for help\n", positional.size ());
    return 1;
  }

  long members = defaults.members_per_class, seed = defaults.seed, resolution = defaults.resolution;
  if (!parseOption (argc, argv, "-members", 1, std::numeric_limits<int>::max (), members) ||
      !parseOption (argc, argv, "-seed", 0, std::numeric_limits<unsigned>::max (), seed) ||
      !parseOption (argc, argv, "-resolution", 1, max_resolution, resolution))
    return 1;

  pcl::isomatch::SyntheticCollectionOptions options;
  options.members_per_class = static_cast<int> (members);
  options.seed = static_cast<unsigned> (seed);
  options.resolution = static_cast<int> (resolution);

  pcl::console::TicToc timer;
  timer.tic ();
  std::vector<pcl::isomatch::SyntheticShape> shapes;
  std::string error;
  if (!pcl::isomatch::makeSyntheticCollection (options, shapes, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Generated ");
  print_value ("%zu", shapes.size ());
  print_info (" shapes (seed ");
  print_value ("%u", options.seed);
  print_info (", resolution ");
  print_value ("%d", options.resolution);
  print_info (") in ");
  print_value ("%g", timer.toc ());
  print_info (" ms\n");
  for (const auto &shape : shapes)
  {
    print_info ("  %-12s ", shape.name.c_str ());
    print_value ("%u", shape.mesh.cloud.width * shape.mesh.cloud.height);
    print_info (" vertices, ");
    print_value ("%zu", shape.mesh.polygons.size ());
    print_info (" triangles\n");
  }

  timer.tic ();
  if (!pcl::isomatch::writeSyntheticCollection (shapes, positional.front (), error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Wrote them to ");
  print_value ("%s", positional.front ().c_str ());
  print_info (" in ");
  print_value ("%g", timer.toc ());
  print_info (" ms\n");
  return 0;
}
