#pragma once
// Cost matrices and checks shared by the assignment solver's tests (test_linear_assignment*.cpp).

#include <pcl_isomatch/chi_square_distance.h>
#include <pcl_isomatch/linear_assignment.h>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace assignment_test
{
using pcl::isomatch::RowMajorMatrixXf;

inline double
sumOfAssignment (const RowMajorMatrixXf &cost, const std::vector<int> &row_to_column)
{
  double sum = 0.;
  for (int i = 0; i < cost.rows (); ++i)
    sum += cost (i, row_to_column[static_cast<std::size_t> (i)]);
  return sum;
}

inline bool
isPermutation (std::vector<int> assignment, int n)
{
  if (static_cast<int> (assignment.size ()) != n)
    return false;
  std::sort (assignment.begin (), assignment.end ());
  for (int i = 0; i < n; ++i)
    if (assignment[static_cast<std::size_t> (i)] != i)
      return false;
  return true;
}

inline RowMajorMatrixXf
randomCosts (int n, std::mt19937 &rng, const std::function<float (std::mt19937 &)> &draw)
{
  RowMajorMatrixXf cost (n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      cost (i, j) = draw (rng);
  return cost;
}

inline float
uniformUnit (std::mt19937 &rng)
{
  return std::uniform_real_distribution<float> (0.f, 1.f) (rng);
}

/** Small integers: many ties and many optimal assignments. */
inline float
fewLevels (std::mt19937 &rng)
{
  return static_cast<float> (std::uniform_int_distribution<int> (0, 3) (rng));
}

inline float
integerUpTo1000 (std::mt19937 &rng)
{
  return static_cast<float> (std::uniform_int_distribution<int> (0, 1000) (rng));
}

/** Mixed signs and magnitudes from 1e-3 to 1e6. */
inline float
wideRange (std::mt19937 &rng)
{
  const float magnitude = std::pow (10.f, std::uniform_real_distribution<float> (-3.f, 6.f) (rng));
  return uniformUnit (rng) < 0.5f ? -magnitude : magnitude;
}

/** χ² costs of random normalised 16-bin histograms, the matrices the pipeline produces. */
inline RowMajorMatrixXf
chiSquareCosts (int n, std::mt19937 &rng)
{
  pcl::isomatch::RowMajorMatrixXf x (n, 16), y (n, 16);
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 16; ++k)
    {
      x (i, k) = uniformUnit (rng);
      y (i, k) = uniformUnit (rng);
    }
    x.row (i) /= x.row (i).sum ();
    y.row (i) /= y.row (i).sum ();
  }
  return pcl::isomatch::chiSquareCostMatrix (x, y);
}

/** A signature like the pipeline's (§4): N points on an ellipsoid with semi-axes 1, b, c, the
  * histogram of each point's distances to the others (Euclidean here, normalised by the largest)
  * in 16 bins, as counts / (N − 1). Such rows share values and their χ² matrices have the hubs
  * and near-ties that make assignment hard. */
inline pcl::isomatch::RowMajorMatrixXf
ellipsoidSignature (int n, float b, float c, std::mt19937 &rng)
{
  std::normal_distribution<float> normal;
  std::vector<Eigen::Vector3f> points (static_cast<std::size_t> (n));
  for (auto &point : points)
  {
    const Eigen::Vector3f direction = Eigen::Vector3f (normal (rng), normal (rng), normal (rng)).normalized ();
    point = direction.cwiseProduct (Eigen::Vector3f (1.f, b, c));
  }
  Eigen::MatrixXf distance (n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      distance (i, j) = (points[static_cast<std::size_t> (i)] - points[static_cast<std::size_t> (j)]).norm ();
  distance /= distance.maxCoeff ();
  pcl::isomatch::RowMajorMatrixXf signature = pcl::isomatch::RowMajorMatrixXf::Zero (n, 16);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (j != i)
        signature (i, std::min (15, static_cast<int> (distance (i, j) * 16.f))) += 1.f;
  return signature / static_cast<float> (n - 1);
}

/** Solves, checks the outputs are a permutation and the reported total, returns the total. */
inline double
solveAndCheck (const RowMajorMatrixXf &cost, std::vector<int> &assignment)
{
  double total = std::numeric_limits<double>::quiet_NaN ();
  std::string error;
  EXPECT_TRUE (pcl::isomatch::solveLinearAssignment (cost, assignment, total, error)) << error;
  const bool permutation = isPermutation (assignment, static_cast<int> (cost.rows ()));
  EXPECT_TRUE (permutation);
  if (permutation)
  {
    EXPECT_EQ (total, sumOfAssignment (cost, assignment));
  }
  return total;
}
} // namespace assignment_test
