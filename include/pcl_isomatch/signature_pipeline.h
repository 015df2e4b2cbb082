#pragma once

#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/geodesic_fps.h>
#include <pcl_isomatch/signature_matrix.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The default largest number of eSIG vertices, M: a larger cloud is first thinned to at
  * most M evenly spread points (PoissonDiskThinning), and the eSIG, the reference points and the
  * GDM are computed on those.
  *
  * 30000 is the number of surfels the tools draw from a mesh by default, so their default
  * signatures are not thinned. At that density the eSIG's geodesic error (mean about 1 % on
  * the surfaces of test_esig_estimation) lies far below the width of a histogram bin (1/16 of the
  * largest distance for B = 16), while the cost of the shortest paths grows with the number of
  * points: denser clouds add time and memory, not precision. On the 76 TOSCA meshes, signatures
  * of 200000-point samples thinned to 30000 retrieve as well as those of 30000-point samples.
  */
constexpr std::size_t kDefaultMaxGraphPoints = 30000;

/** \brief Which distances each reference point's histogram counts. */
enum class HistogramSource
{
  /** The paper's: the GDM row, the distances to the N − 1 other reference points. */
  REFERENCE_POINTS,
  /** The distances to every point of the (thinned) surface: the same distribution as the GDM
    * row, estimated from thousands of points instead of N − 1, so far less noisy. */
  SURFACE
};

/** \brief Where the B equal bins of every histogram end, as a multiple of a scale of the shape
  * (so the signature stays scale-invariant). */
enum class HistogramRange
{
  /** The paper's reading: [0, largest distance]. */
  MAXIMUM,
  /** [0, kMeanRangeFactor × mean distance between reference points]; farther distances fall
    * in the last bin. The mean does not hang on one pair of extreme points. */
  MEAN
};

/** \brief The bins of HistogramRange::MEAN end at this multiple of the mean distance. */
constexpr float kMeanRangeFactor = 3.f;

/** \brief The local histograms (SignatureParameters::local_bins) describe the surface up to
  * this multiple of the mean distance between reference points. */
constexpr float kLocalRangeFactor = 0.5f;

/** \brief The eSIG's largest normal angle of the default signature, stricter than the paper
  * reading's kDefaultMaxNormalAngle: on TOSCA-76 it cuts more of the edges that join touching
  * parts of a shape (docs/PARAMETER_STUDY.md). */
constexpr float kDefaultSignatureNormalAngle = static_cast<float> (30.0 * M_PI / 180.0);

/** \brief The settings of a GDM signature (Ruggeri & Saupe 2008, §3–§5). */
struct SignatureParameters
{
  /** The eSIG's spheres of influence reach the k-th nearest neighbour. */
  int k = kDefaultESIGNeighbours;
  /** The largest unsigned angle between the normals of two joined points, in radians. */
  float max_normal_angle = kDefaultSignatureNormalAngle;
  /** N, the number of reference points and of histograms; at least 2. */
  int reference_points = GeodesicFPS::kDefaultReferencePoints;
  /** B, the number of bins of each histogram (the paper's 16). */
  int bins = 16;
  /** Farthest point (the paper's FPS) or uniform (US) sampling of the reference points. */
  SamplingMethod sampling = SamplingMethod::FARTHEST_POINT;
  /** The seed of uniform sampling. */
  unsigned seed = 0;
  /** The number of threads, 0 for one per processor; the result does not depend on it. */
  int threads = 0;
  /** M: clouds of more points are thinned to at most M before the eSIG; 0 never thins. */
  std::size_t max_graph_points = kDefaultMaxGraphPoints;
  /** What the histograms count; REFERENCE_POINTS with MAXIMUM is the paper's method. */
  HistogramSource histogram_source = HistogramSource::SURFACE;
  /** Where the histograms' bins end. */
  HistogramRange histogram_range = HistogramRange::MEAN;
  /** With HistogramSource::SURFACE, L > 0 appends to each row a second histogram of L bins:
    * the distances below kLocalRangeFactor × the mean distance alone, normalised among
    * themselves, so the shape of the surface around the point (a thin tail, a thick torso)
    * weighs as much as the global distribution. The signature then has B + L columns. */
  int local_bins = 16;
  /** With HistogramSource::SURFACE, C > 1 splits each distance bin by how central the surface
    * points in it are, in C classes of equal size (computeCentralityDistanceHistograms): the
    * global part then has B × C columns. 0 or 1: one class. */
  int centrality_classes = 0;
  /** With HistogramSource::SURFACE, S > 0 appends to every row the same S values: the GDM's
    * normalised spectrum (normalisedGDMSpectrum), a global summary of the shape. Every matched
    * pair then adds the χ² of the two spectra, so δh weighs it like the average row. */
  int spectrum_values = 16;
};

/** \brief Settings of the paper's method exactly (GDM row histograms over [0, max], no local
  * bins, centrality classes or spectrum, the eSIG's kDefaultMaxNormalAngle), the other fields at
  * their defaults. */
SignatureParameters
paperSignatureParameters ();

/** \brief One line naming every field of \a parameters that the signature depends on (all but
  * the thread count), e.g. for the key of a descriptor cache.
  * \param[in] parameters the settings
  * \return e.g. "n=256 bins=16 k=6 angle=60 sampling=fps seed=0 graph_points=30000 histograms=surface range=mean
  * local_bins=0 centrality_classes=0 spectrum_values=0"
  */
std::string
describeSignatureParameters (const SignatureParameters &parameters);

/** \brief A signature and what was learnt on the way. */
struct SignatureResult
{
  /** N×B: row i is the histogram of reference point i. */
  RowMajorMatrixXf signature;
  /** The cloud indices of the reference points, in the order of the rows. */
  std::vector<pcl::index_t> reference_indices;
  /** The N×N geodesic distances between the reference points, in the cloud's units (before
    * normaliseGDM). */
  Eigen::MatrixXf gdm;
  /** The number of eSIG vertices (the points after any thinning), of its edges, and of its
    * vertices outside its largest connected component. */
  std::size_t graph_vertices = 0, graph_edges = 0, dropped_vertices = 0;
  /** Wall-clock seconds of the three stages: the eSIG (with any thinning and its search
    * structure), the reference points with their GDM, and the normalisation with the
    * histograms. */
  double esig_seconds = 0, fps_seconds = 0, histogram_seconds = 0;
};

/** \brief Compute the GDM signature of an oriented point cloud: (thinning →) eSIG → reference
  * points and GDM → normalised row histograms.
  *
  * Points with NaN or infinite coordinates, points whose normal is zero or not finite, and every
  * copy of an earlier point's exact position are left out first (reference indices still name
  * points of \a surface). Refused, with one error line: fewer such points than N or than k + 1,
  * points that all coincide, a bounding box diagonal outside 1e-15 … 1e15 units (where squared
  * float distances underflow or overflow; the signature does not depend on scale), a largest
  * connected part of the graph smaller than N. Of a graph in several parts the largest is used,
  * with a PCL_WARN (result.dropped_vertices says how many points that left out).
  * \param[in] surface the surfels (positions and normals) of one shape
  * \param[in] parameters the settings; parameters.bins sets B at run time
  * \param[out] result the signature and its by-products
  * \param[out] error one line saying what went wrong and what to do, set when false is returned
  * \return true on success
  */
bool
computeSignature (const pcl::PointCloud<pcl::PointNormal>::ConstPtr &surface, const SignatureParameters &parameters,
                  SignatureResult &result, std::string &error);

/** \brief The stages behind computeSignature, for any point and normal types: the one code path
  * shared by computeSignature and GDMHistogramSignature.
  * \param[in] cloud the points
  * \param[in] indices the points of the shape, or null for all
  * \param[in] normals one normal per point of \a cloud
  * \param[in] search the search structure for the eSIG, or null to create a k-d tree
  * \param[in] parameters the settings
  * \param[out] result the signature and its by-products
  * \param[out] error one line saying what went wrong, set when false is returned
  * \return true on success
  */
template <typename PointInT, typename PointNT>
bool
computeSignatureStages (const typename pcl::PointCloud<PointInT>::ConstPtr &cloud, const pcl::IndicesConstPtr &indices,
                        const typename pcl::PointCloud<PointNT>::ConstPtr &normals,
                        const typename pcl::search::Search<PointInT>::Ptr &search,
                        const SignatureParameters &parameters, SignatureResult &result, std::string &error);
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/signature_pipeline.hpp>
#endif
