#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/detail/thread_count.h>
#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/signature_matching.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <limits>
#include <utility>

namespace pcl
{
namespace isomatch
{
bool
computeDissimilarityMatrix (const std::vector<RowMajorMatrixXf> &signatures, int threads,
                            Eigen::MatrixXd &dissimilarity, std::string &error)
{
  const std::size_t count = signatures.size ();
  for (std::size_t i = 1; i < count; ++i)
    if (signatures[i].rows () != signatures[0].rows () || signatures[i].cols () != signatures[0].cols ())
    {
      error = "signature " + std::to_string (i) + " is " + std::to_string (signatures[i].rows ()) + "×" +
              std::to_string (signatures[i].cols ()) + " but signature 0 is " + std::to_string (signatures[0].rows ()) +
              "×" + std::to_string (signatures[0].cols ()) + "; compute all with the same -n and -bins";
      return false;
    }

  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve (count * (count - (count > 0)) / 2);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j)
      pairs.emplace_back (i, j);

  dissimilarity = Eigen::MatrixXd::Zero (static_cast<Eigen::Index> (count), static_cast<Eigen::Index> (count));
  bool failed = false;
  const auto thread_count = resolveThreadCount (static_cast<unsigned int> (std::max (threads, 0)));
#pragma omp parallel for num_threads(thread_count) schedule(dynamic, 4)
  for (std::ptrdiff_t p = 0; p < static_cast<std::ptrdiff_t> (pairs.size ()); ++p)
  {
    const auto [i, j] = pairs[static_cast<std::size_t> (p)];
    SignatureMatch match;
    std::string pair_error;
    double value = std::numeric_limits<double>::quiet_NaN ();
    if (matchSignatures (signatures[i], signatures[j], match, pair_error))
      value = match.dissimilarity;
    else
    {
#pragma omp critical(pcl_isomatch_dissimilarity_error)
      {
        failed = true;
        error = pair_error;
      }
    }
    dissimilarity (static_cast<Eigen::Index> (i), static_cast<Eigen::Index> (j)) = value;
    dissimilarity (static_cast<Eigen::Index> (j), static_cast<Eigen::Index> (i)) = value;
  }
  return !failed;
}

bool
saveDissimilarityMatrix (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                         const std::vector<std::string> &names, std::string &error)
{
  if (static_cast<Eigen::Index> (names.size ()) != dissimilarity.rows () ||
      dissimilarity.rows () != dissimilarity.cols ())
  {
    error = "cannot write '" + path + "': the matrix is not square with one name per row";
    return false;
  }
  return writeFileAtomically (
      path,
      [&] (const std::string &temporary) {
        std::ofstream out (temporary);
        out << "shape";
        for (const auto &name : names)
          out << ',' << name;
        out << '\n' << std::setprecision (std::numeric_limits<double>::max_digits10);
        for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
        {
          out << names[static_cast<std::size_t> (i)];
          for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
            out << ',' << dissimilarity (i, j);
          out << '\n';
        }
        out.flush ();
        return static_cast<bool> (out);
      },
      error);
}

bool
computeSpectralDissimilarityMatrix (const std::vector<SpectralSignature> &signatures,
                                    const SpectralMatchingWeights &weights, int threads, Eigen::MatrixXd &dissimilarity,
                                    std::string &error)
{
  std::vector<RowMajorMatrixXf> rows;
  rows.reserve (signatures.size ());
  double terms = 0.0;
  for (const auto &signature : signatures)
  {
    if (!spectralGlobalTerms (signature, signatures.front (), weights, terms, error))
      return false;
    rows.push_back (signature.rows);
  }
  if (!computeDissimilarityMatrix (rows, threads, dissimilarity, error))
    return false;
  for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
    for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
      if (i != j)
      {
        if (!spectralGlobalTerms (signatures[static_cast<std::size_t> (i)], signatures[static_cast<std::size_t> (j)],
                                  weights, terms, error))
          return false;
        dissimilarity (i, j) += terms;
      }
  return true;
}
} // namespace isomatch
} // namespace pcl
