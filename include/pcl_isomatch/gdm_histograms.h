#pragma once

#include <pcl_isomatch/row_major_matrix.h>
#include <pcl_isomatch/signature_matrix.h>

#include <Eigen/Core>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Normalise a geodesic distance matrix to the sum of all its entries (Ruggeri & Saupe
  * 2008, §5), so the entries sum to 1 and no longer carry the shape's units.
  * \param[in] gdm an N×N matrix of non-negative distances
  * \return gdm / (sum of all entries); a copy of \a gdm if that sum is 0
  */
Eigen::MatrixXf
normaliseGDM (const Eigen::MatrixXf &gdm);

/** \brief The shape signature: for each row i of a normalised GDM, the histogram of its
  * off-diagonal entries {m_ij : j ≠ i} (Ruggeri & Saupe 2008, §5).
  *
  * The paper leaves the histogram range open. Here every row uses the same B equal bins over
  * [0, max m_ij] of the whole matrix: the histograms of one shape are comparable with each other,
  * and, since only the ratios m_ij / max m_ij matter, the signature is invariant to uniform
  * scaling. With this range, the sum normalisation of normaliseGDM only fixes the units; it
  * does not change the histograms. A value equal to the maximum falls in the last bin. Each
  * histogram is normalised to sum 1 (each of the N − 1 entries adds 1 / (N − 1)).
  * \param[in] normalised_gdm an N×N matrix, N ≥ 2, of finite non-negative entries
  * \param[in] bins the number B of bins, at least 1
  * \param[out] histograms the N×B signature
  * \param[out] error one line naming the function and what is wrong, set when false is returned
  * \return false on invalid input
  */
bool
computeGDMHistograms (const Eigen::MatrixXf &normalised_gdm, int bins, RowMajorMatrixXf &histograms,
                      std::string &error);

/** \brief As computeGDMHistograms (normalised_gdm, bins), with the B equal bins over [0, range]
  * instead of [0, max]: entries at or beyond \a range fall in the last bin.
  * \param[in] gdm an N×N matrix, N ≥ 2, of finite non-negative entries
  * \param[in] bins the number B of bins, at least 1
  * \param[in] range the upper end of the bins, positive and finite; in the units of \a gdm
  * \param[out] histograms the N×B signature, rows summing to 1
  * \param[out] error one line, set when false is returned
  * \return false on invalid input
  */
bool
computeGDMHistograms (const Eigen::MatrixXf &gdm, int bins, float range, RowMajorMatrixXf &histograms,
                      std::string &error);

/** \brief For each reference point, the histogram of its geodesic distances to every point of
  * the surface (a row of GeodesicFPS's surface distances), over B equal bins on [0, range].
  *
  * Where the GDM row histogram draws on the N − 1 other reference points, this one draws on all
  * the surface's points: a far less noisy estimate of the same distribution (the points are
  * spread evenly over the surface, so each stands for about the same area). Infinite entries
  * (points outside the sampled component) are left out; entries at or beyond \a range fall in
  * the last bin, or, with \a local, are left out: the histogram then describes the surface
  * around the point up to \a range only (each row has its own entry 0, so none is empty). Each
  * histogram sums to 1.
  * \param[in] surface_distances N × V, N ≥ 1, non-negative or +inf, each row with a finite entry
  * \param[in] bins the number B of bins, at least 1
  * \param[in] range the upper end of the bins, positive and finite
  * \param[in] local leave out the entries at or beyond \a range instead of counting them in the
  * last bin
  * \param[in] threads the rows are counted on this many threads, 0 for one per processor (the
  * result does not depend on it)
  * \param[out] histograms the N×B signature
  * \param[out] error one line, set when false is returned
  * \return false on invalid input
  */
bool
computeSurfaceDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range, bool local,
                                  unsigned int threads, RowMajorMatrixXf &histograms, std::string &error);

/** \brief computeSurfaceDistanceHistograms (surface_distances, bins, range) and
  * computeSurfaceDistanceHistograms (surface_distances, local_bins, local_range, true) side by
  * side, counted in one pass over the distances instead of two.
  * \param[in] surface_distances N × V, as for computeSurfaceDistanceHistograms
  * \param[in] bins the number B of bins of the histograms over [0, range], at least 1
  * \param[in] range their upper end, positive and finite
  * \param[in] local_bins the number L of bins of the local histograms, at least 1
  * \param[in] local_range their upper end, positive and finite
  * \param[in] threads as for computeSurfaceDistanceHistograms
  * \param[out] histograms the N × (B + L) matrix of both signatures
  * \param[out] error one line, set when false is returned
  * \return false when either computeSurfaceDistanceHistograms would refuse its input
  */
bool
computeSurfaceAndLocalDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range,
                                          int local_bins, float local_range, unsigned int threads,
                                          RowMajorMatrixXf &histograms, std::string &error);

/** \brief For each reference point, the joint histogram of (geodesic distance to a surface
  * point, how central that point is): B distance bins over [0, range] (the last one open above)
  * times C centrality classes, flattened distance-major (column b·C + c).
  *
  * A point's centrality is its mean geodesic distance to the N reference points (the mean of its
  * column, an estimate of its mean distance to the whole surface: small on a torso, large at the
  * tip of a limb or tail). The classes are its C quantiles over the shape, so each holds 1/C of
  * the points whatever the shape's size and proportions. Two points at the same distance from
  * the reference point, one on the torso and one at a hand, then fall in different bins. Points
  * outside the sampled component (+inf columns) are left out; each histogram sums to 1.
  * \param[in] surface_distances N × V, N ≥ 1, as for computeSurfaceDistanceHistograms
  * \param[in] bins the number B of distance bins, at least 1
  * \param[in] range the upper end of the distance bins, positive and finite
  * \param[in] classes the number C of centrality classes, at least 1
  * \param[out] histograms the N × (B·C) signature
  * \param[out] error one line, set when false is returned
  * \return false on invalid input
  */
bool
computeCentralityDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range, int classes,
                                     RowMajorMatrixXf &histograms, std::string &error);

/** \brief The S largest magnitudes of the GDM's eigenvalues, each divided by the sum of all N
  * magnitudes: a global, isometry-, permutation- and scale-invariant summary of the whole matrix
  * (its singular values, as in Smeets et al.'s SD-GDM), in [0, 1] and summing to at most 1.
  * \param[in] gdm an N×N symmetric matrix of finite entries
  * \param[in] values the number S of values, 1 ≤ S ≤ N
  * \param[out] spectrum a row of S values, descending; all zero for an all-zero matrix
  * \param[out] error one line, set when false is returned
  * \return false on invalid input
  */
bool
normalisedGDMSpectrum (const Eigen::MatrixXf &gdm, int values, Eigen::RowVectorXf &spectrum, std::string &error);

/** \brief The mean of the off-diagonal entries of a square matrix (accumulated in double): the
  * average geodesic distance between two reference points, a scale of the shape that, unlike
  * the maximum, does not hang on one pair of extreme points.
  * \param[in] gdm an N×N matrix, N ≥ 2
  * \return the mean, or 0 for a smaller matrix
  */
float
meanOffDiagonal (const Eigen::MatrixXf &gdm);
} // namespace isomatch
} // namespace pcl
