#include <pcl_isomatch/retrieval/baselines/global_histograms.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl
{
namespace isomatch
{
namespace
{
// A normalised histogram of \a values over [0, maximum]; the maximum falls in the last bin.
RowMajorMatrixXf
histogramOf (const std::vector<double> &values, double maximum, int bins)
{
  RowMajorMatrixXf histogram = RowMajorMatrixXf::Zero (1, bins);
  if (values.empty ())
    return histogram;
  const double scale = maximum > 0 ? bins / maximum : 0.0;
  for (double v : values)
  {
    const int bin = std::min (bins - 1, static_cast<int> (v * scale));
    histogram (0, bin) += 1.f;
  }
  histogram /= static_cast<float> (values.size ());
  return histogram;
}

double
maximumOf (const std::vector<double> &values)
{
  return values.empty () ? 0.0 : *std::max_element (values.begin (), values.end ());
}
} // namespace

RowMajorMatrixXf
computeD2Histogram (const pcl::PointCloud<pcl::PointNormal> &surface, int points, int bins, unsigned seed)
{
  // Points are drawn with replacement by index; the surfels are already uniform per unit area.
  std::mt19937 generator (seed);
  const std::size_t available = surface.size ();
  std::vector<Eigen::Vector3d> chosen;
  for (int i = 0; i < points && available > 0; ++i)
    chosen.push_back (surface[generator () % available].getVector3fMap ().cast<double> ());
  std::vector<double> distances;
  distances.reserve (chosen.size () * (chosen.size () - (chosen.empty () ? 0 : 1)) / 2);
  for (std::size_t i = 0; i < chosen.size (); ++i)
    for (std::size_t j = i + 1; j < chosen.size (); ++j)
      distances.push_back ((chosen[i] - chosen[j]).norm ());
  return histogramOf (distances, maximumOf (distances), bins);
}

RowMajorMatrixXf
computeG2Histogram (const Eigen::MatrixXf &gdm, int bins)
{
  std::vector<double> distances;
  for (Eigen::Index i = 0; i < gdm.rows (); ++i)
    for (Eigen::Index j = i + 1; j < gdm.cols (); ++j)
      distances.push_back (gdm (i, j));
  return histogramOf (distances, maximumOf (distances), bins);
}

RowMajorMatrixXf
computeMu2Histogram (const Eigen::MatrixXf &gdm, int bins)
{
  std::vector<double> mu2 (static_cast<std::size_t> (gdm.rows ()));
  for (Eigen::Index i = 0; i < gdm.rows (); ++i)
    mu2[static_cast<std::size_t> (i)] = gdm.row (i).cast<double> ().squaredNorm ();
  return histogramOf (mu2, maximumOf (mu2), bins);
}

double
l1Distance (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b)
{
  return (a - b).cwiseAbs ().cast<double> ().sum ();
}

double
jensenShannonDivergence (const RowMajorMatrixXf &a, const RowMajorMatrixXf &b)
{
  double divergence = 0.0;
  for (Eigen::Index k = 0; k < a.size (); ++k)
  {
    const double p = a (k), q = b (k), m = 0.5 * (p + q);
    if (p > 0)
      divergence += 0.5 * p * std::log (p / m);
    if (q > 0)
      divergence += 0.5 * q * std::log (q / m);
  }
  return divergence;
}
} // namespace isomatch
} // namespace pcl
