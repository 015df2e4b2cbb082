#pragma once

#include <string>

namespace pcl
{
namespace isomatch
{
namespace bench
{
/** \brief The flags pcl_isomatch_bench reads itself; everything else goes to Google Benchmark. */
struct BenchOptions
{
  /** \brief The TOSCA folder (*.ply); empty to measure the synthetic collection instead. */
  std::string data_folder;
  /** \brief Where signatures computed for the benchmarks are kept between runs. */
  std::string cache_folder;
  /** \brief When set, write the χ² cost matrices of BM_Match there and run no benchmark. */
  std::string dump_costs_folder;
  /** \brief When set, write the Laplacians of BM_LaplacianEigenpairs there and run no benchmark. */
  std::string dump_laplacians_folder;
  /** \brief --help was given: print our flags before Google Benchmark prints its own. */
  bool help = false;
};

/** \brief Print the lines of --help that describe BenchOptions. */
void
printBenchOptionsHelp ();

/** \brief Read --data=DIR, --cache=DIR, --dump_costs=DIR and --dump_laplacians=DIR and remove them from argv, so that
  * benchmark::Initialize sees only its own flags. --data defaults to the environment variable
  * PCL_ISOMATCH_DATA, --cache to a folder in the build tree.
  * \param[in,out] argc, argv the program's arguments, without ours on return
  * \param[out] options the parsed flags
  * \param[out] error one line naming the bad flag, set when false is returned
  * \return false when a flag has an empty value or the data folder does not exist
  */
bool
parseBenchOptions (int &argc, char **argv, BenchOptions &options, std::string &error);
} // namespace bench
} // namespace isomatch
} // namespace pcl
