#include <pcl_isomatch/spectral_descriptors.h>

#include <cmath>

namespace pcl
{
namespace isomatch
{
namespace
{
// Energies of the WKS are this many of their spacings wide (Aubry et al.).
constexpr double kWaveKernelWidthInSpacings = 7.0;

// λ and the multiplier of φ² under \a scale.
double
eigenvalueFactor (const LaplacianEigenpairs &eigenpairs, SpectralScale scale)
{
  return scale == SpectralScale::UNIT_AREA ? eigenpairs.area : 1.0;
}

// φₖ(x)² at the rows, one row per entry, one column per pair, in the units of \a scale.
Eigen::MatrixXd
squaredFunctions (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows, SpectralScale scale)
{
  Eigen::MatrixXd squares (static_cast<Eigen::Index> (rows.size ()), eigenpairs.vectors.cols ());
  for (std::size_t r = 0; r < rows.size (); ++r)
    squares.row (static_cast<Eigen::Index> (r)) = eigenpairs.vectors.row (rows[r]).array ().square ();
  return squares * eigenvalueFactor (eigenpairs, scale);
}
} // namespace

Eigen::VectorXd
shapeDNA (const LaplacianEigenpairs &eigenpairs, int count, bool scale_invariant)
{
  if (count < 1 || eigenpairs.values.size () < count + 1)
    return {};
  Eigen::VectorXd values = eigenpairs.values.segment (1, count);
  return scale_invariant ? Eigen::VectorXd (values * eigenpairs.area) : values;
}

double
shapeDNADistance (const Eigen::VectorXd &a, const Eigen::VectorXd &b)
{
  const Eigen::ArrayXd index = Eigen::ArrayXd::LinSpaced (a.size (), 1.0, static_cast<double> (a.size ()));
  return ((a - b).array () / index).matrix ().norm ();
}

Eigen::MatrixXd
heatKernelSignature (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows, const Eigen::VectorXd &times,
                     SpectralScale scale)
{
  const Eigen::ArrayXd values = eigenpairs.values.array ().max (0.0) * eigenvalueFactor (eigenpairs, scale);
  Eigen::MatrixXd decay (values.size (), times.size ());
  for (Eigen::Index t = 0; t < times.size (); ++t)
    decay.col (t) = (-values * times (t)).exp ().matrix ();
  return squaredFunctions (eigenpairs, rows, scale) * decay;
}

Eigen::VectorXd
heatKernelTimes (const LaplacianEigenpairs &eigenpairs, int count, SpectralScale scale)
{
  const double factor = eigenvalueFactor (eigenpairs, scale);
  const double first = 4.0 * std::log (10.0) / (eigenpairs.values (eigenpairs.values.size () - 1) * factor);
  const double last = 4.0 * std::log (10.0) / (eigenpairs.values (1) * factor);
  return Eigen::VectorXd::LinSpaced (count, std::log (first), std::log (last)).array ().exp ();
}

Eigen::MatrixXd
waveKernelSignature (const LaplacianEigenpairs &eigenpairs, const std::vector<int> &rows, int count,
                     SpectralScale scale)
{
  const Eigen::Index pairs = eigenpairs.values.size () - 1;
  const Eigen::ArrayXd log_values =
      (eigenpairs.values.tail (pairs).array ().max (1e-300) * eigenvalueFactor (eigenpairs, scale)).log ();
  const double range = log_values (pairs - 1) - log_values (0);
  const double spacing = range / (count - 1 + 4.0 * kWaveKernelWidthInSpacings);
  const double sigma = kWaveKernelWidthInSpacings * spacing;
  Eigen::MatrixXd filters (pairs, count);
  for (int e = 0; e < count; ++e)
  {
    const double energy = log_values (0) + 2.0 * sigma + e * spacing;
    filters.col (e) = (-(energy - log_values).square () / (2.0 * sigma * sigma)).exp ().matrix ();
    filters.col (e) /= filters.col (e).sum ();
  }
  return squaredFunctions (eigenpairs, rows, scale).rightCols (pairs) * filters;
}
} // namespace isomatch
} // namespace pcl
