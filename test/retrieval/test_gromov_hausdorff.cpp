#include <pcl_isomatch/retrieval/baselines/gromov_hausdorff.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>

#include "sampled_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using pcl::isomatch::PointCorrespondence;
using pcl::isomatch::RowMajorMatrixXf;

namespace
{
// The Euclidean distances of n random points of the unit cube of R^dimensions: a metric space.
RowMajorMatrixXf
randomSpace (int n, int dimensions, std::mt19937 &generator)
{
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < n; ++i)
  {
    Eigen::VectorXd p (dimensions);
    for (int d = 0; d < dimensions; ++d)
      p (d) = sampled_surfaces::uniform (generator);
    points.push_back (p);
  }
  RowMajorMatrixXf m (n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m (i, j) = static_cast<float> ((points[i] - points[j]).norm ());
  return m;
}

// Y (π (i), π (j)) = X (i, j): the same space with its points renumbered.
RowMajorMatrixXf
permuted (const RowMajorMatrixXf &x, const std::vector<int> &pi)
{
  RowMajorMatrixXf y (x.rows (), x.cols ());
  for (int i = 0; i < x.rows (); ++i)
    for (int j = 0; j < x.cols (); ++j)
      y (pi[i], pi[j]) = x (i, j);
  return y;
}

// The distortion of a relation, written independently of the library.
double
bruteDistortion (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, const PointCorrespondence &r)
{
  double worst = 0;
  for (std::size_t a = 0; a < r.size (); ++a)
    for (std::size_t b = 0; b < r.size (); ++b)
      worst = std::max (worst, std::fabs (static_cast<double> (x (r[a].first, r[b].first)) -
                                          static_cast<double> (y (r[a].second, r[b].second))));
  return worst;
}

// d_GH by brute force: every correspondence contains the graphs of a map f: X → Y and of a map
// g: Y → X, and distortion grows with the relation, so d_GH = ½ min over (f, g) of the distortion
// of graph f ∪ graph g⁻¹ (Kalton & Ostrovskii).
double
bruteForceGromovHausdorff (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y)
{
  const int nx = static_cast<int> (x.rows ()), ny = static_cast<int> (y.rows ());
  const auto power = [] (int base, int exponent) {
    int p = 1;
    while (exponent-- > 0)
      p *= base;
    return p;
  };
  double best = std::numeric_limits<double>::infinity ();
  for (int f = 0; f < power (ny, nx); ++f)
    for (int g = 0; g < power (nx, ny); ++g)
    {
      PointCorrespondence r;
      for (int i = 0, code = f; i < nx; ++i, code /= ny)
        r.emplace_back (i, code % ny);
      for (int j = 0, code = g; j < ny; ++j, code /= nx)
        r.emplace_back (code % nx, j);
      best = std::min (best, bruteDistortion (x, y, r));
    }
  return 0.5 * best;
}

// ½ min over all bijections π of max |X (i, j) − Y (π i, π j)|, an upper bound of d_GH.
double
brutePermutationDistance (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y)
{
  std::vector<int> pi (static_cast<std::size_t> (x.rows ()));
  std::iota (pi.begin (), pi.end (), 0);
  double best = std::numeric_limits<double>::infinity ();
  do
  {
    PointCorrespondence r;
    for (std::size_t i = 0; i < pi.size (); ++i)
      r.emplace_back (static_cast<int> (i), pi[i]);
    best = std::min (best, bruteDistortion (x, y, r));
  } while (std::next_permutation (pi.begin (), pi.end ()));
  return 0.5 * best;
}

std::vector<int>
randomPermutation (int n, std::mt19937 &generator)
{
  std::vector<int> pi (static_cast<std::size_t> (n));
  std::iota (pi.begin (), pi.end (), 0);
  for (int i = n - 1; i > 0; --i)
    std::swap (pi[i], pi[generator () % static_cast<unsigned> (i + 1)]);
  return pi;
}
} // namespace

TEST (GromovHausdorff, TwoPointSpacesHaveTheClosedForm)
{
  // d_GH ({0, a}, {0, b}) = |a − b| / 2.
  RowMajorMatrixXf x (2, 2), y (2, 2);
  x << 0, 3, 3, 0;
  y << 0, 1.5, 1.5, 0;
  EXPECT_DOUBLE_EQ (pcl::isomatch::gromovHausdorffUpperBound (x, y), 0.75);
  EXPECT_DOUBLE_EQ (pcl::isomatch::gromovHausdorffLowerBound (x, y), 0.75);
  EXPECT_DOUBLE_EQ (bruteForceGromovHausdorff (x, y), 0.75);
}

TEST (GromovHausdorff, OnePointIsHalfTheDiameterAway)
{
  std::mt19937 generator (5);
  const RowMajorMatrixXf y = randomSpace (9, 3, generator);
  const RowMajorMatrixXf point = RowMajorMatrixXf::Zero (1, 1);
  const double half_diameter = 0.5 * y.maxCoeff ();
  EXPECT_NEAR (pcl::isomatch::gromovHausdorffUpperBound (point, y), half_diameter, 1e-7);
  EXPECT_NEAR (pcl::isomatch::gromovHausdorffUpperBound (y, point), half_diameter, 1e-7);
  EXPECT_NEAR (pcl::isomatch::gromovHausdorffLowerBound (point, y), half_diameter, 1e-7);
}

TEST (GromovHausdorff, BoundsBracketTheBruteForceDistance)
{
  std::mt19937 generator (11);
  int exact_upper_bounds = 0, cases = 0;
  for (const auto &[nx, ny] : std::vector<std::pair<int, int>>{{2, 3}, {3, 3}, {2, 4}, {3, 4}, {4, 4}})
    for (int trial = 0; trial < 12; ++trial, ++cases)
    {
      const RowMajorMatrixXf x = randomSpace (nx, 2, generator), y = randomSpace (ny, 3, generator);
      const double exact = bruteForceGromovHausdorff (x, y);
      PointCorrespondence r;
      const double upper = pcl::isomatch::gromovHausdorffUpperBound (x, y, &r);
      const double lower = pcl::isomatch::gromovHausdorffLowerBound (x, y);
      EXPECT_LE (lower, exact + 1e-7) << nx << "x" << ny << " trial " << trial;
      EXPECT_LE (exact, upper + 1e-7) << nx << "x" << ny << " trial " << trial;
      EXPECT_GE (lower, 0.5 * std::fabs (x.maxCoeff () - y.maxCoeff ()) - 1e-7);
      EXPECT_TRUE (pcl::isomatch::isCorrespondence (r, nx, ny));
      EXPECT_NEAR (0.5 * bruteDistortion (x, y, r), upper, 1e-7);
      if (nx == ny)
      {
        EXPECT_LE (exact, brutePermutationDistance (x, y) + 1e-7);
      }
      exact_upper_bounds += std::fabs (upper - exact) < 1e-7;
    }
  // Not a guarantee, a measure of the heuristic on tiny spaces: most bounds are exact.
  EXPECT_GE (exact_upper_bounds, cases / 2) << exact_upper_bounds << " of " << cases;
}

TEST (GromovHausdorff, LowerBoundStaysBelowTheBestPermutationUpToSevenPoints)
{
  std::mt19937 generator (13);
  for (int n = 5; n <= 7; ++n)
    for (int trial = 0; trial < 4; ++trial)
    {
      const RowMajorMatrixXf x = randomSpace (n, 3, generator), y = randomSpace (n, 3, generator);
      PointCorrespondence r;
      const double upper = pcl::isomatch::gromovHausdorffUpperBound (x, y, &r);
      const double lower = pcl::isomatch::gromovHausdorffLowerBound (x, y);
      EXPECT_LE (lower, brutePermutationDistance (x, y) + 1e-7) << n;
      EXPECT_LE (lower, upper + 1e-7) << n;
      EXPECT_TRUE (pcl::isomatch::isCorrespondence (r, n, n));
      EXPECT_NEAR (0.5 * bruteDistortion (x, y, r), upper, 1e-7);
      EXPECT_NEAR (pcl::isomatch::correspondenceDistortion (x, y, r), bruteDistortion (x, y, r), 1e-12);
    }
}

TEST (GromovHausdorff, PermutedCopiesAreAtDistanceZero)
{
  std::mt19937 generator (17);
  for (int n : {7, 128})
  {
    const RowMajorMatrixXf x = randomSpace (n, 3, generator);
    const std::vector<int> pi = randomPermutation (n, generator);
    const RowMajorMatrixXf y = permuted (x, pi);
    PointCorrespondence r;
    EXPECT_EQ (pcl::isomatch::gromovHausdorffUpperBound (x, y, &r), 0.0) << n;
    EXPECT_EQ (pcl::isomatch::gromovHausdorffLowerBound (x, y), 0.0) << n;
    ASSERT_EQ (r.size (), static_cast<std::size_t> (n));
    for (const auto &[a, b] : r)
      EXPECT_EQ (b, pi[a]);
    if (n <= 7)
    {
      EXPECT_EQ (brutePermutationDistance (x, y), 0.0);
    }
  }
}

TEST (GromovHausdorff, FindsTheNearIsometryOfAPerturbedCopy)
{
  // Y is X renumbered with every distance moved by at most ε, so d_GH ≤ ε / 2; on well-spread
  // points the greedy matching recovers the renumbering.
  std::mt19937 generator (19);
  const int n = 64;
  const float epsilon = 1e-3f;
  const RowMajorMatrixXf x = randomSpace (n, 3, generator);
  RowMajorMatrixXf y = permuted (x, randomPermutation (n, generator));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      y (i, j) = y (j, i) = y (i, j) + epsilon * (2.f * sampled_surfaces::uniform (generator) - 1.f);
  EXPECT_LE (pcl::isomatch::gromovHausdorffUpperBound (x, y), 0.5 * epsilon + 1e-7);
}

TEST (GromovHausdorff, IsSymmetricDeterministicAndScalesWithTheSpaces)
{
  std::mt19937 generator (23);
  for (int trial = 0; trial < 5; ++trial)
  {
    const RowMajorMatrixXf x = randomSpace (20 + trial, 3, generator), y = randomSpace (30, 2, generator);
    const double xy = pcl::isomatch::gromovHausdorffUpperBound (x, y);
    EXPECT_EQ (xy, pcl::isomatch::gromovHausdorffUpperBound (y, x));
    EXPECT_EQ (xy, pcl::isomatch::gromovHausdorffUpperBound (x, y));
    EXPECT_EQ (pcl::isomatch::gromovHausdorffUpperBound (2.f * x, 2.f * y), 2.0 * xy);
    EXPECT_EQ (pcl::isomatch::gromovHausdorffLowerBound (x, y), pcl::isomatch::gromovHausdorffLowerBound (y, x));
    EXPECT_GT (xy, 0.0);
  }
}

TEST (GromovHausdorff, Memoli05MethodMatrixIsSymmetricAndIndependentOfThreads)
{
  std::string error;
  const auto method = pcl::isomatch::makeRetrievalMethod ("memoli05", {}, error);
  ASSERT_NE (method, nullptr) << error;
  EXPECT_EQ (method->getTitle (), "Memoli05");
  std::mt19937 generator (29);
  std::vector<pcl::isomatch::ShapeDescriptor> descriptors;
  for (int s = 0; s < 9; ++s)
    descriptors.push_back ({randomSpace (40, 3, generator), {}});
  descriptors.push_back (descriptors.front ());
  Eigen::MatrixXd one, two;
  ASSERT_TRUE (method->dissimilarityMatrix (descriptors, 1, one, error)) << error;
  ASSERT_TRUE (method->dissimilarityMatrix (descriptors, 2, two, error)) << error;
  EXPECT_TRUE ((one.array () == two.array ()).all ());
  EXPECT_TRUE ((one.array () == one.transpose ().array ()).all ());
  EXPECT_TRUE ((one.diagonal ().array () == 0.0).all ());
  EXPECT_EQ (one (0, 9), 0.0); // identical descriptors
  EXPECT_GT (one (0, 1), 0.0);
}

TEST (GromovHausdorff, Memoli05DescribesAShapeByItsDiameterNormalisedGDM)
{
  std::string error;
  const auto method = pcl::isomatch::makeRetrievalMethod ("memoli05", {}, error);
  ASSERT_NE (method, nullptr) << error;
  pcl::isomatch::ShapeDescriptor described;
  const pcl::isomatch::ShapeSurface sphere{sampled_surfaces::sampleSphere (4000, 3), 0.0, nullptr, nullptr, nullptr};
  ASSERT_TRUE (method->describe (sphere, described, error)) << error;
  const pcl::isomatch::RowMajorMatrixXf &descriptor = described.rows;
  ASSERT_EQ (descriptor.rows (), descriptor.cols ());
  EXPECT_GE (descriptor.rows (), 2);
  EXPECT_FLOAT_EQ (descriptor.maxCoeff (), 1.f);
  EXPECT_GE (descriptor.minCoeff (), 0.f);
  EXPECT_TRUE ((descriptor.array () == descriptor.transpose ().array ()).all ());
  // On the unit sphere the largest geodesic is about π, so the first two FPS points are nearly
  // antipodal and every other point is at normalised distances summing to about 1 from them.
  EXPECT_NEAR (descriptor (2, 0) + descriptor (2, 1), 1.f, 0.05f);
}
