#pragma once

#include <cstddef>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** Asks the kernel to back the whole 2 MiB pages within [data, data + bytes) by transparent huge
  * pages when they are first touched (Linux; elsewhere, or when the kernel refuses, nothing
  * happens). A large buffer then costs one page fault per 2 MiB instead of one per 4 KiB: on
  * virtual machines, where a fault is expensive, those faults cost more than the work on the
  * buffer. Call it before the buffer's first use; the contents are not changed. The environment
  * variable PCL_ISOMATCH_HUGE_PAGES=0 turns the advice off. */
void
adviseHugePages (const void *data, std::size_t bytes);

/** Room for \a size elements in \a v, advised to use huge pages before it is touched; when v
  * has to grow, its elements are dropped (it is meant for buffers about to be filled). */
template <typename T>
void
reserveOnHugePages (std::vector<T> &v, std::size_t size)
{
  if (v.capacity () < size)
  {
    std::vector<T> ().swap (v);
    v.reserve (size);
    adviseHugePages (v.data (), v.capacity () * sizeof (T));
  }
}

/** v.assign (size, value), with v's storage advised to use huge pages before it is touched. */
template <typename T>
void
assignOnHugePages (std::vector<T> &v, std::size_t size, const T &value)
{
  reserveOnHugePages (v, size);
  v.assign (size, value);
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
