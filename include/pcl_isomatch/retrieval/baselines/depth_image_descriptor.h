#pragma once

#include <pcl_isomatch/row_major_matrix.h>
#include <pcl_isomatch/signature_matrix.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief The settings of the depth-image descriptor (Vranić's depth buffer, the "Depth-images"
  * row of Ruggeri & Saupe's Table 1).
  */
struct DepthImageParameters
{
  /** The side of each square depth image, in pixels (the paper's 256). */
  int image_size = 256;
  /** The DFT coefficients (u, v) with |u| + |v| ≤ this are kept (Vranić: 8, 73 per image). */
  int max_frequency = 8;
  /** Each surfel is drawn as a disk whose radius is the distance to its k-th nearest neighbour.
    * Random samples leave gaps: the largest empty disk among N uniform samples holds about ln N
    * samples' worth of area, so k must be near ln N (10 for 30000) for the splats to leave no
    * holes through which the far side would show. The blur this adds (a few pixels) is far below
    * the wavelengths the descriptor keeps (image side / k). */
  int splat_neighbours = 12;
};

/** \brief The six views, in the order +x, −x, +y, −y, +z, −z of the normalised pose; in each, 0
  * where no surface is seen, else a value in (0, 1], larger nearer to the viewer. */
using DepthImages = std::array<RowMajorMatrixXf, 6>;

/** \brief Move a cloud into its normalised pose: PCA axes, signs, and the unit cube.
  *
  * The centroid goes to the origin and the points are expressed in the eigenvectors of their
  * covariance, largest variance first (x). Each axis is turned so that Σ sign (c) c² over the
  * coordinates c along it is non-negative (Vranić's reflection normalisation: the heavier side
  * is positive). The bounding box is then centred and divided by its largest half-side, so the
  * points lie in the cube [-1, 1]³ and touch two opposite faces of it. The result is invariant to
  * rotation, translation, reflection and uniform scaling of the input, except where two
  * variances are equal or a sign sum is 0 (the pose of a sphere or of a box is then arbitrary).
  * \param[in] surface the points (normals are not used)
  * \param[out] normalised the points in the normalised pose, in the order of \a surface
  * \param[out] error one line when false is returned: fewer than 3 points, or all at one place
  * \return true on success
  */
bool
normalisePose (const pcl::PointCloud<pcl::PointNormal> &surface, pcl::PointCloud<pcl::PointXYZ> &normalised,
               std::string &error);

/** \brief Render the six orthographic depth images of a cloud in normalised pose.
  *
  * The view along +x (from the face x = 1 of the cube [-1, 1]³) maps y to the column and z to the
  * row, pixel centre (c + ½) · 2 / S − 1, and a point seen there has the value (1 + x) / 2, 1 on
  * the face and ½ at the centre; the view along −x uses the same pixels and (1 − x) / 2. The y views
  * map (z, x) and the z views map (x, y) likewise. Each point is splatted as a disk of its
  * splat radius into a z-buffer that keeps the nearest value.
  * \param[in] normalised the points, e.g. from normalisePose
  * \param[in] parameters the image size and the splat neighbours
  * \return the six images
  */
DepthImages
renderDepthImages (const pcl::PointCloud<pcl::PointXYZ> &normalised, const DepthImageParameters &parameters);

/** \brief The magnitudes of the low-frequency 2-D DFT coefficients of an image.
  *
  * F (u, v) = (1 / (W H)) Σ_{r, c} I (r, c) e^{−2πi (u c / W + v r / H)}; |F| is unchanged by a
  * cyclic shift of the image, and |F (−u, −v)| = |F (u, v)| for a real image, so only the half of
  * the diamond |u| + |v| ≤ k with v > 0, or v = 0 and u ≥ 0, is kept: k² + k + 1 values, in the
  * order v = 0..k, then u increasing. For an image with values in [0, 1] every value is in
  * [0, 1]. Computed as a direct separable DFT of only those frequencies, O (W H (2k + 1)),
  * faster than a full FFT when k is small.
  * \param[in] image the image
  * \param[in] max_frequency k ≥ 0
  */
Eigen::VectorXf
lowFrequencyMagnitudes (const RowMajorMatrixXf &image, int max_frequency);

/** \brief The depth-image descriptor of a surface: normalisePose, renderDepthImages and the
  * lowFrequencyMagnitudes of each view, one row per view (6 × (k² + k + 1)), compared with
  * l1Distance as Vranić does. Values are clamped to [0, 1] against rounding.
  * \param[in] surface the surfels of one shape
  * \param[in] parameters the settings
  * \param[out] descriptor the 6 rows
  * \param[out] error one line when false is returned
  * \param[out] images if not null, the six rendered images
  * \return true on success
  */
bool
computeDepthImageDescriptor (const pcl::PointCloud<pcl::PointNormal> &surface, const DepthImageParameters &parameters,
                             RowMajorMatrixXf &descriptor, std::string &error, DepthImages *images = nullptr);

/** \brief Write the six images as 8-bit grey PNG files `<prefix>_px.png`, `_nx`, `_py`, `_ny`,
  * `_pz`, `_nz` (white = nearest, black = background), each atomically.
  * \param[in] prefix the path before the suffixes
  * \param[in] images the images
  * \param[out] error one line when false is returned
  * \return true when all six were written
  */
bool
saveDepthImages (const std::string &prefix, const DepthImages &images, std::string &error);
} // namespace isomatch
} // namespace pcl
