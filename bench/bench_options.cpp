#include "bench_options.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace pcl
{
namespace isomatch
{
namespace bench
{
namespace
{
// The value of "--name=value" when argument is that flag, else null.
const char *
flagValue (const char *argument, const char *name)
{
  const std::size_t length = std::strlen (name);
  if (std::strncmp (argument, name, length) != 0 || argument[length] != '=')
    return nullptr;
  return argument + length + 1;
}
} // namespace

void
printBenchOptionsHelp ()
{
  std::printf ("pcl_isomatch_bench [--data=DIR] [--cache=DIR] [--dump_costs=DIR] [--dump_laplacians=DIR]\n"
               "                   [Google Benchmark flags]\n"
               "  --data=DIR        TOSCA meshes (*.ply); default $PCL_ISOMATCH_DATA; without it the\n"
               "                    synthetic collection is measured and BM_Retrieval is not run\n"
               "  --cache=DIR       signatures kept between runs (default: %s)\n"
               "  --dump_costs=DIR  write the chi-square cost matrices of BM_Match as .npy files and\n"
               "                    their optimal totals in costs.json, then exit\n"
               "  --dump_laplacians=DIR  write the point-cloud Laplacians of BM_LaplacianEigenpairs\n"
               "                    (Matrix Market) and our eigenvalues in laplacians.json, then exit\n\n",
               PCL_ISOMATCH_BENCH_DEFAULT_CACHE);
}

bool
parseBenchOptions (int &argc, char **argv, BenchOptions &options, std::string &error)
{
  options = BenchOptions ();
  options.cache_folder = PCL_ISOMATCH_BENCH_DEFAULT_CACHE;
  if (const char *environment = std::getenv ("PCL_ISOMATCH_DATA"))
    options.data_folder = environment;

  int kept = 1;
  for (int i = 1; i < argc; ++i)
  {
    std::string *target = nullptr;
    const char *value = nullptr;
    if ((value = flagValue (argv[i], "--data")))
      target = &options.data_folder;
    else if ((value = flagValue (argv[i], "--cache")))
      target = &options.cache_folder;
    else if ((value = flagValue (argv[i], "--dump_costs")))
      target = &options.dump_costs_folder;
    else if ((value = flagValue (argv[i], "--dump_laplacians")))
      target = &options.dump_laplacians_folder;
    if (!target)
    {
      if (std::strcmp (argv[i], "--help") == 0)
        options.help = true;
      argv[kept++] = argv[i];
      continue;
    }
    if (*value == '\0')
    {
      error = std::string ("flag ") + argv[i] + " needs a folder after '='";
      return false;
    }
    *target = value;
  }
  argc = kept;
  argv[argc] = nullptr;

  std::error_code ec;
  if (!options.data_folder.empty () && !std::filesystem::is_directory (options.data_folder, ec))
  {
    error = "data folder '" + options.data_folder + "' does not exist; pass the TOSCA folder with --data=DIR";
    return false;
  }
  return true;
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
