#pragma once

#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/spectral_matching.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The all-against-all dissimilarity δh (paper eq. 4) of a collection's signatures.
  *
  * δh is symmetric (χ² is, and the optimal matching of Y to X is the inverse of X to Y), so each
  * unordered pair is matched once and mirrored; the diagonal is 0. Pairs are spread over
  * \a threads OpenMP threads (0 = all cores); every entry is computed alone, so the matrix is the
  * same bit for bit for any thread count.
  * \param[in] signatures one N×B signature per shape, all of the same size
  * \param[in] threads the number of threads, 0 for all cores
  * \param[out] dissimilarity the symmetric matrix, signatures.size () squared
  * \param[out] error one line when signatures differ in size
  */
bool
computeDissimilarityMatrix (const std::vector<RowMajorMatrixXf> &signatures, int threads,
                            Eigen::MatrixXd &dissimilarity, std::string &error);

/** \brief The dissimilarity δh of every query signature to every gallery signature, queries ×
  * gallery, on \a threads threads (0 = all cores), the same for any thread count; entry (q, g)
  * is matchSignatures (queries[q], gallery[g]).
  * \param[out] error one line when signatures differ in size
  */
bool
computeQueryDissimilarityMatrix (const std::vector<RowMajorMatrixXf> &queries,
                                 const std::vector<RowMajorMatrixXf> &gallery, int threads,
                                 Eigen::MatrixXd &dissimilarity, std::string &error);

/** \brief Write a dissimilarity matrix as CSV with the shape names as header row and column.
  * The file is written atomically.
  */
bool
saveDissimilarityMatrix (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                         const std::vector<std::string> &names, std::string &error);

/** \brief Write a queries × gallery dissimilarity matrix as CSV: the gallery's names as header
  * row, each query's name before its row. The file is written atomically.
  */
bool
saveDissimilarityMatrix (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                         const std::vector<std::string> &row_names, const std::vector<std::string> &column_names,
                         std::string &error);

/** \brief The all-against-all dissimilarity of spectral signatures, each entry what
  * matchSpectralSignatures gives (symmetric, zero diagonal), on \a threads threads (0 = all
  * cores), the same for any thread count. */
bool
computeSpectralDissimilarityMatrix (const std::vector<SpectralSignature> &signatures,
                                    const SpectralMatchingWeights &weights, int threads, Eigen::MatrixXd &dissimilarity,
                                    std::string &error);

/** \brief The dissimilarity of every query's spectral signature to every gallery signature, each
  * entry what matchSpectralSignatures gives, the same for any thread count. */
bool
computeSpectralQueryDissimilarityMatrix (const std::vector<SpectralSignature> &queries,
                                         const std::vector<SpectralSignature> &gallery,
                                         const SpectralMatchingWeights &weights, int threads,
                                         Eigen::MatrixXd &dissimilarity, std::string &error);
} // namespace isomatch
} // namespace pcl
