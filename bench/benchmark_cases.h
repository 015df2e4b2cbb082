#pragma once

#include "benchmark_inputs.h"

#include <vector>

namespace pcl
{
namespace isomatch
{
namespace bench
{
/** \brief The signature sizes N of BM_Match and BM_Assignment, and of the dumped cost matrices. */
inline const std::vector<int> kMatchSizes = {256, 512, 1024};

/** \brief Register BM_Match/<N> (χ² cost matrix + exact assignment, matchSignatures) and
  * BM_Assignment/<N> (the solver alone, on the same cost matrix, as SciPy is timed).
  * \param[in] inputs the signatures; must outlive the benchmark run
  */
void
registerMatchBenchmarks (BenchmarkInputs &inputs);

/** \brief Register BM_Signature/<points> (N = 256), BM_SignatureUnthinned/<points> (N = 256, no
  * thinning before the eSIG) and BM_SignatureReferencePoints/<N> (30k points): computeSignature of a
  * sampled surface, with the per-stage seconds and the peak memory as counters.
  * \param[in] inputs the surfaces; must outlive the benchmark run
  */
void
registerSignatureBenchmarks (BenchmarkInputs &inputs);

/** \brief Register BM_ShortestPaths (ShortestPathSearch::distancesFrom) and BM_BoostDijkstra
  * (boost::dijkstra_shortest_paths, the tests' oracle, with a same_bits counter saying whether it
  * gave our distances): one full run per iteration, from sources cycling over the eSIG of the
  * 30k-point signature surface, one thread each.
  * \param[in] inputs the surfaces; must outlive the benchmark run
  */
void
registerShortestPathBenchmarks (BenchmarkInputs &inputs);

/** \brief Register BM_ChiSquareCostMatrix/<block bytes> (the χ² cost matrix of BM_Match/256's
  * pair by the kernel of one instruction set, skipped where the processor lacks it) and
  * BM_ChiSquareCostMatrixPlain (one chiSquareDistance per pair), each with a same_bits counter.
  * \param[in] inputs the signatures; must outlive the benchmark run
  */
void
registerCostMatrixBenchmarks (BenchmarkInputs &inputs);

/** \brief Register BM_FenceQuantiles (the eSIG's bucketed quartile selection) and
  * BM_NthElementQuantiles (std::nth_element on a copy, the plain way, with a same_bits counter
  * saying whether it gave the eSIG's quartiles), on the eSIG edge lengths of the 30k-point
  * signature surface, one thread each.
  * \param[in] inputs the surfaces; must outlive the benchmark run
  */
void
registerQuantileBenchmarks (BenchmarkInputs &inputs);

/** \brief The surface sizes of BM_PointCloudLaplacian and BM_LaplacianEigenpairs, and of the
  * dumped Laplacians. */
inline const std::vector<int> kLaplacianPoints = {10000, 30000};
/** \brief The eigenpairs they compute: the spectral methods' zero one and 50 more. */
constexpr int kLaplacianEigenpairs = 51;
/** \brief Register BM_PointCloudLaplacian/<points> (buildPointCloudLaplacian of the signature
  * shape's sampled surface, k = kDefaultLaplacianNeighbours) and BM_LaplacianEigenpairs/<points> (its
  * 51 smallest eigenpairs, computeLaplacianEigenpairs), one thread each.
  * \param[in] inputs the surfaces; must outlive the benchmark run
  */
void
registerSpectralBenchmarks (BenchmarkInputs &inputs);
/** \brief Register BM_Retrieval: the all-against-all dissimilarity matrix of the data folder's
  * signatures on all cores, with its retrieval scores as counters. Only when a data folder is given.
  * \param[in] inputs the signatures; must outlive the benchmark run
  * \return false (having registered nothing) when there is no data folder
  */
bool
registerRetrievalBenchmark (BenchmarkInputs &inputs);
} // namespace bench
} // namespace isomatch
} // namespace pcl
