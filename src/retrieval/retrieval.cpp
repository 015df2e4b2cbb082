#include <pcl_isomatch/retrieval/retrieval.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>

namespace pcl
{
namespace isomatch
{
namespace
{
constexpr int recall_levels = 10;

/** Per-query measures, plus the interpolated precision at each recall level. */
struct QueryScores
{
  double nearest_neighbour = 0.0;
  double first_tier = 0.0;
  double second_tier = 0.0;
  double p50 = 0.0;
  double p100 = 0.0;
  std::vector<double> precision = std::vector<double> (recall_levels, 0.0);
};

QueryScores
scoreQuery (const std::vector<int> &ranking, const std::vector<std::string> &ranked_labels, const std::string &label)
{
  // ranks[k] = 1-based rank of the (k+1)-th relevant shape.
  std::vector<int> ranks;
  for (std::size_t position = 0; position < ranking.size (); ++position)
    if (ranked_labels[ranking[position]] == label)
      ranks.push_back (static_cast<int> (position) + 1);

  const int relevant = static_cast<int> (ranks.size ());
  auto found_within = [&ranks] (int top) {
    return static_cast<int> (std::count_if (ranks.begin (), ranks.end (), [top] (int rank) { return rank <= top; }));
  };
  auto average_precision = [&ranks] (int count) {
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
      sum += static_cast<double> (k + 1) / ranks[k];
    return sum / count;
  };

  QueryScores scores;
  scores.nearest_neighbour = ranks.front () == 1 ? 1.0 : 0.0;
  scores.first_tier = static_cast<double> (found_within (relevant)) / relevant;
  scores.second_tier = static_cast<double> (found_within (2 * relevant)) / relevant;
  scores.p100 = average_precision (relevant);
  scores.p50 = average_precision ((relevant + 1) / 2);
  for (int level = 0; level < recall_levels; ++level)
  {
    // Interpolated precision: the best precision at any recall (k+1)/relevant of at least
    // (level+1)/recall_levels, compared in integers to be exact.
    double best = 0.0;
    for (int k = 0; k < relevant; ++k)
      if ((k + 1) * recall_levels >= (level + 1) * relevant)
        best = std::max (best, static_cast<double> (k + 1) / ranks[k]);
    scores.precision[level] = best;
  }
  return scores;
}

bool
checkInput (const Eigen::MatrixXd &dissimilarity, const std::vector<std::string> &labels, std::string &error)
{
  if (dissimilarity.rows () != dissimilarity.cols ())
  {
    error = "dissimilarity matrix is " + std::to_string (dissimilarity.rows ()) + "x" +
            std::to_string (dissimilarity.cols ()) + ", not square; give one row and one " + "column per shape";
    return false;
  }
  if (static_cast<std::size_t> (dissimilarity.rows ()) != labels.size ())
  {
    error = "dissimilarity matrix has " + std::to_string (dissimilarity.rows ()) + " rows but there are " +
            std::to_string (labels.size ()) + " labels; give one label per shape";
    return false;
  }
  for (Eigen::Index i = 0; i < dissimilarity.rows (); ++i)
    for (Eigen::Index j = 0; j < dissimilarity.cols (); ++j)
      if (i != j && !std::isfinite (dissimilarity (i, j)))
      {
        error =
            "dissimilarity (" + std::to_string (i) + ", " + std::to_string (j) + ") is not finite; recompute that pair";
        return false;
      }
  return true;
}
/** The measures averaged over the queries that have a relevant shape.
  * \param[in] query_labels the class of each query
  * \param[in] ranked_labels the class of each shape a ranking holds
  * \param[in] rank the ranking of query q, best first
  * \param[in] members what ClassScores::members reports for each class
  * \param[in] relevant how many relevant shapes a query of each class has among the ranked ones;
  * queries of a class with none are excluded
  * \param[in] no_query what \a error says when every query is excluded */
bool
scoreRankings (const std::vector<std::string> &query_labels, const std::vector<std::string> &ranked_labels,
               const std::function<std::vector<int> (int)> &rank, const std::map<std::string, int> &members,
               const std::map<std::string, int> &relevant, const std::string &no_query, RetrievalScores &scores,
               std::string &error)
{
  RetrievalScores result;
  result.precision.assign (recall_levels, 0.0);
  for (int level = 0; level < recall_levels; ++level)
    result.recall.push_back (static_cast<double> (level + 1) / recall_levels);

  std::map<std::string, int> class_queries;
  for (int query = 0; query < static_cast<int> (query_labels.size ()); ++query)
  {
    const std::string &label = query_labels[query];
    const auto found = relevant.find (label);
    if (found == relevant.end () || found->second < 1)
    {
      ++result.excluded_queries;
      continue;
    }
    const QueryScores q = scoreQuery (rank (query), ranked_labels, label);
    ++result.evaluated_queries;
    result.nearest_neighbour += q.nearest_neighbour;
    result.first_tier += q.first_tier;
    result.second_tier += q.second_tier;
    result.p50 += q.p50;
    result.p100 += q.p100;
    for (int level = 0; level < recall_levels; ++level)
      result.precision[level] += q.precision[level];

    ClassScores &c = result.per_class[label];
    c.members = members.at (label);
    c.nearest_neighbour += q.nearest_neighbour;
    c.first_tier += q.first_tier;
    c.second_tier += q.second_tier;
    c.p50 += q.p50;
    c.p100 += q.p100;
    ++class_queries[label];
  }
  if (result.evaluated_queries == 0)
  {
    error = no_query;
    return false;
  }

  const double n = result.evaluated_queries;
  result.nearest_neighbour /= n;
  result.first_tier /= n;
  result.second_tier /= n;
  result.p50 /= n;
  result.p100 /= n;
  for (double &p : result.precision)
    p /= n;
  for (auto &[name, c] : result.per_class)
  {
    const double m = class_queries[name];
    c.nearest_neighbour /= m;
    c.first_tier /= m;
    c.second_tier /= m;
    c.p50 /= m;
    c.p100 /= m;
  }
  scores = std::move (result);
  return true;
}

std::map<std::string, int>
countLabels (const std::vector<std::string> &labels)
{
  std::map<std::string, int> count;
  for (const auto &label : labels)
    ++count[label];
  return count;
}
} // namespace

std::string
classFromFileName (const std::string &path)
{
  const std::string stem = std::filesystem::path (path).stem ().string ();
  std::size_t end = stem.size ();
  while (end > 0 && std::isdigit (static_cast<unsigned char> (stem[end - 1])))
    --end;
  return end == 0 ? stem : stem.substr (0, end);
}

std::vector<int>
rankByDissimilarity (const Eigen::MatrixXd &dissimilarity, int query)
{
  std::vector<int> others;
  others.reserve (static_cast<std::size_t> (dissimilarity.cols ()));
  for (int j = 0; j < static_cast<int> (dissimilarity.cols ()); ++j)
    if (j != query)
      others.push_back (j);
  std::stable_sort (others.begin (), others.end (),
                    [&] (int a, int b) { return dissimilarity (query, a) < dissimilarity (query, b); });
  return others;
}

bool
evaluateRetrieval (const Eigen::MatrixXd &dissimilarity, const std::vector<std::string> &labels,
                   RetrievalScores &scores, std::string &error)
{
  if (!checkInput (dissimilarity, labels, error))
    return false;
  const std::map<std::string, int> class_size = countLabels (labels);
  std::map<std::string, int> others = class_size;
  for (auto &[label, count] : others)
    --count; // the query itself is not ranked
  return scoreRankings (
      labels, labels, [&dissimilarity] (int query) { return rankByDissimilarity (dissimilarity, query); }, class_size,
      others,
      "no class has two or more members, so no query has a relevant shape; check the labels (class = file name "
      "without trailing digits)",
      scores, error);
}

std::vector<int>
rankGallery (const Eigen::MatrixXd &dissimilarity, int query)
{
  std::vector<int> gallery (static_cast<std::size_t> (dissimilarity.cols ()));
  std::iota (gallery.begin (), gallery.end (), 0);
  std::stable_sort (gallery.begin (), gallery.end (),
                    [&] (int a, int b) { return dissimilarity (query, a) < dissimilarity (query, b); });
  return gallery;
}

bool
evaluateQueries (const Eigen::MatrixXd &dissimilarity, const std::vector<std::string> &query_labels,
                 const std::vector<std::string> &gallery_labels, RetrievalScores &scores, std::string &error)
{
  if (static_cast<std::size_t> (dissimilarity.rows ()) != query_labels.size () ||
      static_cast<std::size_t> (dissimilarity.cols ()) != gallery_labels.size ())
  {
    error = "dissimilarity matrix is " + std::to_string (dissimilarity.rows ()) + "x" +
            std::to_string (dissimilarity.cols ()) + " but there are " + std::to_string (query_labels.size ()) +
            " queries and " + std::to_string (gallery_labels.size ()) + " gallery shapes; give one row per query " +
            "and one column per gallery shape";
    return false;
  }
  if (!dissimilarity.allFinite ())
  {
    Eigen::Index i = 0, j = 0;
    (!dissimilarity.array ().isFinite ()).cast<int> ().maxCoeff (&i, &j);
    error = "dissimilarity (" + std::to_string (i) + ", " + std::to_string (j) + ") is not finite; recompute that pair";
    return false;
  }
  const std::map<std::string, int> gallery_members = countLabels (gallery_labels);
  return scoreRankings (
      query_labels, gallery_labels, [&dissimilarity] (int query) { return rankGallery (dissimilarity, query); },
      gallery_members, gallery_members,
      "no query's class is in the gallery; check the labels (class = file name without trailing digits)", scores,
      error);
}
} // namespace isomatch
} // namespace pcl
