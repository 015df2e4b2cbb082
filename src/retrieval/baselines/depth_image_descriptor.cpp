#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/retrieval/baselines/depth_image_descriptor.h>

#include <pcl/io/png_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <limits>

namespace pcl
{
namespace isomatch
{
namespace
{
// Each surfel's splat radius in the normalised pose: the distance to its k-th nearest neighbour,
// but at least half a pixel diagonal, so a splat always covers the pixel centre nearest to it.
std::vector<float>
splatRadii (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr &cloud, const DepthImageParameters &parameters)
{
  const float smallest = std::sqrt (2.f) / static_cast<float> (parameters.image_size);
  std::vector<float> radii (cloud->size (), smallest);
  if (cloud->size () < 2)
    return radii;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  const int k =
      std::min<int> (parameters.splat_neighbours + 1, static_cast<int> (cloud->size ())); // +1: the point itself
  pcl::Indices neighbours;
  std::vector<float> squared_distances;
  for (std::size_t i = 0; i < cloud->size (); ++i)
    if (tree.nearestKSearch ((*cloud)[i], k, neighbours, squared_distances) > 0)
      radii[i] = std::max (smallest, std::sqrt (squared_distances.back ()));
  return radii;
}
} // namespace

bool
normalisePose (const pcl::PointCloud<pcl::PointNormal> &surface, pcl::PointCloud<pcl::PointXYZ> &normalised,
               std::string &error)
{
  if (surface.size () < 3)
  {
    error = "the depth images need at least 3 points, the surface has " + std::to_string (surface.size ());
    return false;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  for (const auto &p : surface)
    centroid += p.getVector3fMap ().cast<double> ();
  centroid /= static_cast<double> (surface.size ());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (const auto &p : surface)
  {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - centroid;
    covariance += d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (covariance);
  // Eigen sorts the eigenvalues increasingly; the largest variance becomes x.
  Eigen::Matrix3d axes;
  for (int a = 0; a < 3; ++a)
    axes.row (a) = solver.eigenvectors ().col (2 - a).transpose ();

  std::vector<Eigen::Vector3d> coordinates;
  coordinates.reserve (surface.size ());
  Eigen::Vector3d heavier_side = Eigen::Vector3d::Zero ();
  for (const auto &p : surface)
  {
    coordinates.push_back (axes * (p.getVector3fMap ().cast<double> () - centroid));
    heavier_side += coordinates.back ().cwiseAbs2 ().cwiseProduct (coordinates.back ().cwiseSign ());
  }
  Eigen::Vector3d signs;
  for (int a = 0; a < 3; ++a)
    signs[a] = heavier_side[a] < 0.0 ? -1.0 : 1.0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ()), high = -low;
  for (Eigen::Vector3d &c : coordinates)
  {
    c = c.cwiseProduct (signs);
    low = low.cwiseMin (c);
    high = high.cwiseMax (c);
  }
  const Eigen::Vector3d centre = 0.5 * (low + high);
  const double half_side = 0.5 * (high - low).maxCoeff ();
  if (!(half_side > 0.0) || !std::isfinite (half_side))
  {
    error = "all points of the surface are at one place (or not finite); the depth images need an extended surface";
    return false;
  }
  normalised.clear ();
  for (const Eigen::Vector3d &c : coordinates)
  {
    const Eigen::Vector3f q = ((c - centre) / half_side).cast<float> ();
    normalised.push_back (pcl::PointXYZ (q.x (), q.y (), q.z ()));
  }
  return true;
}

DepthImages
renderDepthImages (const pcl::PointCloud<pcl::PointXYZ> &normalised, const DepthImageParameters &parameters)
{
  const int size = parameters.image_size;
  DepthImages images;
  for (RowMajorMatrixXf &image : images)
    image = RowMajorMatrixXf::Zero (size, size);
  const pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud (new pcl::PointCloud<pcl::PointXYZ> (normalised));
  const std::vector<float> radii = splatRadii (cloud, parameters);
  const float pixels_per_unit = 0.5f * static_cast<float> (size);
  const auto centre = [pixels_per_unit] (int pixel) {
    return (static_cast<float> (pixel) + 0.5f) / pixels_per_unit - 1.f;
  };
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    const Eigen::Vector3f p = (*cloud)[i].getVector3fMap ();
    const float r = radii[i];
    for (int axis = 0; axis < 3; ++axis)
    {
      // Columns follow the next axis, rows the one after, for both views along this axis.
      const float s = p[(axis + 1) % 3], t = p[(axis + 2) % 3];
      const float near_plus = 0.5f * (1.f + p[axis]), near_minus = 0.5f * (1.f - p[axis]);
      RowMajorMatrixXf &plus = images[static_cast<std::size_t> (2 * axis)];
      RowMajorMatrixXf &minus = images[static_cast<std::size_t> (2 * axis + 1)];
      const int c0 = std::max (0, static_cast<int> (std::ceil ((s - r + 1.f) * pixels_per_unit - 0.5f)));
      const int c1 = std::min (size - 1, static_cast<int> (std::floor ((s + r + 1.f) * pixels_per_unit - 0.5f)));
      const int r0 = std::max (0, static_cast<int> (std::ceil ((t - r + 1.f) * pixels_per_unit - 0.5f)));
      const int r1 = std::min (size - 1, static_cast<int> (std::floor ((t + r + 1.f) * pixels_per_unit - 0.5f)));
      for (int row = r0; row <= r1; ++row)
        for (int column = c0; column <= c1; ++column)
        {
          const float ds = centre (column) - s, dt = centre (row) - t;
          if (ds * ds + dt * dt > r * r)
            continue;
          plus (row, column) = std::max (plus (row, column), near_plus);
          minus (row, column) = std::max (minus (row, column), near_minus);
        }
    }
  }
  return images;
}

Eigen::VectorXf
lowFrequencyMagnitudes (const RowMajorMatrixXf &image, int max_frequency)
{
  const int k = std::max (0, max_frequency);
  const auto height = static_cast<int> (image.rows ()), width = static_cast<int> (image.cols ());
  Eigen::VectorXf magnitudes (k * k + k + 1);
  if (height == 0 || width == 0)
    return magnitudes.setZero ();
  const auto roots = [] (int n) {
    std::vector<std::complex<double>> w (static_cast<std::size_t> (n));
    for (int m = 0; m < n; ++m)
      w[static_cast<std::size_t> (m)] = std::polar (1.0, -2.0 * M_PI * m / n);
    return w;
  };
  const auto w_columns = roots (width), w_rows = roots (height);
  // rows_dft (r, u + k) = Σ_c I (r, c) e^{−2πi u c / W}, for u = −k..k.
  std::vector<std::complex<double>> rows_dft (static_cast<std::size_t> (height) * (2 * k + 1));
  for (int r = 0; r < height; ++r)
    for (int u = -k; u <= k; ++u)
    {
      const int step = ((u % width) + width) % width;
      std::complex<double> sum = 0.0;
      for (int c = 0, phase = 0; c < width; ++c, phase = (phase + step) % width)
        sum += static_cast<double> (image (r, c)) * w_columns[static_cast<std::size_t> (phase)];
      rows_dft[static_cast<std::size_t> (r) * (2 * k + 1) + (u + k)] = sum;
    }
  Eigen::Index next = 0;
  const double scale = 1.0 / (static_cast<double> (width) * height);
  for (int v = 0; v <= k; ++v)
    for (int u = (v == 0 ? 0 : v - k); u <= k - v; ++u)
    {
      const int step = v % height;
      std::complex<double> sum = 0.0;
      for (int r = 0, phase = 0; r < height; ++r, phase = (phase + step) % height)
        sum +=
            rows_dft[static_cast<std::size_t> (r) * (2 * k + 1) + (u + k)] * w_rows[static_cast<std::size_t> (phase)];
      magnitudes (next++) = static_cast<float> (std::abs (sum) * scale);
    }
  return magnitudes;
}

bool
computeDepthImageDescriptor (const pcl::PointCloud<pcl::PointNormal> &surface, const DepthImageParameters &parameters,
                             RowMajorMatrixXf &descriptor, std::string &error, DepthImages *images)
{
  if (parameters.max_frequency < 0 || parameters.image_size < 2 * parameters.max_frequency + 1 ||
      parameters.splat_neighbours < 1)
  {
    error = "depth images need a frequency k ≥ 0, an image side of at least 2k + 1 pixels and at least 1 splat "
            "neighbour; got k = " +
            std::to_string (parameters.max_frequency) + ", side " + std::to_string (parameters.image_size) + ", " +
            std::to_string (parameters.splat_neighbours) + " neighbours";
    return false;
  }
  pcl::PointCloud<pcl::PointXYZ> normalised;
  if (!normalisePose (surface, normalised, error))
    return false;
  const DepthImages views = renderDepthImages (normalised, parameters);
  const int k = parameters.max_frequency;
  descriptor.resize (static_cast<Eigen::Index> (views.size ()), k * k + k + 1);
  for (std::size_t v = 0; v < views.size (); ++v)
    descriptor.row (static_cast<Eigen::Index> (v)) =
        lowFrequencyMagnitudes (views[v], k).cwiseMin (1.f).cwiseMax (0.f).transpose ();
  if (images)
    *images = views;
  return true;
}

bool
saveDepthImages (const std::string &prefix, const DepthImages &images, std::string &error)
{
  const char *const suffixes[] = {"_px.png", "_nx.png", "_py.png", "_ny.png", "_pz.png", "_nz.png"};
  for (std::size_t v = 0; v < images.size (); ++v)
  {
    const RowMajorMatrixXf &image = images[v];
    std::vector<unsigned char> grey (static_cast<std::size_t> (image.size ()));
    for (Eigen::Index i = 0; i < image.size (); ++i)
      grey[static_cast<std::size_t> (i)] =
          static_cast<unsigned char> (255.f * std::clamp (image.data ()[i], 0.f, 1.f) + 0.5f);
    const bool written = writeFileAtomically (
        prefix + suffixes[v],
        [&] (const std::string &temporary) {
          // pcl::io::saveCharPNGFile reports nothing, so success is a non-empty file.
          pcl::io::saveCharPNGFile (temporary, grey.data (), static_cast<int> (image.cols ()),
                                    static_cast<int> (image.rows ()), 1);
          std::error_code ec;
          return std::filesystem::file_size (temporary, ec) > 0 && !ec;
        },
        error);
    if (!written)
      return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
