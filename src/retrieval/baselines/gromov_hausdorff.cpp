#include <pcl_isomatch/retrieval/baselines/gromov_hausdorff.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace pcl
{
namespace isomatch
{
namespace
{
// Seeds of the upper bound: the first kSeedAnchors points of each space, each with the
// kSeedPartners points of the other space whose distance sets are closest.
constexpr int kSeedAnchors = 2;
constexpr int kSeedPartners = 4;

constexpr float kInfinity = std::numeric_limits<float>::infinity ();

using SortedRows = std::vector<std::vector<float>>;

// D_x for every point x: the distances of row x, sorted.
SortedRows
sortedRows (const RowMajorMatrixXf &m)
{
  SortedRows rows (static_cast<std::size_t> (m.rows ()));
  for (Eigen::Index i = 0; i < m.rows (); ++i)
  {
    rows[static_cast<std::size_t> (i)].assign (m.row (i).data (), m.row (i).data () + m.cols ());
    std::sort (rows[static_cast<std::size_t> (i)].begin (), rows[static_cast<std::size_t> (i)].end ());
  }
  return rows;
}

// max over a of min over b of |a − b|, for sorted non-empty sets, by one merge.
double
directedHausdorff (const std::vector<float> &a, const std::vector<float> &b)
{
  double worst = 0.0;
  std::size_t j = 0;
  for (const float v : a)
  {
    while (j + 1 < b.size () && b[j + 1] <= v)
      ++j;
    double nearest = std::abs (static_cast<double> (v) - b[j]);
    if (j + 1 < b.size ())
      nearest = std::min (nearest, std::abs (static_cast<double> (b[j + 1]) - v));
    worst = std::max (worst, nearest);
  }
  return worst;
}

// The Hausdorff distance between the sets of reals D_x and D_y.
double
setHausdorff (const std::vector<float> &a, const std::vector<float> &b)
{
  return std::max (directedHausdorff (a, b), directedHausdorff (b, a));
}

// The seed pairs (x, y), a set symmetric under swapping the spaces, the closest distance sets
// first: the order only speeds up the search (a good first bound abandons more seeds early).
std::vector<std::pair<int, int>>
seedPairs (const SortedRows &x, const SortedRows &y)
{
  std::vector<std::tuple<double, int, int>> seeds;
  const auto addClosest = [&seeds] (const SortedRows &anchors, const SortedRows &others, bool anchors_in_x) {
    for (int a = 0; a < std::min<int> (kSeedAnchors, static_cast<int> (anchors.size ())); ++a)
    {
      std::vector<std::pair<double, int>> ranked;
      for (std::size_t q = 0; q < others.size (); ++q)
        ranked.emplace_back (setHausdorff (anchors[static_cast<std::size_t> (a)], others[q]), static_cast<int> (q));
      const auto count = std::min<std::size_t> (kSeedPartners, ranked.size ());
      std::partial_sort (ranked.begin (), ranked.begin () + static_cast<std::ptrdiff_t> (count), ranked.end ());
      for (std::size_t i = 0; i < count; ++i)
        seeds.emplace_back (ranked[i].first, anchors_in_x ? a : ranked[i].second, anchors_in_x ? ranked[i].second : a);
    }
  };
  addClosest (x, y, true);
  addClosest (y, x, false);
  std::sort (seeds.begin (), seeds.end ());
  seeds.erase (std::unique (seeds.begin (), seeds.end ()), seeds.end ());
  std::vector<std::pair<int, int>> pairs;
  for (const auto &[h, a, b] : seeds)
    pairs.emplace_back (a, b);
  return pairs;
}

/** Grows a correspondence between X and Y point by point from a seed pair. */
class GreedyCorrespondence
{
public:
  GreedyCorrespondence (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y) : x_ (x), y_ (y) {}

  // The distortion of the correspondence grown from (a, b), or infinity as soon as it reaches
  // \a bound; the pairs are left in pairs ().
  float
  grow (int a, int b, float bound)
  {
    const auto nx = static_cast<int> (x_.rows ()), ny = static_cast<int> (y_.rows ());
    px_.assign (1, a);
    py_.assign (1, b);
    std::vector<char> x_matched (static_cast<std::size_t> (nx), 0), y_matched (static_cast<std::size_t> (ny), 0);
    x_matched[static_cast<std::size_t> (a)] = y_matched[static_cast<std::size_t> (b)] = 1;
    float distortion = std::abs (x_ (a, a) - y_ (b, b));
    if (distortion >= bound)
      return kInfinity;
    // First every point of X, then the points of Y no pair covers yet.
    for (int p = 0; p < nx; ++p)
      if (!x_matched[static_cast<std::size_t> (p)])
      {
        const auto [partner, cost] = bestPartner (x_, px_, y_, py_, p);
        distortion = std::max (distortion, cost);
        if (distortion >= bound)
          return kInfinity;
        px_.push_back (p);
        py_.push_back (partner);
        y_matched[static_cast<std::size_t> (partner)] = 1;
      }
    for (int q = 0; q < ny; ++q)
      if (!y_matched[static_cast<std::size_t> (q)])
      {
        const auto [partner, cost] = bestPartner (y_, py_, x_, px_, q);
        distortion = std::max (distortion, cost);
        if (distortion >= bound)
          return kInfinity;
        px_.push_back (partner);
        py_.push_back (q);
      }
    return distortion;
  }

  PointCorrespondence
  pairs () const
  {
    PointCorrespondence pairs;
    for (std::size_t k = 0; k < px_.size (); ++k)
      pairs.emplace_back (px_[k], py_[k]);
    return pairs;
  }

private:
  // The point of \a to that, paired with \a point of \a from, adds the least distortion against
  // the pairs so far (ties: the lowest index), and that distortion. Reads rows of \a to for its
  // columns, the matrices being symmetric, so the inner loop runs over contiguous memory.
  std::pair<int, float>
  bestPartner (const RowMajorMatrixXf &from, const std::vector<int> &from_pairs, const RowMajorMatrixXf &to,
               const std::vector<int> &to_pairs, int point)
  {
    const auto n = static_cast<std::size_t> (to.rows ());
    const float self = from (point, point);
    cost_.resize (n);
    for (std::size_t q = 0; q < n; ++q)
      cost_[q] = std::abs (self - to (static_cast<Eigen::Index> (q), static_cast<Eigen::Index> (q)));
    float *cost = cost_.data ();
    for (std::size_t k = 0; k < from_pairs.size (); ++k)
    {
      const float d = from (point, from_pairs[k]);
      const float *row = to.row (to_pairs[k]).data ();
      for (std::size_t q = 0; q < n; ++q)
      {
        const float difference = std::abs (d - row[q]);
        cost[q] = cost[q] < difference ? difference : cost[q];
      }
    }
    const auto best = std::min_element (cost_.begin (), cost_.end ()); // the first of equal minima
    return {static_cast<int> (best - cost_.begin ()), *best};
  }

  const RowMajorMatrixXf &x_, &y_;
  std::vector<int> px_, py_;
  std::vector<float> cost_;
};
} // namespace

double
correspondenceDistortion (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
                          const PointCorrespondence &correspondence)
{
  double distortion = 0.0;
  for (const auto &[a, b] : correspondence)
    for (const auto &[c, d] : correspondence)
      distortion = std::max (distortion, std::abs (static_cast<double> (x (a, c)) - static_cast<double> (y (b, d))));
  return distortion;
}

bool
isCorrespondence (const PointCorrespondence &correspondence, int x_points, int y_points)
{
  std::vector<char> x_covered (static_cast<std::size_t> (std::max (x_points, 0)), 0),
      y_covered (static_cast<std::size_t> (std::max (y_points, 0)), 0);
  for (const auto &[a, b] : correspondence)
  {
    if (a < 0 || a >= x_points || b < 0 || b >= y_points)
      return false;
    x_covered[static_cast<std::size_t> (a)] = y_covered[static_cast<std::size_t> (b)] = 1;
  }
  const auto all = [] (const std::vector<char> &v) {
    return std::all_of (v.begin (), v.end (), [] (char c) { return c != 0; });
  };
  return all (x_covered) && all (y_covered);
}

double
gromovHausdorffLowerBound (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y)
{
  if (x.rows () == 0 || y.rows () == 0)
    return 0.0;
  const SortedRows sx = sortedRows (x), sy = sortedRows (y);
  std::vector<double> best_for_x (sx.size (), std::numeric_limits<double>::infinity ()),
      best_for_y (sy.size (), std::numeric_limits<double>::infinity ());
  for (std::size_t i = 0; i < sx.size (); ++i)
    for (std::size_t j = 0; j < sy.size (); ++j)
    {
      const double h = setHausdorff (sx[i], sy[j]);
      best_for_x[i] = std::min (best_for_x[i], h);
      best_for_y[j] = std::min (best_for_y[j], h);
    }
  return 0.5 * std::max (*std::max_element (best_for_x.begin (), best_for_x.end ()),
                         *std::max_element (best_for_y.begin (), best_for_y.end ()));
}

double
gromovHausdorffUpperBound (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, PointCorrespondence *correspondence)
{
  if (correspondence)
    correspondence->clear ();
  if (x.rows () == 0 || y.rows () == 0)
    return std::numeric_limits<double>::infinity ();
  GreedyCorrespondence x_to_y (x, y), y_to_x (y, x);
  float best = kInfinity;
  for (const auto &[a, b] : seedPairs (sortedRows (x), sortedRows (y)))
  {
    float distortion = x_to_y.grow (a, b, best);
    if (distortion < best)
    {
      best = distortion;
      if (correspondence)
        *correspondence = x_to_y.pairs ();
    }
    distortion = y_to_x.grow (b, a, best);
    if (distortion < best)
    {
      best = distortion;
      if (correspondence)
      {
        correspondence->clear ();
        for (const auto &[q, p] : y_to_x.pairs ())
          correspondence->emplace_back (p, q);
      }
    }
  }
  return 0.5 * static_cast<double> (best);
}
} // namespace isomatch
} // namespace pcl
