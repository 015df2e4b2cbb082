#pragma once

#include <pcl_isomatch/row_major_matrix.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
// A finite metric space is given by its distance matrix: entry (i, j) is the distance between
// points i and j; square, symmetric, zero diagonal, finite non-negative entries.

/** \brief A relation between the points of two spaces: pairs (index in X, index in Y). */
using PointCorrespondence = std::vector<std::pair<int, int>>;

/** \brief The distortion of a relation R between X and Y: max over pairs (x, y), (x', y') of R of
  * |d_X(x, x') − d_Y(y, y')|; 0 for an empty relation.
  *
  * When R is a correspondence (every point of X and every point of Y is in some pair), half its
  * distortion bounds the Gromov–Hausdorff distance from above: d_GH(X, Y) = ½ min_R dis (R).
  */
double
correspondenceDistortion (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
                          const PointCorrespondence &correspondence);

/** \brief True when every point of X and every point of Y appears in \a correspondence. */
bool
isCorrespondence (const PointCorrespondence &correspondence, int x_points, int y_points);

/** \brief A lower bound of d_GH (X, Y) computable in O(|X| |Y| (|X| + |Y|)).
  *
  * For a point x, D_x is the set of its distances {d_X(x, x')}. If R is a correspondence of
  * distortion δ and (x, y) ∈ R, every distance of D_x lies within δ of one of D_y and vice versa,
  * so the Hausdorff distance h (x, y) between the sets D_x and D_y is at most δ. Hence
  * d_GH ≥ ½ min_R max_{(x, y) ∈ R} h (x, y) = ½ max (max_x min_y h, max_y min_x h), since a
  * correspondence may pair every point with its best partner. This bound (one of Mémoli's
  * polynomial lower bounds, 2007) is at least ½ |diam X − diam Y|.
  * \param[in] x, y the two spaces (any sizes ≥ 1)
  * \return the bound, in the units of the matrices
  */
double
gromovHausdorffLowerBound (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y);

/** \brief An upper bound of d_GH (X, Y): half the distortion of a correspondence built point by
  * point, after Mémoli & Sapiro (FoCM 2005), whose computational framework approximates d_GH of
  * point clouds by matching farthest-point subsets and choosing, one point after the other, the
  * partner that keeps the distortion of the partial matching smallest.
  *
  * From a seed pair (x_a, y_b), the points of X not yet matched are taken in index order (for a
  * GDM descriptor that is the farthest-point order: each new point is far from those matched, so
  * it is pinned down well); each is paired with the point y minimising max over the pairs (x', y')
  * so far of |d_X(x, x') − d_Y(y, y')| (ties: the lowest index). The points of Y left uncovered are
  * then paired the same way with points of X. The result is a correspondence, and since each new
  * pair is measured against all pairs before it, its distortion is the largest of the chosen
  * costs. The same is done with the roles of X and Y swapped.
  *
  * Seeds: the first two points of each space (for an FPS descriptor, the two ends of the
  * approximate diameter), each paired with the four points of the other space whose distance
  * sets are closest (the Hausdorff distance h of gromovHausdorffLowerBound; ties: lowest index).
  * The bound is the smallest over all seeds and both directions; a seed is abandoned as soon as
  * its distortion reaches the best so far, which cannot change the minimum.
  *
  * Properties: it is ≥ d_GH (X, Y) (it is the distortion of a correspondence), exactly symmetric
  * in X and Y (the seed set is, and the same constructions are evaluated), deterministic, and 0
  * when Y is X with its points permuted (the true partner of x_0 has h = 0 and is a seed, and
  * every greedy step then finds a partner of cost 0, which keeps an isometry). It is not
  * guaranteed to equal d_GH (the exact value is NP-hard to compute).
  * Cost: O(seeds · (|X| + |Y|) · |X| · |Y|).
  * \param[in] x, y the two spaces (any sizes ≥ 1)
  * \param[out] correspondence if not null, the correspondence whose distortion gives the bound
  * \return the bound, in the units of the matrices
  */
double
gromovHausdorffUpperBound (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y,
                           PointCorrespondence *correspondence = nullptr);
} // namespace isomatch
} // namespace pcl
