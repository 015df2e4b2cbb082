#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/retrieval/collection_description.h>
#include <pcl_isomatch/retrieval/descriptor_cache.h>

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <omp.h>

#include <atomic>
#include <filesystem>

namespace pcl
{
namespace isomatch
{
bool
describeCollection (const std::vector<CollectionEntry> &entries, const std::vector<RetrievalMethod::Ptr> &methods,
                    const SignatureOptions &options, const std::string &cache_folder, int threads,
                    const std::function<void (std::size_t, std::size_t)> &progress,
                    const std::function<bool ()> &interrupted, CollectionDescriptors &result, std::string &error)
{
  namespace fs = std::filesystem;
  result = CollectionDescriptors ();
  result.descriptors.assign (methods.size (), std::vector<ShapeDescriptor> (entries.size ()));
  result.describe_seconds.assign (methods.size (), 0.0);
  for (const auto &method : methods)
  {
    const fs::path folder = fs::path (cache_folder) / method->getName ();
    std::error_code ec;
    fs::create_directories (folder, ec);
    if (ec)
    {
      error =
          "cannot create the cache folder '" + folder.string () + "': " + ec.message () + "; choose a writable OUT_DIR";
      return false;
    }
    if (const std::size_t removed = removeStaleTemporaries (folder.string ()))
      PCL_WARN ("[pcl::isomatch::describeCollection] Removed %zu temporary files an earlier, "
                "killed run left in '%s'.\n",
                removed, folder.string ().c_str ());
  }

  // Each shape loads its surface with one thread; the shapes share the cores.
  SignatureOptions per_shape = options;
  per_shape.surface.threads = 1;
  const auto stop_requested = [&interrupted] { return interrupted && interrupted (); };
  std::size_t done = 0;
  // Read outside the critical section by every thread, so atomic.
  std::atomic<bool> failed (false), stopped (false);
#pragma omp parallel for num_threads(threads > 0 ? threads : omp_get_num_procs()) schedule(dynamic, 1)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t> (entries.size ()); ++s)
  {
    const CollectionEntry &entry = entries[static_cast<std::size_t> (s)];
    // Loaded when the first method needs it, then shared by the others.
    ShapeSurface surface;
    std::string shape_error;
    std::size_t computed = 0, cached = 0;
    bool complete = true;
    std::vector<double> seconds (methods.size (), 0.0);
    for (std::size_t m = 0; m < methods.size () && shape_error.empty (); ++m)
    {
      if (failed)
      {
        complete = false;
        break;
      }
      if (stopped || stop_requested ())
      {
        stopped = true;
        complete = false;
        break;
      }
      ShapeDescriptor &descriptor = result.descriptors[m][static_cast<std::size_t> (s)];
      const std::string path = descriptorCachePath (cache_folder, *methods[m], per_shape.surface, entry);
      std::string cache_error;
      RowMajorMatrixXf stored;
      if (fs::exists (path) && loadDescriptor (path, stored, cache_error) &&
          descriptorFromStored (stored, methods[m]->getGlobalValueCount (), descriptor, cache_error))
      {
        ++cached;
        continue;
      }
      pcl::console::TicToc timer;
      timer.tic ();
      if (!surface.points)
      {
        pcl::PointCloud<pcl::PointNormal>::Ptr points (new pcl::PointCloud<pcl::PointNormal>);
        SurfaceLoadingReport loading;
        if (!loadSurface (entry.path, per_shape.surface, *points, shape_error, &loading))
          break;
        surface = {points, loading.mesh_area, std::make_shared<ComputedSignatures> (), loading.mesh,
                   std::make_shared<ComputedEigenpairs> ()};
      }
      if (!methods[m]->describe (surface, descriptor, shape_error))
      {
        shape_error = methods[m]->getName () + " cannot describe '" + entry.path + "': " + shape_error;
        break;
      }
      if (!saveSignature (path, storedDescriptor (descriptor), shape_error))
        break;
      seconds[m] = timer.toc () / 1000.0;
      ++computed;
    }
#pragma omp critical(pcl_isomatch_describe_collection)
    {
      if (!shape_error.empty () && !failed)
      {
        failed = true;
        error = shape_error;
      }
      result.computed += computed;
      result.cached += cached;
      for (std::size_t m = 0; m < methods.size (); ++m)
        result.describe_seconds[m] += seconds[m];
      if (complete && shape_error.empty ())
      {
        ++done;
        if (progress)
          progress (done, entries.size ());
      }
    }
  }
  if (failed)
    return false;
  if (stopped)
  {
    result.interrupted = true;
    error = "interrupted after " + std::to_string (done) + " of " + std::to_string (entries.size ()) + " shapes; the " +
            std::to_string (result.computed + result.cached) + " descriptors done are in the cache '" + cache_folder +
            "', run again to resume";
    return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
