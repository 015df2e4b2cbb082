#include "laplacian_dump.h"

#include "benchmark_cases.h"
#include "dump_folder.h"

#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/point_cloud_laplacian.h>

#include <filesystem>
#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace bench
{
bool
dumpLaplacians (BenchmarkInputs &inputs, const std::string &folder, std::string &error)
{
  namespace fs = std::filesystem;
  if (!createDumpFolder (folder, error))
    return false;
  std::ostringstream json;
  json.precision (17);
  json << "{\n  \"shape\": \"" << inputs.signatureShape () << "\",\n  \"eigenpairs\": " << kLaplacianEigenpairs
       << ",\n  \"laplacians\": [";
  for (std::size_t i = 0; i < kLaplacianPoints.size (); ++i)
  {
    const int points = kLaplacianPoints[i];
    pcl::PointCloud<pcl::PointNormal> surface;
    LaplaceBeltramiOperator laplacian;
    LaplacianEigenpairs eigenpairs;
    if (!inputs.sampleShape (inputs.signatureShape (), static_cast<std::size_t> (points), surface, error) ||
        !buildPointCloudLaplacian (surface, kDefaultLaplacianNeighbours, laplacian, error) ||
        !computeLaplacianEigenpairs (laplacian, kLaplacianEigenpairs, eigenpairs, error))
      return false;
    const Eigen::SparseMatrix<double> lower = laplacian.stiffness.triangularView<Eigen::Lower> ();
    std::ostringstream stiffness, mass;
    stiffness.precision (17);
    mass.precision (17);
    stiffness << "%%MatrixMarket matrix coordinate real symmetric\n"
              << lower.rows () << " " << lower.cols () << " " << lower.nonZeros () << "\n";
    for (Eigen::Index column = 0; column < lower.outerSize (); ++column)
      for (Eigen::SparseMatrix<double>::InnerIterator entry (lower, column); entry; ++entry)
        stiffness << entry.row () + 1 << " " << entry.col () + 1 << " " << entry.value () << "\n";
    for (Eigen::Index row = 0; row < laplacian.mass.size (); ++row)
      mass << laplacian.mass (row) << "\n";
    const std::string stem = "laplacian_" + std::to_string (points);
    if (!writeTextFileAtomically ((fs::path (folder) / (stem + "_stiffness.mtx")).string (), stiffness.str (), error) ||
        !writeTextFileAtomically ((fs::path (folder) / (stem + "_mass.txt")).string (), mass.str (), error))
      return false;
    json << (i ? ",\n" : "\n") << "    {\"points\": " << points << ", \"stiffness\": \"" << stem
         << "_stiffness.mtx\", \"mass\": \"" << stem << "_mass.txt\", \"area\": " << eigenpairs.area
         << ", \"eigenvalues\": [";
    for (Eigen::Index k = 0; k < eigenpairs.values.size (); ++k)
      json << (k ? ", " : "") << eigenpairs.values (k);
    json << "]}";
  }
  json << "\n  ]\n}\n";
  return writeTextFileAtomically ((fs::path (folder) / "laplacians.json").string (), json.str (), error);
}
} // namespace bench
} // namespace isomatch
} // namespace pcl
