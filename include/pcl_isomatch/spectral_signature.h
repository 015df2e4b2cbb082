#pragma once

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/signature_pipeline.h>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Reference points of the spectral signature by default: fewer than the GDM signature's,
  * because a heat kernel row already describes the whole surface around its point. */
constexpr int kDefaultSpectralReferencePoints = 128;

/** \brief Eigenvalues of the spectral signature's global term by default: ShapeDNA of the 20
  * smallest ranks TOSCA-76 better than of the 50 (shapedna20 against shapedna in
  * docs/RESULTS.md; chosen on all 76 shapes, so not a held-out choice). */
constexpr int kDefaultSpectrumEigenvalues = 20;

/** \brief What each reference point's row of the spectral signature holds. */
enum class SpectralRowKind
{
  /** The heat kernel signature at T diffusion times (Sun, Ovsjanikov & Guibas 2009). */
  HEAT_KERNEL,
  /** The wave kernel signature at E log-energies (Aubry, Schlickewei & Cremers 2011). */
  WAVE_KERNEL
};

/** \brief The settings of the spectral signature: the paper's architecture with spectral rows. */
struct SpectralSignatureParameters
{
  /** The eSIG and the geodesic farthest point sampling of the N reference points, as for the GDM
    * signature (only their graph and sampling fields are used). */
  SignatureParameters reference = defaultReference ();
  /** Laplace–Beltrami eigenpairs, the zero one included: the heat kernel rows sum over them. */
  int eigenpairs = 51;
  /** What the rows hold; the heat kernel ranks TOSCA-76 better (docs/SPECTRAL_STUDY.md). */
  SpectralRowKind row_kind = SpectralRowKind::HEAT_KERNEL;
  /** T diffusion times per row of the heat kernel, log-spaced in the unit-area form between the time at which the
    * last eigenfunction and, times longest_time_share, the first has decayed by 10⁻⁴
    * (Sun et al.'s 4 ln 10 / λ, with λ from Weyl's law): the same times for every shape. */
  int heat_kernel_times = 8;
  double longest_time_share = 0.25;
  /** E energies per row of the wave kernel, spread over the log-eigenvalues summed
    * (waveKernelSignature). */
  int wave_kernel_energies = 16;
  /** K: the global term's eigenvalues (ShapeDNA times the area). */
  int spectrum_eigenvalues = kDefaultSpectrumEigenvalues;
  /** A cloud's Laplacian is built on at most this many of its points (PoissonDiskThinning), on
    * kDefaultLaplacianNeighbours neighbours each; a mesh's is its own cotangent Laplacian. */
  std::size_t max_laplacian_points = 10000;

  static SignatureParameters
  defaultReference ()
  {
    SignatureParameters reference;
    reference.reference_points = kDefaultSpectralReferencePoints;
    return reference;
  }
};

/** \brief The GDM pipeline settings that pick the spectral signature's reference points: the
  * reference point graph and farthest point sampling of \a parameters.reference, with only the GDM
  * of the reference points computed (no histograms of distances to the whole surface). */
SignatureParameters
spectralReferenceParameters (const SpectralSignatureParameters &parameters);

/** \brief One line naming every setting the spectral signature depends on, e.g. for a cache key. */
std::string
describeSpectralSignatureParameters (const SpectralSignatureParameters &parameters);

/** \brief A shape's spectral signature: one heat or wave kernel row per reference point, matched one to
  * one as the GDM histograms are, and two global terms. Every part is isometry-invariant and,
  * but for the area, invariant to scale. */
struct SpectralSignature
{
  /** N × T (or N × E): the unit-area heat (wave) kernel signature of each reference point,
    * normalised to sum 1. */
  RowMajorMatrixXf rows;
  /** K eigenvalues times the area (the scale-invariant ShapeDNA). */
  Eigen::VectorXd spectrum;
  /** The surface area: the mesh's, else estimated from the points. */
  double area = 0.0;
  /** The input indices of the reference points, in row order. */
  std::vector<pcl::index_t> reference_indices;
  /** Wall-clock seconds of the eSIG with the reference points, and of the Laplacian with its
    * eigenpairs (computeSpectralSignature; 0 from assembleSpectralSignature). */
  double reference_seconds = 0, eigenpair_seconds = 0;
};

/** \brief How computeSurfaceEigenpairs obtains them under \a parameters, for cache keys. */
std::string
describeSurfaceEigenpairs (const SpectralSignatureParameters &parameters);

/** \brief The Laplace–Beltrami eigenpairs of a surface as the spectral signature takes them: of
  * the mesh's cotangent Laplacian when \a mesh is set (whose vertices \a points need not be), else
  * of the points' own Laplacian, on at most parameters.max_laplacian_points of them. Rows name
  * vertices of the mesh, or points of \a points.
  * \return false, with one line in \a error, when the operator cannot be built or solved
  */
bool
computeSurfaceEigenpairs (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &points,
                          const pcl::PolygonMesh::ConstPtr &mesh, const SpectralSignatureParameters &parameters,
                          LaplacianEigenpairs &eigenpairs, std::string &error);

/** \brief The spectral signature from its parts, computed before (and shared with other uses).
  * \param[in] points the surface's oriented points, which \a reference_indices name
  * \param[in] mesh the mesh the eigenpairs are of, or null when they are of \a points
  * \param[in] eigenpairs at least parameters.eigenpairs pairs (computeSurfaceEigenpairs)
  * \param[in] reference_indices the reference points (SignatureResult::reference_indices)
  * \param[in] area the surface area, positive
  * \param[in] parameters the settings
  * \param[out] signature the signature
  */
void
assembleSpectralSignature (const pcl::PointCloud<pcl::PointNormal> &points, const pcl::PolygonMesh::ConstPtr &mesh,
                           const LaplacianEigenpairs &eigenpairs, const std::vector<pcl::index_t> &reference_indices,
                           double area, const SpectralSignatureParameters &parameters, SpectralSignature &signature);

/** \brief Compute the spectral signature of a surface: eSIG → N farthest reference points →
  * Laplace–Beltrami eigenpairs → heat kernel rows, ShapeDNA and area.
  * \param[in] points the surface's oriented points (surfels of a mesh, or a cloud with normals)
  * \param[in] mesh the mesh \a points were sampled from, whose Laplacian is then used; or null
  * \param[in] mesh_area the mesh's area (SurfaceLoadingReport::mesh_area); 0 estimates it from
  * the points
  * \param[in] parameters the settings
  * \param[out] signature the signature
  * \param[out] error one line saying what went wrong, set when false is returned
  */
bool
computeSpectralSignature (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &points,
                          const pcl::PolygonMesh::ConstPtr &mesh, double mesh_area,
                          const SpectralSignatureParameters &parameters, SpectralSignature &signature,
                          std::string &error);

/** \brief The signature as one matrix of T columns, for caches and files: the N rows, then the K
  * eigenvalues row after row (the last row padded with zeros), then a row holding the area and K.
  */
RowMajorMatrixXf
packSpectralSignature (const SpectralSignature &signature);

/** \brief Read back what packSpectralSignature wrote (reference indices are not kept).
  * \return false, with one line in \a error, when \a packed is not of that layout
  */
bool
unpackSpectralSignature (const RowMajorMatrixXf &packed, SpectralSignature &signature, std::string &error);

/** \brief Write a spectral signature as a binary .pcd (field `spectral_signature`, the packed
  * rows), atomically; on failure no file is left at \a path. */
bool
saveSpectralSignature (const std::string &path, const SpectralSignature &signature, std::string &error);

/** \brief Read a file that saveSpectralSignature wrote; refused with one line when it is not one
  * (a GDM signature, a truncated or corrupt file). */
bool
loadSpectralSignature (const std::string &path, SpectralSignature &signature, std::string &error);
} // namespace isomatch
} // namespace pcl
