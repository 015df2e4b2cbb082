#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The class of a shape file: its stem (file name without folder and last extension)
  * without trailing digits, e.g. "data/michael12.ply" → "michael", "sheet0" → "sheet".
  * A stem made only of digits is its own class.
  * \param[in] path a file name or path
  */
std::string
classFromFileName (const std::string &path);

/** \brief The other shapes ordered from most to least similar to \a query.
  *
  * Row \a query of \a dissimilarity holds the query's dissimilarity to every shape; the query
  * itself is left out. Equal dissimilarities are ordered by increasing index.
  * \param[in] dissimilarity an n×n matrix
  * \param[in] query a row index in [0, n)
  * \return n−1 shape indices, best match first
  */
std::vector<int>
rankByDissimilarity (const Eigen::MatrixXd &dissimilarity, int query);

/** \brief The gallery ordered from most to least similar to \a query.
  *
  * Row \a query of \a dissimilarity holds the query's dissimilarity to every gallery shape (the
  * query is not one of them). Equal dissimilarities are ordered by increasing index.
  * \param[in] dissimilarity a queries × gallery matrix
  * \param[in] query a row index
  * \return every gallery index, best match first
  */
std::vector<int>
rankGallery (const Eigen::MatrixXd &dissimilarity, int query);

/** \brief Retrieval measures averaged over the queries of one class. */
struct ClassScores
{
  int members = 0; ///< shapes carrying this class label (in the gallery, for evaluateQueries)
  double nearest_neighbour = 0.0;
  double first_tier = 0.0;
  double second_tier = 0.0;
  double p50 = 0.0;
  double p100 = 0.0;
};

/** \brief Retrieval effectiveness of an all-against-all dissimilarity matrix (Shilane et al.
  * 2004; Ruggeri & Saupe 2008, Table 1).
  *
  * Every shape is a query; the other n−1 shapes are ranked by rankByDissimilarity (the query is
  * excluded from its own ranking, ties go to the lower index). For a query of class size C the
  * R = C−1 other class members are the relevant shapes, and rank_k (1-based) is the rank of the
  * k-th relevant one. Per query:
  *  - nearest_neighbour: 1 if the rank-1 shape is relevant, else 0;
  *  - first_tier (R-precision, RP): relevant shapes among the top R, divided by R;
  *  - second_tier (bull's eye performance, BEP): relevant shapes among the top 2R, divided by R;
  *  - p100 (average precision over recall 0–100 %): the non-interpolated average precision
  *    (1/R) Σ_{k=1..R} k / rank_k;
  *  - p50 (average precision over recall 0–50 %): the same mean over the relevant shapes that
  *    bring recall up to one half, k = 1..⌈R/2⌉;
  *  - the precision–recall curve: interpolated precision max_{k : k/R ≥ r} k / rank_k at the
  *    recall levels r = 0.1, 0.2, …, 1.0.
  *
  * All values are fractions in [0, 1], averaged with equal weight over the evaluated queries.
  * Queries whose class has a single member have no relevant shape: they are excluded from every
  * average and from per_class, and counted in excluded_queries. (With evaluateQueries a class
  * is evaluated when the gallery holds one member of it or more, and a query is excluded when
  * its class is absent from the gallery.)
  */
struct RetrievalScores
{
  double nearest_neighbour = 0.0;
  double first_tier = 0.0;
  double second_tier = 0.0;
  double p50 = 0.0;
  double p100 = 0.0;
  std::vector<double> recall;                   ///< the recall levels 0.1, 0.2, …, 1.0
  std::vector<double> precision;                ///< mean interpolated precision at each recall level
  std::map<std::string, ClassScores> per_class; ///< classes of the evaluated queries
  int evaluated_queries = 0;
  int excluded_queries = 0; ///< queries without a relevant shape (see above)
};

/** \brief Evaluate an all-against-all dissimilarity matrix against class labels.
  * \param[in] dissimilarity n×n, row i = query i's dissimilarity to every shape (need not be
  *            symmetric; the diagonal is ignored); finite values only
  * \param[in] labels the class of each of the n shapes
  * \param[out] scores the measures, documented at RetrievalScores
  * \param[out] error one line saying what is wrong with the input, set when false is returned
  * \return false when the matrix is not square, does not match the labels, holds a non-finite
  *         value, or no class has two members
  */
bool
evaluateRetrieval (const Eigen::MatrixXd &dissimilarity, const std::vector<std::string> &labels,
                   RetrievalScores &scores, std::string &error);

/** \brief Evaluate queries ranked against a separate gallery, e.g. depth views against full
  * models: the measures of RetrievalScores, where each query ranks every gallery shape
  * (rankGallery) and its relevant shapes are the gallery's members of its class. A query whose
  * class the gallery lacks is excluded (excluded_queries).
  * \param[in] dissimilarity queries × gallery, finite values only
  * \param[in] query_labels the class of each query
  * \param[in] gallery_labels the class of each gallery shape
  * \param[out] scores the measures
  * \param[out] error one line saying what is wrong with the input, set when false is returned
  * \return false when the matrix does not match the labels, holds a non-finite value, or no
  *         query's class is in the gallery
  */
bool
evaluateQueries (const Eigen::MatrixXd &dissimilarity, const std::vector<std::string> &query_labels,
                 const std::vector<std::string> &gallery_labels, RetrievalScores &scores, std::string &error);
} // namespace isomatch
} // namespace pcl
