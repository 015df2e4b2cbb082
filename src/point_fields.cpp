#include "point_fields.h"

#include <cstdint>
#include <cstring>

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
template <typename T>
float
loadAs (const std::uint8_t *bytes)
{
  T value;
  std::memcpy (&value, bytes, sizeof (T));
  return static_cast<float> (value);
}

// Size in bytes of one element of a numeric PCL datatype, 0 when unknown.
std::size_t
elementSize (std::uint8_t datatype)
{
  switch (datatype)
  {
  case pcl::PCLPointField::INT8:
  case pcl::PCLPointField::UINT8: return 1;
  case pcl::PCLPointField::INT16:
  case pcl::PCLPointField::UINT16: return 2;
  case pcl::PCLPointField::INT32:
  case pcl::PCLPointField::UINT32:
  case pcl::PCLPointField::FLOAT32: return 4;
  case pcl::PCLPointField::INT64:
  case pcl::PCLPointField::UINT64:
  case pcl::PCLPointField::FLOAT64: return 8;
  default: return 0;
  }
}

float
loadElement (const std::uint8_t *bytes, std::uint8_t datatype)
{
  switch (datatype)
  {
  case pcl::PCLPointField::INT8: return loadAs<std::int8_t> (bytes);
  case pcl::PCLPointField::UINT8: return loadAs<std::uint8_t> (bytes);
  case pcl::PCLPointField::INT16: return loadAs<std::int16_t> (bytes);
  case pcl::PCLPointField::UINT16: return loadAs<std::uint16_t> (bytes);
  case pcl::PCLPointField::INT32: return loadAs<std::int32_t> (bytes);
  case pcl::PCLPointField::UINT32: return loadAs<std::uint32_t> (bytes);
  case pcl::PCLPointField::INT64: return loadAs<std::int64_t> (bytes);
  case pcl::PCLPointField::UINT64: return loadAs<std::uint64_t> (bytes);
  case pcl::PCLPointField::FLOAT64: return loadAs<double> (bytes);
  default: return loadAs<float> (bytes);
  }
}

const pcl::PCLPointField *
findField (const pcl::PCLPointCloud2 &blob, const char *name)
{
  for (const auto &field : blob.fields)
    if (field.name == name)
      return &field;
  return nullptr;
}
} // namespace

bool
hasField (const pcl::PCLPointCloud2 &blob, const char *name)
{
  return findField (blob, name) != nullptr;
}

bool
readField (const pcl::PCLPointCloud2 &blob, const char *name, std::vector<float> &values)
{
  const pcl::PCLPointField *field = findField (blob, name);
  if (field == nullptr)
    return false;
  const std::size_t size = elementSize (field->datatype);
  if (size == 0)
    return false;
  const std::size_t width = blob.width, height = blob.height;
  if (width * height == 0)
  {
    values.clear ();
    return true;
  }
  const std::size_t last = (height - 1) * blob.row_step + (width - 1) * blob.point_step + field->offset + size;
  if (field->offset + size > blob.point_step || last > blob.data.size ())
    return false;
  values.resize (width * height);
  for (std::size_t row = 0; row < height; ++row)
    for (std::size_t column = 0; column < width; ++column)
      values[row * width + column] = loadElement (
          blob.data.data () + row * blob.row_step + column * blob.point_step + field->offset, field->datatype);
  return true;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
