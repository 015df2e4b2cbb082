#include <pcl_isomatch/gdm_histograms.h>

#include <Eigen/Eigenvalues>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace
{
/** The bin of a distance: bins of width 1 / scale from 0, the last one open above. */
inline int
binOf (float distance, float scale, int bins)
{
  // Compared in float first: a huge ratio would overflow the int conversion.
  const float position = distance * scale;
  return position >= static_cast<float> (bins) ? bins - 1 : static_cast<int> (position);
}
/** Sets \a error to "<method>: <message>" and returns false. */
bool
refuse (const char *method, const std::string &message, std::string &error)
{
  error = std::string (method) + ": " + message;
  return false;
}

std::string
sizeText (Eigen::Index rows, Eigen::Index cols)
{
  return std::to_string (rows) + "×" + std::to_string (cols);
}

std::string
numberText (float value)
{
  char text[32];
  std::snprintf (text, sizeof (text), "%g", value);
  return text;
}
} // namespace

Eigen::MatrixXf
normaliseGDM (const Eigen::MatrixXf &gdm)
{
  // Summed in double: an N×N float sum loses digits for the paper's N = 256 and beyond.
  const double sum = gdm.cast<double> ().sum ();
  if (sum == 0.0)
    return gdm;
  return gdm / static_cast<float> (sum);
}

bool
computeGDMHistograms (const Eigen::MatrixXf &normalised_gdm, int bins, RowMajorMatrixXf &histograms, std::string &error)
{
  const bool valid = normalised_gdm.size () > 0 && normalised_gdm.allFinite ();
  // All-zero distances (coincident points) put every entry in the first bin.
  const float max_value = valid ? normalised_gdm.maxCoeff () : 0.f;
  return computeGDMHistograms (normalised_gdm, bins, max_value > 0.f ? max_value : 1.f, histograms, error);
}

bool
computeGDMHistograms (const Eigen::MatrixXf &gdm, int bins, float range, RowMajorMatrixXf &histograms,
                      std::string &error)
{
  const char *const method = "computeGDMHistograms";
  const Eigen::Index n = gdm.rows ();
  if (bins < 1 || n < 2 || gdm.cols () != n)
    return refuse (method,
                   "need a square matrix of at least 2×2 and at least 1 bin, got " + sizeText (n, gdm.cols ()) +
                       " and " + std::to_string (bins) + " bins",
                   error);
  if (!gdm.allFinite () || (gdm.array () < 0.f).any ())
    return refuse (method, "the GDM holds negative, NaN or infinite distances", error);
  if (!(range > 0.f) || !std::isfinite (range))
    return refuse (method, "the range of the bins must be positive and finite, got " + numberText (range), error);
  const float scale = static_cast<float> (bins) / range;
  // Integer counts, divided once: every bin is its exact fraction, correctly rounded.
  const float entries = static_cast<float> (n - 1);
  RowMajorMatrixXf signature (n, bins);
  std::vector<int> counts (bins);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    std::fill (counts.begin (), counts.end (), 0);
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i)
        ++counts[binOf (gdm (i, j), scale, bins)];
    for (int b = 0; b < bins; ++b)
      signature (i, b) = static_cast<float> (counts[b]) / entries;
  }
  histograms = std::move (signature);
  return true;
}

namespace
{
/** The bins of one histogram of a row: \a bins of width 1 / scale from 0, the last one open
  * above; the entries at or beyond \a limit are left out. */
struct RowBins
{
  int bins;
  float scale;
  float limit;
};

/** Counts one row's entries into the bins of \a first, then those of \a second (none when its
  * limit is −inf), in one pass. Returns false if the row holds a negative or NaN distance. */
bool
countRow (const float *row, Eigen::Index vertices, const RowBins &first, const RowBins &second,
          std::vector<std::uint32_t> &counts)
{
  counts.assign (static_cast<std::size_t> (first.bins + second.bins), 0);
  std::uint32_t *const first_counts = counts.data (), *const second_counts = counts.data () + first.bins;
  for (Eigen::Index v = 0; v < vertices; ++v)
  {
    const float d = row[v];
    if (!(d >= 0.f))
      return false;
    if (d < first.limit)
      ++first_counts[binOf (d, first.scale, first.bins)];
    if (d < second.limit)
      ++second_counts[binOf (d, second.scale, second.bins)];
  }
  return true;
}

/** The histograms of \a first and \a second side by side, each row of each summing to 1; false
  * with \a error naming \a method and the row that cannot be counted. */
bool
countRows (const char *method, const RowMajorMatrixXf &surface_distances, const RowBins &first, const RowBins &second,
           unsigned int threads, RowMajorMatrixXf &histograms, std::string &error)
{
  const Eigen::Index n = surface_distances.rows ();
  RowMajorMatrixXf signature (n, first.bins + second.bins);
  // 0: fine, 1: a negative or NaN distance, 2: nothing to count; rows are independent, so the
  // thread count does not change the result.
  std::vector<int> row_state (static_cast<std::size_t> (n), 0);
#pragma omp parallel num_threads(threads > 0 ? static_cast <int> (threads) : omp_get_num_procs())
  {
    std::vector<std::uint32_t> counts;
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (!countRow (surface_distances.row (i).data (), surface_distances.cols (), first, second, counts))
      {
        row_state[i] = 1;
        continue;
      }
      int offset = 0;
      for (const RowBins *part : {&first, &second})
      {
        std::uint64_t entries = 0;
        for (int b = offset; b < offset + part->bins; ++b)
          entries += counts[b];
        if (part->bins > 0 && entries == 0)
          row_state[i] = 2;
        else
          for (int b = offset; b < offset + part->bins; ++b)
            signature (i, b) = static_cast<float> (static_cast<double> (counts[b]) / static_cast<double> (entries));
        offset += part->bins;
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (row_state[i] != 0)
      return refuse (method,
                     "row " + std::to_string (i) +
                         (row_state[i] == 1 ? " holds a negative or NaN distance" : " has no distance to count"),
                     error);
  histograms = std::move (signature);
  return true;
}

/** Whether \a range can end bins; false with \a error naming \a method if not. */
bool
checkRange (const char *method, float range, std::string &error)
{
  if (range > 0.f && std::isfinite (range))
    return true;
  return refuse (method, "the range of the bins must be positive and finite, got " + numberText (range), error);
}

constexpr RowBins kNoBins = {0, 0.f, -std::numeric_limits<float>::infinity ()};
} // namespace

bool
computeSurfaceDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range, bool local,
                                  unsigned int threads, RowMajorMatrixXf &histograms, std::string &error)
{
  const char *const method = "computeSurfaceDistanceHistograms";
  const Eigen::Index n = surface_distances.rows ();
  if (bins < 1 || n < 1 || surface_distances.cols () < 1)
    return refuse (method,
                   "need at least one row, one column and one bin, got " + sizeText (n, surface_distances.cols ()) +
                       " and " + std::to_string (bins) + " bins",
                   error);
  if (!checkRange (method, range, error))
    return false;
  // Entries below the limit are counted: every finite one, or those below the range when local.
  const float limit = local ? range : std::numeric_limits<float>::infinity ();
  return countRows (method, surface_distances, {bins, static_cast<float> (bins) / range, limit}, kNoBins, threads,
                    histograms, error);
}

bool
computeSurfaceAndLocalDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range,
                                          int local_bins, float local_range, unsigned int threads,
                                          RowMajorMatrixXf &histograms, std::string &error)
{
  const char *const method = "computeSurfaceAndLocalDistanceHistograms";
  const Eigen::Index n = surface_distances.rows ();
  if (bins < 1 || local_bins < 1 || n < 1 || surface_distances.cols () < 1)
    return refuse (method,
                   "need at least one row, one column and one bin of each kind, got " +
                       sizeText (n, surface_distances.cols ()) + ", " + std::to_string (bins) + " and " +
                       std::to_string (local_bins) + " bins",
                   error);
  if (!checkRange (method, range, error) || !checkRange (method, local_range, error))
    return false;
  return countRows (
      method, surface_distances, {bins, static_cast<float> (bins) / range, std::numeric_limits<float>::infinity ()},
      {local_bins, static_cast<float> (local_bins) / local_range, local_range}, threads, histograms, error);
}

bool
computeCentralityDistanceHistograms (const RowMajorMatrixXf &surface_distances, int bins, float range, int classes,
                                     RowMajorMatrixXf &histograms, std::string &error)
{
  const char *const method = "computeCentralityDistanceHistograms";
  const Eigen::Index n = surface_distances.rows (), vertices = surface_distances.cols ();
  if (bins < 1 || classes < 1 || n < 1 || vertices < 1)
    return refuse (method,
                   "need at least one row, one column, one bin and one class, got " + sizeText (n, vertices) + ", " +
                       std::to_string (bins) + " bins and " + std::to_string (classes) + " classes",
                   error);
  if (!checkRange (method, range, error))
    return false;
  if ((surface_distances.array () < 0.f).any () || surface_distances.hasNaN ())
    return refuse (method, "the distances hold negative or NaN values", error);
  // A column is finite for every row or for none: the rows come from one connected component.
  std::vector<double> centrality (static_cast<std::size_t> (vertices), 0.0);
  std::vector<double> finite_centralities;
  for (Eigen::Index v = 0; v < vertices; ++v)
  {
    const auto column = surface_distances.col (v);
    if (!column.allFinite ())
    {
      centrality[static_cast<std::size_t> (v)] = std::numeric_limits<double>::infinity ();
      continue;
    }
    centrality[static_cast<std::size_t> (v)] = column.cast<double> ().mean ();
    finite_centralities.push_back (centrality[static_cast<std::size_t> (v)]);
  }
  if (finite_centralities.empty ())
    return refuse (method, "no point is reached from every reference point", error);
  // The C − 1 cuts between the classes: the centralities of ranks m·c / C.
  std::sort (finite_centralities.begin (), finite_centralities.end ());
  std::vector<double> cuts;
  for (int c = 1; c < classes; ++c)
    cuts.push_back (finite_centralities[finite_centralities.size () * static_cast<std::size_t> (c) /
                                        static_cast<std::size_t> (classes)]);
  std::vector<int> class_of (static_cast<std::size_t> (vertices), -1);
  for (Eigen::Index v = 0; v < vertices; ++v)
    if (std::isfinite (centrality[static_cast<std::size_t> (v)]))
      class_of[static_cast<std::size_t> (v)] = static_cast<int> (
          std::upper_bound (cuts.begin (), cuts.end (), centrality[static_cast<std::size_t> (v)]) - cuts.begin ());

  const float scale = static_cast<float> (bins) / range;
  const double entries = static_cast<double> (finite_centralities.size ());
  RowMajorMatrixXf signature (n, bins * classes);
  std::vector<long> counts (static_cast<std::size_t> (bins * classes));
  for (Eigen::Index i = 0; i < n; ++i)
  {
    std::fill (counts.begin (), counts.end (), 0);
    for (Eigen::Index v = 0; v < vertices; ++v)
    {
      const int c = class_of[static_cast<std::size_t> (v)];
      if (c >= 0)
        ++counts[static_cast<std::size_t> (binOf (surface_distances (i, v), scale, bins) * classes + c)];
    }
    for (std::size_t b = 0; b < counts.size (); ++b)
      signature (i, static_cast<Eigen::Index> (b)) = static_cast<float> (static_cast<double> (counts[b]) / entries);
  }
  histograms = std::move (signature);
  return true;
}

bool
normalisedGDMSpectrum (const Eigen::MatrixXf &gdm, int values, Eigen::RowVectorXf &spectrum, std::string &error)
{
  const Eigen::Index n = gdm.rows ();
  if (n < 1 || gdm.cols () != n || values < 1 || values > n || !gdm.allFinite ())
    return refuse ("normalisedGDMSpectrum",
                   "need a finite square matrix and 1 to N values, got " + sizeText (n, gdm.cols ()) + " and " +
                       std::to_string (values) + " values",
                   error);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver (gdm.cast<double> (), Eigen::EigenvaluesOnly);
  Eigen::VectorXd magnitudes = solver.eigenvalues ().cwiseAbs ();
  std::sort (magnitudes.data (), magnitudes.data () + n, std::greater<double> ());
  const double total = magnitudes.sum ();
  spectrum = Eigen::RowVectorXf::Zero (values);
  if (total > 0.0)
    for (int k = 0; k < values; ++k)
      spectrum[k] = static_cast<float> (magnitudes[k] / total);
  return true;
}

float
meanOffDiagonal (const Eigen::MatrixXf &gdm)
{
  const Eigen::Index n = gdm.rows ();
  if (n < 2 || gdm.cols () != n)
    return 0.f;
  const double off_diagonal = gdm.cast<double> ().sum () - gdm.diagonal ().cast<double> ().sum ();
  return static_cast<float> (off_diagonal / static_cast<double> (n * (n - 1)));
}
} // namespace isomatch
} // namespace pcl
