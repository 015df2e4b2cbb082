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
namespace
{
/** "signature I of the queries is R×C but signature 0 is R'×C'", or "" when all of \a signatures
  * have the size of \a first. */
std::string
sizeMismatch (const std::vector<RowMajorMatrixXf> &signatures, const RowMajorMatrixXf &first, const std::string &what)
{
  for (std::size_t i = 0; i < signatures.size (); ++i)
    if (signatures[i].rows () != first.rows () || signatures[i].cols () != first.cols ())
      return "signature " + std::to_string (i) + what + " is " + std::to_string (signatures[i].rows ()) + "×" +
             std::to_string (signatures[i].cols ()) + " but signature 0" + (what.empty () ? "" : " of the gallery") +
             " is " + std::to_string (first.rows ()) + "×" + std::to_string (first.cols ()) +
             "; compute all with the same -n and -bins";
  return "";
}

/** δh of every (i, j) of \a pairs, row i of \a rows against row j of \a columns, into
  * dissimilarity (i, j), and into (j, i) as well when \a mirror is set; each entry alone, so
  * the result does not depend on the thread count. */
bool
matchPairs (const std::vector<RowMajorMatrixXf> &rows, const std::vector<RowMajorMatrixXf> &columns,
            const std::vector<std::pair<std::size_t, std::size_t>> &pairs, bool mirror, int threads,
            Eigen::MatrixXd &dissimilarity, std::string &error)
{
  bool failed = false;
  const auto thread_count = resolveThreadCount (static_cast<unsigned int> (std::max (threads, 0)));
#pragma omp parallel for num_threads(thread_count) schedule(dynamic, 4)
  for (std::ptrdiff_t p = 0; p < static_cast<std::ptrdiff_t> (pairs.size ()); ++p)
  {
    const auto [i, j] = pairs[static_cast<std::size_t> (p)];
    SignatureMatch match;
    std::string pair_error;
    double value = std::numeric_limits<double>::quiet_NaN ();
    if (matchSignatures (rows[i], columns[j], match, pair_error))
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
    if (mirror)
      dissimilarity (static_cast<Eigen::Index> (j), static_cast<Eigen::Index> (i)) = value;
  }
  return !failed;
}
} // namespace

bool
computeDissimilarityMatrix (const std::vector<RowMajorMatrixXf> &signatures, int threads,
                            Eigen::MatrixXd &dissimilarity, std::string &error)
{
  const std::size_t count = signatures.size ();
  if (count > 0)
  {
    const std::string mismatch = sizeMismatch (signatures, signatures[0], "");
    if (!mismatch.empty ())
    {
      error = mismatch;
      return false;
    }
  }

  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve (count * (count - (count > 0)) / 2);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j)
      pairs.emplace_back (i, j);

  dissimilarity = Eigen::MatrixXd::Zero (static_cast<Eigen::Index> (count), static_cast<Eigen::Index> (count));
  return matchPairs (signatures, signatures, pairs, true, threads, dissimilarity, error);
}

bool
computeQueryDissimilarityMatrix (const std::vector<RowMajorMatrixXf> &queries,
                                 const std::vector<RowMajorMatrixXf> &gallery, int threads,
                                 Eigen::MatrixXd &dissimilarity, std::string &error)
{
  if (!queries.empty () && !gallery.empty ())
  {
    std::string mismatch = sizeMismatch (gallery, gallery[0], " of the gallery");
    if (mismatch.empty ())
      mismatch = sizeMismatch (queries, gallery[0], " of the queries");
    if (!mismatch.empty ())
    {
      error = mismatch;
      return false;
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve (queries.size () * gallery.size ());
  for (std::size_t i = 0; i < queries.size (); ++i)
    for (std::size_t j = 0; j < gallery.size (); ++j)
      pairs.emplace_back (i, j);
  dissimilarity =
      Eigen::MatrixXd::Zero (static_cast<Eigen::Index> (queries.size ()), static_cast<Eigen::Index> (gallery.size ()));
  return matchPairs (queries, gallery, pairs, false, threads, dissimilarity, error);
}

bool
saveDissimilarityMatrix (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                         const std::vector<std::string> &names, std::string &error)
{
  if (dissimilarity.rows () != dissimilarity.cols ())
  {
    error = "cannot write '" + path + "': the matrix is not square with one name per row";
    return false;
  }
  return saveDissimilarityMatrix (path, dissimilarity, names, names, error);
}

bool
saveDissimilarityMatrix (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                         const std::vector<std::string> &row_names, const std::vector<std::string> &column_names,
                         std::string &error)
{
  if (static_cast<Eigen::Index> (row_names.size ()) != dissimilarity.rows () ||
      static_cast<Eigen::Index> (column_names.size ()) != dissimilarity.cols ())
  {
    error = "cannot write '" + path + "': the matrix does not have one name per row and per column";
    return false;
  }
  return writeFileAtomically (
      path,
      [&] (const std::string &temporary) {
        std::ofstream out (temporary);
        out << "shape";
        for (const auto &name : column_names)
          out << ',' << name;
        out << '\n' << std::setprecision (std::numeric_limits<double>::max_digits10);
        for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
        {
          out << row_names[static_cast<std::size_t> (i)];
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

bool
computeSpectralQueryDissimilarityMatrix (const std::vector<SpectralSignature> &queries,
                                         const std::vector<SpectralSignature> &gallery,
                                         const SpectralMatchingWeights &weights, int threads,
                                         Eigen::MatrixXd &dissimilarity, std::string &error)
{
  // Signatures of another layout are refused before any matching, as in the all-pairs matrix.
  std::vector<RowMajorMatrixXf> query_rows, gallery_rows;
  double terms = 0.0;
  for (const auto &signature : queries)
  {
    if (!gallery.empty () && !spectralGlobalTerms (signature, gallery.front (), weights, terms, error))
      return false;
    query_rows.push_back (signature.rows);
  }
  for (const auto &signature : gallery)
  {
    if (!spectralGlobalTerms (signature, gallery.front (), weights, terms, error))
      return false;
    gallery_rows.push_back (signature.rows);
  }
  if (!computeQueryDissimilarityMatrix (query_rows, gallery_rows, threads, dissimilarity, error))
    return false;
  for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
    for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
    {
      if (!spectralGlobalTerms (queries[static_cast<std::size_t> (i)], gallery[static_cast<std::size_t> (j)], weights,
                                terms, error))
        return false;
      dissimilarity (i, j) += terms;
    }
  return true;
}
} // namespace isomatch
} // namespace pcl
