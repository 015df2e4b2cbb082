#include <pcl_isomatch/retrieval/descriptor_cache.h>
#include <pcl_isomatch/retrieval/retrieval_report.h>

#include "sampled_surfaces.h"
#include "temporary_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace it = pcl::isomatch::test;

namespace
{
std::string
readAll (const std::filesystem::path &path)
{
  std::ifstream in (path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf ();
  return text.str ();
}

pcl::isomatch::MethodScores
perfectScores ()
{
  const std::vector<std::string> labels = {"a", "a", "b", "b"};
  Eigen::MatrixXd d (4, 4);
  d << 0, 1, 5, 5, 1, 0, 5, 5, 5, 5, 0, 1, 5, 5, 1, 0;
  pcl::isomatch::MethodScores method{"fps", "Our method FPS", {}};
  std::string error;
  EXPECT_TRUE (pcl::isomatch::evaluateRetrieval (d, labels, method.scores, error)) << error;
  return method;
}

std::uint32_t
bigEndian (const std::string &bytes, std::size_t at)
{
  return (static_cast<std::uint32_t> (static_cast<unsigned char> (bytes[at])) << 24) |
         (static_cast<std::uint32_t> (static_cast<unsigned char> (bytes[at + 1])) << 16) |
         (static_cast<std::uint32_t> (static_cast<unsigned char> (bytes[at + 2])) << 8) |
         static_cast<std::uint32_t> (static_cast<unsigned char> (bytes[at + 3]));
}
} // namespace

TEST (RetrievalReport, MetricsAndPerClassCSV)
{
  const auto folder = it::temporaryFolder ("report_csv");
  std::string error;
  ASSERT_TRUE (pcl::isomatch::saveMetricsCSV ((folder / "metrics.csv").string (), {perfectScores ()}, error));
  EXPECT_EQ (readAll (folder / "metrics.csv"), "method,NN,FT,ST,P50,P100\nfps,100.0,100.0,100.0,100.0,100.0\n");
  ASSERT_TRUE (pcl::isomatch::savePerClassCSV ((folder / "per_class.csv").string (), {perfectScores ()}, error));
  EXPECT_EQ (readAll (folder / "per_class.csv"),
             "method,class,members,NN,FT,ST,P50,P100\nfps,a,2,100.0,100.0,100.0,100.0,100.0\n"
             "fps,b,2,100.0,100.0,100.0,100.0,100.0\n");
}

TEST (RetrievalReport, MatrixImageIsAPNGOfTheRightSize)
{
  const auto folder = it::temporaryFolder ("report_png");
  Eigen::MatrixXd d = Eigen::MatrixXd::Random (5, 5).cwiseAbs ();
  std::string error;
  const auto path = folder / "m.png";
  ASSERT_TRUE (pcl::isomatch::saveDissimilarityImage (path.string (), d, {"a", "a", "b", "b", "c"}, 7, error)) << error;
  const std::string png = readAll (path);
  ASSERT_GT (png.size (), 24u);
  EXPECT_EQ (png.substr (1, 3), "PNG");
  EXPECT_EQ (bigEndian (png, 16), 35u); // IHDR width
  EXPECT_EQ (bigEndian (png, 20), 35u); // IHDR height
  EXPECT_FALSE (pcl::isomatch::saveDissimilarityImage (path.string (), d, {"a"}, 7, error));
}

TEST (RetrievalReport, PrecisionRecallPlotHasOneCurvePerMethod)
{
  const auto folder = it::temporaryFolder ("report_svg");
  auto other = perfectScores ();
  other.name = "us";
  other.title = "Our method US";
  std::string error;
  ASSERT_TRUE (pcl::isomatch::savePrecisionRecallSVG ((folder / "pr.svg").string (), {perfectScores (), other}, error));
  const std::string svg = readAll (folder / "pr.svg");
  std::size_t curves = 0;
  for (std::size_t at = svg.find ("<polyline"); at != std::string::npos; at = svg.find ("<polyline", at + 1))
    ++curves;
  EXPECT_EQ (curves, 2u);
  EXPECT_NE (svg.find ("Our method US"), std::string::npos);
}

TEST (DescriptorCache, KeyChangesWithParametersAndSource)
{
  const auto folder = it::temporaryFolder ("cache_key");
  pcl::isomatch::CollectionEntry entry{it::writeFile (folder / "cat0.ply", "one"), "cat0", "cat"};
  pcl::isomatch::SignatureOptions options;
  std::string error;
  const auto fps = pcl::isomatch::makeRetrievalMethod ("fps", options, error);
  options.signature.reference_points = 128;
  const auto fps128 = pcl::isomatch::makeRetrievalMethod ("fps", options, error);
  ASSERT_TRUE (fps && fps128);
  const auto cache = (folder / "cache").string ();
  const std::string base = pcl::isomatch::descriptorCachePath (cache, *fps, options.surface, entry);
  EXPECT_EQ (base, pcl::isomatch::descriptorCachePath (cache, *fps, options.surface, entry));
  EXPECT_NE (base.find ("fps"), std::string::npos);
  EXPECT_NE (base, pcl::isomatch::descriptorCachePath (cache, *fps128, options.surface, entry));
  auto surface = options.surface;
  surface.samples = 1000;
  EXPECT_NE (base, pcl::isomatch::descriptorCachePath (cache, *fps, surface, entry));
  it::writeFile (folder / "cat0.ply", "changed content");
  EXPECT_NE (base, pcl::isomatch::descriptorCachePath (cache, *fps, options.surface, entry));
}

TEST (RetrievalMethods, UnknownNameListsTheKnownOnes)
{
  std::string error;
  EXPECT_EQ (pcl::isomatch::makeRetrievalMethod ("blossom", {}, error), nullptr);
  EXPECT_NE (error.find ("fps,us"), std::string::npos) << error;
  for (const auto &name : pcl::isomatch::retrievalMethodNames ())
    EXPECT_NE (pcl::isomatch::makeRetrievalMethod (name, {}, error), nullptr) << name;
}

// fps_area is fps plus 2 × N × |ln (√A₁ / √A₂)|; area is that log size ratio alone. A sphere
// and the same sphere twice as large: ln 2 apart in size, identical signatures.
TEST (RetrievalMethods, AreaMethodsAddTheLogSizeRatio)
{
  pcl::isomatch::SignatureOptions options;
  options.signature.reference_points = 16;
  const auto sphere = sampled_surfaces::sampleSphere (3000, 10);
  const pcl::PointCloud<pcl::PointNormal>::Ptr twice (new pcl::PointCloud<pcl::PointNormal> (*sphere));
  for (auto &p : *twice)
    p.getVector3fMap () *= 2.f;
  std::string error;
  const auto fps = pcl::isomatch::makeRetrievalMethod ("fps", options, error);
  const auto fps_area = pcl::isomatch::makeRetrievalMethod ("fps_area", options, error);
  const auto area = pcl::isomatch::makeRetrievalMethod ("area", options, error);
  ASSERT_TRUE (fps && fps_area && area) << error;
  EXPECT_NE (fps->describeParameters (), fps_area->describeParameters ());

  const pcl::isomatch::ShapeSurface once{sphere, 0.0, nullptr, nullptr, nullptr},
      doubled{twice, 0.0, nullptr, nullptr, nullptr};
  std::vector<pcl::isomatch::ShapeDescriptor> plain (2), with_area (2), areas (2);
  ASSERT_TRUE (fps->describe (once, plain[0], error) && fps->describe (doubled, plain[1], error)) << error;
  ASSERT_TRUE (fps_area->describe (once, with_area[0], error) && fps_area->describe (doubled, with_area[1], error))
      << error;
  ASSERT_TRUE (area->describe (once, areas[0], error) && area->describe (doubled, areas[1], error)) << error;
  ASSERT_EQ (with_area[0].rows.rows (), 16);
  EXPECT_TRUE (with_area[0].rows == plain[0].rows);
  ASSERT_EQ (with_area[0].global.size (), 1);
  ASSERT_EQ (with_area[1].global.size (), 1);
  EXPECT_EQ (plain[0].global.size (), 0);
  EXPECT_FLOAT_EQ (with_area[1].global (0), 4.f * with_area[0].global (0));

  Eigen::MatrixXd d_plain, d_area, d_size;
  ASSERT_TRUE (fps->dissimilarityMatrix (plain, 1, d_plain, error)) << error;
  ASSERT_TRUE (fps_area->dissimilarityMatrix (with_area, 1, d_area, error)) << error;
  ASSERT_TRUE (area->dissimilarityMatrix (areas, 1, d_size, error)) << error;
  EXPECT_NEAR (d_size (0, 1), std::log (2.0), 1e-5);
  EXPECT_NEAR (d_area (0, 1) - d_plain (0, 1), 2 * 16 * std::log (2.0), 1e-4);
  EXPECT_EQ (d_area (0, 1), d_area (1, 0));
  EXPECT_EQ (d_area (0, 0), 0.0);
  // Descriptors without their area are refused with one line.
  EXPECT_FALSE (fps_area->dissimilarityMatrix (plain, 1, d_area, error));
  EXPECT_NE (error.find ("surface area"), std::string::npos) << error;
}

// Points sampled from a mesh come with the mesh's own area, which replaces the estimate: a unit
// sphere's points said to come from a mesh of area 10 are described by 10, not by about 4π.
TEST (RetrievalMethods, AreaMethodsTakeAMeshsOwnArea)
{
  pcl::isomatch::SignatureOptions options;
  options.signature.reference_points = 16;
  const auto sphere = sampled_surfaces::sampleSphere (3000, 10);
  std::string error;
  const auto fps_area = pcl::isomatch::makeRetrievalMethod ("fps_area", options, error);
  const auto area = pcl::isomatch::makeRetrievalMethod ("area", options, error);
  ASSERT_TRUE (fps_area && area) << error;
  pcl::isomatch::ShapeDescriptor estimated, from_mesh, with_area;
  const pcl::isomatch::ShapeSurface cloud{sphere, 0.0, nullptr, nullptr, nullptr},
      mesh_of_area_10{sphere, 10.0, nullptr, nullptr, nullptr};
  ASSERT_TRUE (area->describe (cloud, estimated, error)) << error;
  ASSERT_TRUE (area->describe (mesh_of_area_10, from_mesh, error)) << error;
  ASSERT_TRUE (fps_area->describe (mesh_of_area_10, with_area, error)) << error;
  EXPECT_NEAR (estimated.rows (0, 0), 4.0 * M_PI, 0.1 * 4.0 * M_PI);
  EXPECT_EQ (from_mesh.rows (0, 0), 10.f);
  ASSERT_EQ (with_area.global.size (), 1);
  EXPECT_EQ (with_area.global (0), 10.f);
}
