#pragma once

#include <pcl_isomatch/retrieval/retrieval.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The scores of one method, as the retrieval report lists them. */
struct MethodScores
{
  std::string name;  ///< short name, e.g. "fps"
  std::string title; ///< Table 1's name, e.g. "Our method FPS"
  RetrievalScores scores;
  double describe_seconds = 0; ///< descriptors computed in this run, summed over shapes
  double matrix_seconds = 0;   ///< the all-against-all dissimilarity matrix
};

/** \brief `method,NN,FT,ST,P50,P100` with one row per method, in percent. Written atomically. */
bool
saveMetricsCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error);

/** \brief `method,class,members,NN,FT,ST,P50,P100`: which classes each method confuses. */
bool
savePerClassCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error);

/** \brief `method,describe_seconds,matrix_seconds`: where a run spent its time. */
bool
saveTimingsCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error);

/** \brief The dissimilarity matrix as a grey image like the paper's Figure 7: white = the
  * maximum, black = 0, rows and columns in the given (class-grouped) order, each entry a square
  * of \a cell pixels, thin red lines between classes. PNG through pcl::io; written atomically.
  */
bool
saveDissimilarityImage (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                        const std::vector<std::string> &labels, int cell, std::string &error);

/** \brief The same picture of a queries × gallery matrix: one row of cells per query, one column
  * per gallery shape, red lines where the query's or the gallery's class changes. */
bool
saveDissimilarityImage (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                        const std::vector<std::string> &row_labels, const std::vector<std::string> &column_labels,
                        int cell, std::string &error);

/** \brief The precision–recall curves of every method in one SVG plot, like Figure 8. */
bool
savePrecisionRecallSVG (const std::string &path, const std::vector<MethodScores> &methods, std::string &error);
} // namespace isomatch
} // namespace pcl
