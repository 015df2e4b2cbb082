#pragma once

#include "benchmark_inputs.h"

#include <string>

namespace pcl
{
namespace isomatch
{
namespace bench
{
/** \brief Write the point-cloud Laplacians that BM_LaplacianEigenpairs solves, so that SciPy's
  * eigsh (bench/scipy_eigsh.py) can be timed on identical input.
  *
  * For every size of kLaplacianPoints: `<folder>/laplacian_<P>_stiffness.mtx` (Matrix Market,
  * coordinate real symmetric, the lower triangle, 17 significant digits) and
  * `<folder>/laplacian_<P>_mass.txt` (one lumped mass per line). `<folder>/laplacians.json` lists
  * them with the area and the eigenvalues our solver finds for the same matrices.
  * \param[in] inputs the surfaces, as the benchmarks get them
  * \param[in] folder the output folder, created if missing
  * \param[out] error one line, set when false is returned
  */
bool
dumpLaplacians (BenchmarkInputs &inputs, const std::string &folder, std::string &error);
} // namespace bench
} // namespace isomatch
} // namespace pcl
