#include <pcl_isomatch/retrieval/collection.h>
#include <pcl_isomatch/retrieval/collection_description.h>

#include "sampled_surfaces.h"
#include "temporary_folder.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <vector>

namespace it = pcl::isomatch::test;

namespace
{
// A square of side s in the plane z = 0 as two triangles: area s².
std::string
squareOff (double side)
{
  const std::string s = std::to_string (side);
  return "OFF\n4 2 0\n0 0 0\n" + s + " 0 0\n" + s + " " + s + " 0\n0 " + s + " 0\n3 0 1 2\n3 0 2 3\n";
}

/** Squares of side 1 and \a side as the meshes square0.off and square1.off of folder/shapes,
  * listed. */
std::vector<pcl::isomatch::CollectionEntry>
squareCollection (const std::filesystem::path &folder, double side)
{
  std::filesystem::create_directories (folder / "shapes");
  it::writeFile (folder / "shapes" / "square0.off", squareOff (1.0));
  it::writeFile (folder / "shapes" / "square1.off", squareOff (side));
  std::vector<pcl::isomatch::CollectionEntry> entries;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::listCollection ((folder / "shapes").string (), "", entries, error)) << error;
  return entries;
}

bool
sameBits (const pcl::isomatch::RowMajorMatrixXf &a, const pcl::isomatch::RowMajorMatrixXf &b)
{
  // memcmp must not be given the null data of an empty matrix, even for 0 bytes.
  return a.rows () == b.rows () && a.cols () == b.cols () &&
         (a.size () == 0 ||
          std::memcmp (a.data (), b.data (), sizeof (float) * static_cast<std::size_t> (a.size ())) == 0);
}

bool
sameBits (const pcl::isomatch::ShapeDescriptor &a, const pcl::isomatch::ShapeDescriptor &b)
{
  return sameBits (a.rows, b.rows) && sameBits (a.global, b.global);
}

pcl::isomatch::RetrievalMethod::Ptr
method (const std::string &name, const pcl::isomatch::SignatureOptions &options)
{
  std::string error;
  const auto made = pcl::isomatch::makeRetrievalMethod (name, options, error);
  EXPECT_TRUE (made) << error;
  return made;
}
} // namespace

// fps and fps_area describe a shape with one signature, g2fps and hamza03 with one GDM: with a
// record of what was computed, the second method of each pair takes it from the first (a record
// altered in between alters its descriptor), with the same bits as when it computes its own.
TEST (DescribeCollection, MethodsBuiltOnOneSignatureComputeItOnce)
{
  pcl::isomatch::SignatureOptions options;
  options.signature.reference_points = 32;
  const pcl::isomatch::ShapeSurface alone{sampled_surfaces::sampleSphere (3000, 5), 4 * M_PI, nullptr, nullptr,
                                          nullptr};
  for (const auto &[first_name, second_name] : {std::pair ("fps", "fps_area"), std::pair ("g2fps", "hamza03")})
  {
    const auto first = method (first_name, options), second = method (second_name, options);
    ASSERT_TRUE (first && second);
    pcl::isomatch::ShapeSurface shared = alone;
    shared.computed = std::make_shared<pcl::isomatch::ComputedSignatures> ();
    pcl::isomatch::ShapeDescriptor first_descriptor, from_record, own, from_altered_record;
    std::string error;
    ASSERT_TRUE (first->describe (shared, first_descriptor, error)) << first_name << ": " << error;
    ASSERT_TRUE (second->describe (shared, from_record, error)) << second_name << ": " << error;
    EXPECT_EQ (shared.computed->size (), 1u) << second_name;
    ASSERT_TRUE (second->describe (alone, own, error)) << second_name << ": " << error;
    EXPECT_TRUE (sameBits (from_record, own)) << second_name;
    if (second_name == std::string ("fps_area"))
    {
      EXPECT_TRUE (sameBits (own.rows, first_descriptor.rows)); // the signature, with the area beside it
      ASSERT_EQ (own.global.size (), 1);
      EXPECT_FLOAT_EQ (own.global (0), 4 * M_PI);
    }

    for (auto &recorded : *shared.computed)
    {
      recorded.second.signature.array () += 1.f;
      recorded.second.gdm.array () += recorded.second.gdm.maxCoeff ();
    }
    ASSERT_TRUE (second->describe (shared, from_altered_record, error)) << second_name << ": " << error;
    EXPECT_FALSE (sameBits (from_altered_record, own)) << second_name << " computed its own signature";
  }
}

// describeCollection shares signatures between its methods: its descriptors are those of runs
// with one method each.
TEST (DescribeCollection, SharedSignaturesGiveEachMethodsOwnDescriptors)
{
  const auto folder = it::temporaryFolder ("describe_collection_shared");
  const std::vector<pcl::isomatch::CollectionEntry> entries = squareCollection (folder, 2.0);
  ASSERT_EQ (entries.size (), 2u);
  std::string error;
  pcl::isomatch::SignatureOptions options;
  options.surface.samples = 600;
  options.signature.reference_points = 16;
  const auto fps_area = method ("fps_area", options), fps = method ("fps", options);
  ASSERT_TRUE (fps_area && fps);

  pcl::isomatch::CollectionDescriptors both, fps_alone, fps_area_alone;
  ASSERT_TRUE (pcl::isomatch::describeCollection (entries, {fps_area, fps}, options, (folder / "both").string (), 1, {},
                                                  {}, both, error))
      << error;
  EXPECT_EQ (both.computed, 4u);
  ASSERT_TRUE (pcl::isomatch::describeCollection (entries, {fps}, options, (folder / "fps").string (), 1, {}, {},
                                                  fps_alone, error))
      << error;
  ASSERT_TRUE (pcl::isomatch::describeCollection (entries, {fps_area}, options, (folder / "fps_area").string (), 1, {},
                                                  {}, fps_area_alone, error))
      << error;
  for (std::size_t s = 0; s < entries.size (); ++s)
  {
    EXPECT_TRUE (sameBits (both.descriptors[0][s], fps_area_alone.descriptors[0][s])) << "shape " << s;
    EXPECT_TRUE (sameBits (both.descriptors[1][s], fps_alone.descriptors[0][s])) << "shape " << s;
  }
}

// A mesh's own area, not an estimate from its samples, reaches the methods that compare sizes,
// for descriptors computed now and for those read back from the cache.
TEST (DescribeCollection, MeshAreasReachTheSizeMethods)
{
  const auto folder = it::temporaryFolder ("describe_collection_area");
  const std::vector<pcl::isomatch::CollectionEntry> entries = squareCollection (folder, 3.0);
  ASSERT_EQ (entries.size (), 2u);
  std::string error;
  pcl::isomatch::SignatureOptions options;
  options.surface.samples = 500;
  options.signature.reference_points = 16;
  const auto area = pcl::isomatch::makeRetrievalMethod ("area", options, error);
  const auto fps_area = pcl::isomatch::makeRetrievalMethod ("fps_area", options, error);
  ASSERT_TRUE (area && fps_area) << error;

  // The second run reads every descriptor from the cache, fps_area's area apart from its rows.
  for (const std::size_t expected_computed : {4u, 0u})
  {
    pcl::isomatch::CollectionDescriptors result;
    ASSERT_TRUE (pcl::isomatch::describeCollection (entries, {area, fps_area}, options, (folder / "cache").string (), 1,
                                                    {}, {}, result, error))
        << error;
    EXPECT_EQ (result.computed, expected_computed);
    ASSERT_EQ (result.descriptors.size (), 2u);
    ASSERT_EQ (result.descriptors[0].size (), 2u);
    EXPECT_EQ (result.descriptors[0][0].rows (0, 0), 1.f);
    EXPECT_EQ (result.descriptors[0][1].rows (0, 0), 9.f);
    for (std::size_t s = 0; s < 2; ++s)
    {
      const pcl::isomatch::ShapeDescriptor &described = result.descriptors[1][s];
      EXPECT_EQ (described.rows.rows (), 16);
      ASSERT_EQ (described.global.size (), 1);
      EXPECT_EQ (described.global (0), result.descriptors[0][s].rows (0, 0));
    }
  }
}
