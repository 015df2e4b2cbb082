#include <pcl_isomatch/retrieval/collection.h>

#include "temporary_folder.h"

#include <gtest/gtest.h>

namespace it = pcl::isomatch::test;

TEST (Collection, ListsShapesGroupedByClassInNumericOrder)
{
  const auto folder = it::temporaryFolder ("collection_order");
  for (const char *name : {"cat10.ply", "cat2.off", "dog0.obj", "cat0.pcd", "notes.txt", "README"})
    it::writeFile (folder / name, "x");
  std::filesystem::create_directories (folder / "sub.ply");
  std::vector<pcl::isomatch::CollectionEntry> entries;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::listCollection (folder.string (), "", entries, error)) << error;
  ASSERT_EQ (entries.size (), 4u);
  EXPECT_EQ (entries[0].name, "cat0");
  EXPECT_EQ (entries[1].name, "cat2");
  EXPECT_EQ (entries[2].name, "cat10");
  EXPECT_EQ (entries[3].name, "dog0");
  EXPECT_EQ (entries[2].label, "cat");
  EXPECT_EQ (entries[3].label, "dog");
}

TEST (Collection, LabelsFileOverridesFileNames)
{
  const auto folder = it::temporaryFolder ("collection_labels");
  it::writeFile (folder / "a1.ply", "x");
  it::writeFile (folder / "b1.ply", "x");
  const auto labels = it::writeFile (folder / "labels.csv", "name,class\na1,round\nb1 , round\n");
  std::vector<pcl::isomatch::CollectionEntry> entries;
  std::string error;
  ASSERT_TRUE (pcl::isomatch::listCollection (folder.string (), labels, entries, error)) << error;
  ASSERT_EQ (entries.size (), 2u);
  EXPECT_EQ (entries[0].label, "round");
  EXPECT_EQ (entries[1].label, "round");
}

TEST (Collection, BadInputIsOneClearLine)
{
  const auto folder = it::temporaryFolder ("collection_errors");
  std::vector<pcl::isomatch::CollectionEntry> entries;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::listCollection ((folder / "missing").string (), "", entries, error));
  EXPECT_NE (error.find ("missing"), std::string::npos);
  EXPECT_FALSE (pcl::isomatch::listCollection (folder.string (), "", entries, error));
  EXPECT_NE (error.find ("holds no"), std::string::npos);

  it::writeFile (folder / "a1.ply", "x");
  const auto partial = it::writeFile (folder / "partial.csv", "b1,round\n");
  EXPECT_FALSE (pcl::isomatch::listCollection (folder.string (), partial, entries, error));
  EXPECT_NE (error.find ("a1"), std::string::npos) << error;
  const auto malformed = it::writeFile (folder / "malformed.csv", "a1 round\n");
  EXPECT_FALSE (pcl::isomatch::listCollection (folder.string (), malformed, entries, error));
  EXPECT_NE (error.find ("line 1"), std::string::npos) << error;
  EXPECT_TRUE (entries.empty ());
}
