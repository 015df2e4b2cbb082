#include <pcl_isomatch/detail/huge_pages.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
// PCL_ISOMATCH_HUGE_PAGES=0 turns the advice off, for a system that must not use huge pages and
// for the benchmark that measures what the advice buys.
bool
adviceWanted ()
{
  static const bool wanted = [] {
    const char *setting = std::getenv ("PCL_ISOMATCH_HUGE_PAGES");
    return setting == nullptr || std::strcmp (setting, "0") != 0;
  }();
  return wanted;
}
} // namespace

void
adviseHugePages (const void *data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!adviceWanted ())
    return;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t> (data) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t> (data) + bytes) & ~(kHugePage - 1);
  // Only advice: a kernel without transparent huge pages refuses it, and small pages serve.
  if (end > begin)
    madvise (reinterpret_cast<void *> (begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
