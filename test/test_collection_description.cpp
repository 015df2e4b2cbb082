#include <pcl_isomatch/collection.h>
#include <pcl_isomatch/collection_description.h>

#include "temporary_folder.h"

#include <gtest/gtest.h>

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
} // namespace

// A mesh's own area, not an estimate from its samples, reaches the methods that compare sizes,
// for descriptors computed now and for those read back from the cache.
TEST (DescribeCollection, MeshAreasReachTheSizeMethods)
{
  const auto folder = it::temporaryFolder ("describe_collection_area");
  std::filesystem::create_directories (folder / "shapes");
  it::writeFile (folder / "shapes" / "square0.off", squareOff (1.0));
  it::writeFile (folder / "shapes" / "square1.off", squareOff (3.0));
  std::vector<pcl::isomatch::CollectionEntry> entries;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::listCollection ((folder / "shapes").string (), "", entries, error)) << error;
  pcl::isomatch::SignatureOptions options;
  options.surface.samples = 500;
  const auto area = pcl::isomatch::makeRetrievalMethod ("area", options, error);
  ASSERT_TRUE (area) << error;

  for (const std::size_t expected_computed : {2u, 0u})
  {
    pcl::isomatch::CollectionDescriptors result;
    ASSERT_TRUE (pcl::isomatch::describeCollection (entries, {area}, options, (folder / "cache").string (), 1, {}, {},
                                                    result, error))
        << error;
    EXPECT_EQ (result.computed, expected_computed);
    ASSERT_EQ (result.descriptors.size (), 1u);
    ASSERT_EQ (result.descriptors[0].size (), 2u);
    EXPECT_EQ (result.descriptors[0][0] (0, 0), 1.f);
    EXPECT_EQ (result.descriptors[0][1] (0, 0), 9.f);
  }
}
