// Queries ranked against a separate gallery: each method's queries × gallery matrix holds the
// entries of its all-against-all matrix, and evaluateQueries scores the rankings.
#include "laplacian_test_surfaces.h"
#include "sampled_meshes.h"

#include <pcl_isomatch/retrieval/retrieval.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using pcl::isomatch::RetrievalScores;

TEST (QueryDissimilarity, EveryEntryIsTheAllAgainstAllEntryOfItsPair)
{
  // Sheets flat and rolled (one class), a square and a longer sheet.
  std::vector<sampled_meshes::SampledMesh> shapes = sampled_meshes::threeSheets ();
  shapes.push_back (sampled_meshes::sample (laplacian_test::rolledSheet (3.0, 0.7, 1.0)));
  // One method of each kind of comparison: signatures matched (with and without the size cue),
  // spectral signatures, and descriptor distances.
  std::string error;
  for (const char *name : {"fps", "fps_area", "spectral_size", "shapedna", "d2", "area"})
  {
    pcl::isomatch::SignatureOptions options;
    options.signature.reference_points = 32;
    const pcl::isomatch::RetrievalMethod::Ptr method = pcl::isomatch::makeRetrievalMethod (name, options, error);
    ASSERT_TRUE (method) << error;
    std::vector<pcl::isomatch::ShapeDescriptor> all (shapes.size ());
    for (std::size_t s = 0; s < shapes.size (); ++s)
      ASSERT_TRUE (
          method->describe ({shapes[s].points, shapes[s].area, nullptr, shapes[s].mesh, nullptr}, all[s], error))
          << error;
    Eigen::MatrixXd all_pairs;
    ASSERT_TRUE (method->dissimilarityMatrix (all, 1, all_pairs, error)) << error;

    // Shapes 1 and 3 as queries against shapes 0 and 2, and 0 and 2 against 1, 2 and 3.
    const std::vector<std::vector<std::size_t>> splits[] = {{{1, 3}, {0, 2}}, {{0, 2}, {1, 2, 3}}};
    for (const auto &split : splits)
    {
      std::vector<pcl::isomatch::ShapeDescriptor> queries, gallery;
      for (const std::size_t q : split[0])
        queries.push_back (all[q]);
      for (const std::size_t g : split[1])
        gallery.push_back (all[g]);
      Eigen::MatrixXd cross;
      ASSERT_TRUE (method->queryDissimilarityMatrix (queries, gallery, 2, cross, error)) << error;
      ASSERT_EQ (cross.rows (), static_cast<Eigen::Index> (queries.size ()));
      ASSERT_EQ (cross.cols (), static_cast<Eigen::Index> (gallery.size ()));
      for (std::size_t q = 0; q < queries.size (); ++q)
        for (std::size_t g = 0; g < gallery.size (); ++g)
        {
          const double expected =
              all_pairs (static_cast<Eigen::Index> (split[0][q]), static_cast<Eigen::Index> (split[1][g]));
          EXPECT_NEAR (cross (static_cast<Eigen::Index> (q), static_cast<Eigen::Index> (g)), expected,
                       1e-9 * (1. + std::abs (expected)))
              << name << ": query " << split[0][q] << " vs " << split[1][g];
        }
    }
  }
}

TEST (EvaluateQueries, RanksTheWholeGalleryAgainstItsClassMembers)
{
  // Query 0 (a) ranks gallery 0 (a), 2 (b), 1 (a), 3 (b): ranks of its class 1 and 3. Query 1
  // (c) has no class member in the gallery and is left out; query 2 (b) ranks 3, 2 first.
  Eigen::MatrixXd d (3, 4);
  d << 0.1, 0.5, 0.2, 0.9, 0.3, 0.3, 0.3, 0.3, 0.8, 0.7, 0.2, 0.1;
  RetrievalScores scores;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::evaluateQueries (d, {"a", "c", "b"}, {"a", "a", "b", "b"}, scores, error)) << error;
  EXPECT_EQ (scores.evaluated_queries, 2);
  EXPECT_EQ (scores.excluded_queries, 1);
  EXPECT_DOUBLE_EQ (scores.nearest_neighbour, 1.0);
  EXPECT_DOUBLE_EQ (scores.first_tier, (0.5 + 1.0) / 2);
  EXPECT_DOUBLE_EQ (scores.second_tier, 1.0);
  EXPECT_DOUBLE_EQ (scores.p100, ((1.0 + 2.0 / 3.0) / 2 + 1.0) / 2);
  EXPECT_EQ (scores.per_class.at ("a").members, 2);
  EXPECT_EQ (scores.per_class.count ("c"), 0u);
  EXPECT_EQ (pcl::isomatch::rankGallery (d, 0), (std::vector<int>{0, 2, 1, 3}));
}

TEST (EvaluateQueries, RejectsBadInputWithOneLine)
{
  RetrievalScores scores;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::evaluateQueries (Eigen::MatrixXd::Zero (2, 3), {"a"}, {"a", "a", "b"}, scores, error));
  EXPECT_NE (error.find ("queries"), std::string::npos) << error;
  Eigen::MatrixXd with_nan = Eigen::MatrixXd::Zero (1, 2);
  with_nan (0, 1) = std::nan ("");
  EXPECT_FALSE (pcl::isomatch::evaluateQueries (with_nan, {"a"}, {"a", "b"}, scores, error));
  EXPECT_NE (error.find ("(0, 1)"), std::string::npos) << error;
  EXPECT_FALSE (pcl::isomatch::evaluateQueries (Eigen::MatrixXd::Zero (1, 2), {"c"}, {"a", "b"}, scores, error));
  EXPECT_EQ (error.find ('\n'), std::string::npos);
}
