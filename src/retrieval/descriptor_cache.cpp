#include <pcl_isomatch/retrieval/descriptor_cache.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace pcl
{
namespace isomatch
{
namespace
{
// 64-bit FNV-1a: stable across runs, platforms and standard libraries (std::hash is not).
std::uint64_t
fnv1a (const std::string &text)
{
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text)
  {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}
/** Smoothing only changes clouds, and is absent when 0, so that meshes and unsmoothed clouds keep
  * their keys whatever -smoothing says. */
std::string
smoothingKey (const SurfaceLoadingOptions &surface, const CollectionEntry &entry)
{
  if (!(surface.smoothing > 0.0) || readsAsMesh (entry.path))
    return "";
  char text[48];
  std::snprintf (text, sizeof (text), " smoothing=%.17g", surface.smoothing);
  return text;
}
} // namespace

std::string
descriptorCachePath (const std::string &cache_folder, const RetrievalMethod &method,
                     const SurfaceLoadingOptions &surface, const CollectionEntry &entry)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto size = fs::file_size (entry.path, ec);
  const auto modified = fs::last_write_time (entry.path, ec).time_since_epoch ().count ();
  const std::string identity = method.describeParameters () + "|samples=" + std::to_string (surface.samples) +
                               " seed=" + std::to_string (surface.seed) +
                               " normal_k=" + std::to_string (surface.normal_k) + smoothingKey (surface, entry) + "|" +
                               std::to_string (size) + ":" + std::to_string (modified);
  char key[17];
  std::snprintf (key, sizeof (key), "%016llx", static_cast<unsigned long long> (fnv1a (identity)));
  return (fs::path (cache_folder) / method.getName () / (entry.name + "-" + key + ".pcd")).string ();
}
} // namespace isomatch
} // namespace pcl
