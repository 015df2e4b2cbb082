// A user's program of the retrieval component: the measures of a dissimilarity matrix whose two
// classes are apart, through the installed package. Both measures must be 1 (every query finds its class first).
#include <pcl_isomatch/retrieval/retrieval.h>

#include <iostream>
#include <string>
#include <vector>

int
main ()
{
  const std::vector<std::string> labels = {"cat", "cat", "cat", "dog", "dog", "dog"};
  Eigen::MatrixXd dissimilarity (6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      dissimilarity (i, j) = i == j ? 0.0 : (labels[i] == labels[j] ? 1.0 + 0.1 * (i + j) : 5.0 + 0.1 * (i + j));
  pcl::isomatch::RetrievalScores scores;
  std::string error;
  if (!pcl::isomatch::evaluateRetrieval (dissimilarity, labels, scores, error))
  {
    std::cerr << error << "\n";
    return 1;
  }
  std::cout << "first tier: " << scores.first_tier << "\n";
  return scores.nearest_neighbour == 1.0 && scores.first_tier == 1.0 ? 0 : 1;
}
