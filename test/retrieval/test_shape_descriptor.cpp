// A retrieval method's descriptor: rows and global values apart, and the cache's layout of both.
#include <pcl_isomatch/retrieval/shape_descriptor.h>

#include <gtest/gtest.h>

#include <string>

namespace
{
using namespace pcl::isomatch;
} // namespace

TEST (ShapeDescriptor, StoredLayoutReadsBackRowsAndGlobalValues)
{
  ShapeDescriptor descriptor;
  descriptor.rows = RowMajorMatrixXf::Random (5, 3);
  descriptor.global.resize (2);
  descriptor.global << 7.f, 11.f;
  const RowMajorMatrixXf stored = storedDescriptor (descriptor);
  ASSERT_EQ (stored.rows (), 7);
  EXPECT_TRUE (stored.topRows (5) == descriptor.rows);
  // One row per global value: the value, then zeros (the layout fps_area's cache files have).
  EXPECT_EQ (stored (5, 0), 7.f);
  EXPECT_EQ (stored (6, 0), 11.f);
  EXPECT_TRUE (stored.bottomRightCorner (2, 2).isZero (0.f));

  ShapeDescriptor read;
  std::string error;
  ASSERT_TRUE (descriptorFromStored (stored, 2, read, error)) << error;
  EXPECT_TRUE (read.rows == descriptor.rows);
  EXPECT_TRUE (read.global == descriptor.global);
  ASSERT_TRUE (descriptorFromStored (stored, 0, read, error)) << error;
  EXPECT_TRUE (read.rows == stored);
  EXPECT_EQ (read.global.size (), 0);
}

TEST (ShapeDescriptor, StoredMatrixWithoutItsGlobalValuesIsRefused)
{
  ShapeDescriptor read;
  std::string error;
  // Rows only (another method's file): the last row is not a value followed by zeros.
  EXPECT_FALSE (descriptorFromStored (RowMajorMatrixXf::Ones (4, 3), 1, read, error));
  EXPECT_FALSE (error.empty ());
  EXPECT_EQ (error.find ('\n'), std::string::npos);
  // No row is left for the rows.
  EXPECT_FALSE (descriptorFromStored (RowMajorMatrixXf::Zero (1, 3), 1, read, error));
  EXPECT_FALSE (descriptorFromStored (RowMajorMatrixXf::Zero (2, 3), -1, read, error));
}
