#pragma once

#include <pcl_isomatch/row_major_matrix.h>
#include <pcl_isomatch/signature_matrix.h>

#include <Eigen/Core>

namespace pcl
{
namespace isomatch
{
/** \brief The χ² distance between two histograms (Ruggeri & Saupe 2008, eq. 3):
  * ½ Σ_k (a[k] − b[k])² / (a[k] + b[k]).
  *
  * Bins with a[k] + b[k] = 0 are not compared (they add nothing), so the result is always
  * finite for finite input. The terms are summed in bin order in float.
  * \param[in] a the first histogram, \a bins values
  * \param[in] b the second histogram, \a bins values
  * \param[in] bins the number of bins of both histograms
  * \return the distance, 0 for equal histograms, symmetric in \a a and \a b
  */
float
chiSquareDistance (const float *a, const float *b, int bins);

/** \brief All χ² distances between the rows of two signatures: cost (i, j) = d(x_i, y_j).
  *
  * Every entry equals chiSquareDistance (x.row (i), y.row (j)) bit for bit. Rows of x that hold
  * the same value in a bin share that bin's terms (histograms of counts take few distinct
  * values), so most divisions are saved; the terms are vectorised across the rows of y for the
  * widest instruction set the processor runs, and each entry keeps the scalar summation order.
  * \param[in] x the first signature, N_x × B
  * \param[in] y the second signature, N_y × B; precondition: y.cols () == x.cols ()
  * \return the N_x × N_y cost matrix
  */
RowMajorMatrixXf
chiSquareCostMatrix (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y);

/** \brief The same cost matrix, written into \a cost, which is resized only when its shape
  * differs: a loop that passes the same matrix reuses its storage, and the large working memory
  * is kept per thread (as the assignment solver's is), so such a loop takes no fresh pages.
  * \param[in] x the first signature, N_x × B
  * \param[in] y the second signature, N_y × B; precondition: y.cols () == x.cols ()
  * \param[out] cost the N_x × N_y cost matrix
  */
void
chiSquareCostMatrix (const RowMajorMatrixXf &x, const RowMajorMatrixXf &y, RowMajorMatrixXf &cost);
} // namespace isomatch
} // namespace pcl
