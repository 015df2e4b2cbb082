#include <pcl_isomatch/mesh_laplacian.h>
#include <pcl_isomatch/point_cloud_laplacian.h>
#include <pcl_isomatch/poisson_disk_thinning.h>
#include <pcl_isomatch/spectral_descriptors.h>
#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surface_area.h>

#include "pcd_reading.h"
#include "signature_file_fields.h"

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace
{
// The eigenpairs' row nearest to each reference point: the operator is on the mesh's vertices,
// or on the points it kept, and the reference points are surfels.
std::vector<int>
nearestRows (const pcl::PointCloud<pcl::PointNormal> &points, const pcl::PolygonMesh::ConstPtr &mesh,
             const LaplacianEigenpairs &eigenpairs, const std::vector<pcl::index_t> &reference_indices)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  if (mesh)
    pcl::fromPCLPointCloud2 (mesh->cloud, vertices);
  else
    pcl::copyPointCloud (points, vertices);
  pcl::PointCloud<pcl::PointXYZ>::Ptr rows (new pcl::PointCloud<pcl::PointXYZ>);
  for (const int v : eigenpairs.vertices)
    rows->push_back (vertices[static_cast<std::size_t> (v)]);
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud (rows);
  std::vector<int> nearest;
  pcl::Indices found (1);
  std::vector<float> squared_distances (1);
  for (const pcl::index_t p : reference_indices)
  {
    pcl::PointXYZ query;
    query.getVector3fMap () = points[static_cast<std::size_t> (p)].getVector3fMap ();
    tree.nearestKSearch (query, 1, found, squared_distances);
    nearest.push_back (found[0]);
  }
  return nearest;
}

Eigen::VectorXd
heatKernelRowTimes (const SpectralSignatureParameters &parameters)
{
  // λ̃ₖ = 4πk on a surface of unit area (Weyl's law); the last pair is the zero one's successor count.
  const double last_eigenvalue_index = parameters.eigenpairs - 1;
  const double first = 4.0 * std::log (10.0) / (4.0 * M_PI * last_eigenvalue_index);
  const double last = parameters.longest_time_share * 4.0 * std::log (10.0) / (4.0 * M_PI);
  return Eigen::VectorXd::LinSpaced (parameters.heat_kernel_times, std::log (first), std::log (last)).array ().exp ();
}

std::string
describeRows (const SpectralSignatureParameters &parameters)
{
  std::ostringstream line;
  if (parameters.row_kind == SpectralRowKind::WAVE_KERNEL)
    line << "wks_energies=" << parameters.wave_kernel_energies;
  else
    line << "hks_times=" << parameters.heat_kernel_times << "x" << parameters.longest_time_share;
  return line.str ();
}

Eigen::MatrixXd
kernelRows (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows,
            const SpectralSignatureParameters &parameters)
{
  if (parameters.row_kind == SpectralRowKind::WAVE_KERNEL)
    return waveKernelSignature (eigenpairs, rows, parameters.wave_kernel_energies, SpectralScale::UNIT_AREA);
  return heatKernelSignature (eigenpairs, rows, heatKernelRowTimes (parameters), SpectralScale::UNIT_AREA);
}

Eigen::Index
spectrumRows (Eigen::Index eigenvalues, Eigen::Index columns)
{
  return (eigenvalues + columns - 1) / columns;
}
} // namespace

SignatureParameters
spectralReferenceParameters (const SpectralSignatureParameters &parameters)
{
  SignatureParameters reference = parameters.reference;
  reference.sampling = SamplingMethod::FARTHEST_POINT;
  reference.histogram_source = HistogramSource::REFERENCE_POINTS;
  reference.histogram_range = HistogramRange::MAXIMUM;
  reference.local_bins = 0;
  reference.centrality_classes = 0;
  reference.spectrum_values = 0;
  return reference;
}

std::string
describeSurfaceEigenpairs (const SpectralSignatureParameters &parameters)
{
  return "laplacian=mesh_cotangent,else_cloud_k=" + std::to_string (kDefaultLaplacianNeighbours) +
         "_plane30_thinned_to=" + std::to_string (parameters.max_laplacian_points) +
         " eigenpairs=" + std::to_string (parameters.eigenpairs);
}

std::string
describeSpectralSignatureParameters (const SpectralSignatureParameters &parameters)
{
  std::ostringstream line;
  line << "spectral_signature " << describeSignatureParameters (spectralReferenceParameters (parameters)) << " "
       << describeSurfaceEigenpairs (parameters) << " " << describeRows (parameters)
       << " unit_area row_sum_1 shapedna=" << parameters.spectrum_eigenvalues
       << " area=mesh,else_estimate_k=" << kDefaultAreaNeighbour;
  return line.str ();
}

bool
computeSurfaceEigenpairs (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &points,
                          const pcl::PolygonMesh::ConstPtr &mesh, const SpectralSignatureParameters &parameters,
                          LaplacianEigenpairs &eigenpairs, std::string &error)
{
  LaplaceBeltramiOperator laplacian;
  if (mesh)
  {
    if (!buildMeshLaplacian (*mesh, laplacian, error))
      return false;
  }
  else
  {
    PoissonDiskThinning<pcl::PointNormal> thinning;
    thinning.setInputCloud (points);
    thinning.setMaxPoints (parameters.max_laplacian_points);
    pcl::Indices kept;
    thinning.filter (kept);
    if (kept.empty ())
    {
      error = "the cloud could not be thinned for its Laplacian";
      return false;
    }
    pcl::PointCloud<pcl::PointNormal> thinned;
    pcl::copyPointCloud (*points, kept, thinned);
    if (!buildPointCloudLaplacian (thinned, kDefaultLaplacianNeighbours, laplacian, error))
      return false;
    // Rows name the surface's own points, as for a cloud used whole.
    for (int &vertex : laplacian.vertices)
      vertex = static_cast<int> (kept[static_cast<std::size_t> (vertex)]);
  }
  return computeLaplacianEigenpairs (laplacian, parameters.eigenpairs, eigenpairs, error);
}

void
assembleSpectralSignature (const pcl::PointCloud<pcl::PointNormal> &points, const pcl::PolygonMesh::ConstPtr &mesh,
                           const LaplacianEigenpairs &eigenpairs, const std::vector<pcl::index_t> &reference_indices,
                           double area, const SpectralSignatureParameters &parameters, SpectralSignature &signature)
{
  LaplacianEigenpairs used = eigenpairs;
  used.values.conservativeResize (parameters.eigenpairs);
  used.vectors.conservativeResize (Eigen::NoChange, parameters.eigenpairs);
  Eigen::MatrixXd rows = kernelRows (used, nearestRows (points, mesh, used, reference_indices), parameters);
  rows = rows.array ().colwise () / rows.rowwise ().sum ().array ();
  signature = SpectralSignature ();
  signature.rows = rows.cast<float> ();
  // Rounded to float as packSpectralSignature stores them, so that a signature read back from its
  // file or a retrieval cache matches exactly as the one computed.
  signature.spectrum = shapeDNA (used, parameters.spectrum_eigenvalues, true).cast<float> ().cast<double> ();
  signature.area = static_cast<float> (area);
  signature.reference_indices = reference_indices;
}

bool
computeSpectralSignature (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &points,
                          const pcl::PolygonMesh::ConstPtr &mesh, double mesh_area,
                          const SpectralSignatureParameters &parameters, SpectralSignature &signature,
                          std::string &error)
{
  if (parameters.heat_kernel_times < 2 || parameters.wave_kernel_energies < 2 || parameters.spectrum_eigenvalues < 1 ||
      parameters.eigenpairs <= parameters.spectrum_eigenvalues || !(parameters.longest_time_share > 0.0))
  {
    error = "the spectral signature needs at least 2 diffusion times or energies, at least 1 eigenvalue in its "
            "spectrum, more eigenpairs than that and a positive longest time";
    return false;
  }
  const auto start = std::chrono::steady_clock::now ();
  SignatureResult reference;
  if (!computeSignature (points, spectralReferenceParameters (parameters), reference, error))
    return false;
  const auto referenced = std::chrono::steady_clock::now ();
  LaplacianEigenpairs eigenpairs;
  if (!computeSurfaceEigenpairs (points, mesh, parameters, eigenpairs, error))
    return false;
  const auto solved = std::chrono::steady_clock::now ();
  const double area = mesh_area > 0.0 ? mesh_area : estimateSurfaceArea (*points, kDefaultAreaNeighbour);
  if (!(area > 0.0 && std::isfinite (area)))
  {
    error = "its surface area is zero or cannot be estimated";
    return false;
  }
  assembleSpectralSignature (*points, mesh, eigenpairs, reference.reference_indices, area, parameters, signature);
  signature.reference_seconds = std::chrono::duration<double> (referenced - start).count ();
  signature.eigenpair_seconds = std::chrono::duration<double> (solved - referenced).count ();
  return true;
}

RowMajorMatrixXf
packSpectralSignature (const SpectralSignature &signature)
{
  const Eigen::Index n = signature.rows.rows (), columns = signature.rows.cols ();
  const Eigen::Index eigenvalues = signature.spectrum.size (), spectrum_rows = spectrumRows (eigenvalues, columns);
  RowMajorMatrixXf packed = RowMajorMatrixXf::Zero (n + spectrum_rows + 1, columns);
  packed.topRows (n) = signature.rows;
  for (Eigen::Index k = 0; k < eigenvalues; ++k)
    packed (n + k / columns, k % columns) = static_cast<float> (signature.spectrum (k));
  packed (n + spectrum_rows, 0) = static_cast<float> (signature.area);
  packed (n + spectrum_rows, 1) = static_cast<float> (eigenvalues);
  return packed;
}

bool
unpackSpectralSignature (const RowMajorMatrixXf &packed, SpectralSignature &signature, std::string &error)
{
  const Eigen::Index columns = packed.cols ();
  const auto refuse = [&error] {
    error = "not a spectral signature of this version's layout";
    return false;
  };
  if (columns < 2 || packed.rows () < 3 || !packed.allFinite ())
    return refuse ();
  const float area = packed (packed.rows () - 1, 0), count = packed (packed.rows () - 1, 1);
  if (!(area > 0.f) || !(count >= 1.f) || count != std::floor (count))
    return refuse ();
  const auto eigenvalues = static_cast<Eigen::Index> (count);
  const Eigen::Index spectrum_rows = spectrumRows (eigenvalues, columns);
  const Eigen::Index n = packed.rows () - 1 - spectrum_rows;
  if (n < 1)
    return refuse ();
  SpectralSignature unpacked;
  unpacked.rows = packed.topRows (n);
  if (!(unpacked.rows.array () >= 0.f && unpacked.rows.array () <= 1.f).all ())
    return refuse ();
  unpacked.spectrum.resize (eigenvalues);
  for (Eigen::Index k = 0; k < eigenvalues; ++k)
    unpacked.spectrum (k) = packed (n + k / columns, k % columns);
  unpacked.area = area;
  signature = std::move (unpacked);
  return true;
}

bool
saveSpectralSignature (const std::string &path, const SpectralSignature &signature, std::string &error)
{
  return detail::writeSignatureField (path, detail::kSpectralSignatureField, packSpectralSignature (signature), error);
}

bool
loadSpectralSignature (const std::string &path, SpectralSignature &signature, std::string &error)
{
  std::vector<std::string> fields;
  if (detail::readPcdFieldNames (path, fields) &&
      std::find (fields.begin (), fields.end (), detail::kGDMSignatureField) != fields.end ())
  {
    error = "'" + path +
            "' is a GDM histogram signature, not a spectral one; match it with -method gdm, or compute "
            "a spectral one with pcl_isomatch_signature";
    return false;
  }
  RowMajorMatrixXf packed;
  if (!detail::readSignatureField (path, detail::kSpectralSignatureField, packed, error))
    return false;
  if (!unpackSpectralSignature (packed, signature, error))
  {
    error = "spectral signature '" + path + "' is " + error + "; recompute it with pcl_isomatch_signature";
    return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
