// pcl_isomatch_bench: Google Benchmark cases for matching, signatures and retrieval (issue 3).
// Our flags (--data, --cache, --dump_costs) are read and removed before benchmark::Initialize.
#include "bench_options.h"
#include "benchmark_cases.h"
#include "benchmark_inputs.h"
#include "cost_dump.h"
#include "laplacian_dump.h"

#include <benchmark/benchmark.h>

#include <omp.h>

#include <cstdio>
#include <string>

int
main (int argc, char **argv)
{
  using namespace pcl::isomatch::bench;
  BenchOptions options;
  std::string error;
  if (!parseBenchOptions (argc, argv, options, error))
  {
    std::fprintf (stderr, "pcl_isomatch_bench: %s\n", error.c_str ());
    return 1;
  }
  if (options.help)
    printBenchOptionsHelp ();

  BenchmarkInputs inputs (options);
  if (!options.dump_costs_folder.empty ())
  {
    if (!dumpCostMatrices (inputs, options.dump_costs_folder, error))
    {
      std::fprintf (stderr, "pcl_isomatch_bench: cannot dump the cost matrices: %s\n", error.c_str ());
      return 1;
    }
    return 0;
  }

  if (!options.dump_laplacians_folder.empty ())
  {
    if (!dumpLaplacians (inputs, options.dump_laplacians_folder, error))
    {
      std::fprintf (stderr, "pcl_isomatch_bench: cannot dump the Laplacians: %s\n", error.c_str ());
      return 1;
    }
    return 0;
  }

  registerMatchBenchmarks (inputs);
  registerCostMatrixBenchmarks (inputs);
  registerSignatureBenchmarks (inputs);
  registerShortestPathBenchmarks (inputs);
  registerQuantileBenchmarks (inputs);
  registerSpectralBenchmarks (inputs);
  if (!registerRetrievalBenchmark (inputs))
    std::fprintf (stderr, "pcl_isomatch_bench: BM_Retrieval skipped: it needs the TOSCA folder "
                          "(--data=DIR or PCL_ISOMATCH_DATA)\n");

  benchmark::Initialize (&argc, argv);
  if (benchmark::ReportUnrecognizedArguments (argc, argv))
    return 1;
  const auto match_shapes = inputs.matchShapes ();
  benchmark::AddCustomContext ("pcl_isomatch_shapes", inputs.sourceName ());
  benchmark::AddCustomContext ("pcl_isomatch_match_pair", match_shapes.first + " vs " + match_shapes.second);
  benchmark::AddCustomContext ("pcl_isomatch_signature_shape", inputs.signatureShape ());
  benchmark::AddCustomContext ("pcl_isomatch_compiler", PCL_ISOMATCH_BENCH_COMPILER);
  benchmark::AddCustomContext ("pcl_isomatch_build_type", PCL_ISOMATCH_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext ("pcl_isomatch_openmp_threads", std::to_string (omp_get_max_threads ()));
  benchmark::RunSpecifiedBenchmarks ();
  benchmark::Shutdown ();
  return 0;
}
