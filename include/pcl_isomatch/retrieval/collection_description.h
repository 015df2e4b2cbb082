#pragma once

#include <pcl_isomatch/retrieval/collection.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>
#include <pcl_isomatch/signature_options.h>

#include <functional>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The descriptors of a collection under several methods. */
struct CollectionDescriptors
{
  std::vector<std::vector<ShapeDescriptor>> descriptors; ///< [method][shape]
  /** Per method, summed over the shapes it computed; a method that took a signature an earlier
    * one computed for the shape (ShapeSurface::computed) counts only its own part. */
  std::vector<double> describe_seconds;
  std::size_t computed = 0; ///< descriptors computed in this run
  std::size_t cached = 0;   ///< descriptors read from the cache
  bool interrupted = false; ///< true when the run stopped early
};

/** \brief Describe every shape with every method, reading and filling the on-disk cache.
  *
  * Shapes are processed in parallel (\a threads, 0 = all cores), each surface loaded once and
  * only when some method has no cached descriptor for it; methods built on one signature share
  * it (ShapeSurface::computed), so it is computed once per shape. Each new descriptor is written to the
  * cache as soon as it exists, atomically, so a run that is stopped or killed resumes where it
  * stopped; temporary files a killed run left in the cache are removed first. A cached file that
  * does not read as a descriptor (e.g. damaged on disk) is computed again and replaced.
  * \param[in] entries the shapes
  * \param[in] methods the methods
  * \param[in] options how surfaces are loaded
  * \param[in] cache_folder the cache root (see descriptorCachePath)
  * \param[in] threads the number of threads, 0 for all cores
  * \param[in] progress called after each shape with (shapes done, shapes in all); may be empty
  * \param[in] interrupted asked before each shape and each descriptor; once it returns true, no
  * new work starts, the descriptors being computed are finished and cached, and false is
  * returned with an error saying so. May be empty.
  * \param[out] result the descriptors
  * \param[out] error one line naming the shape that failed and why, or saying that the run was
  * interrupted and how far it got
  */
bool
describeCollection (const std::vector<CollectionEntry> &entries, const std::vector<RetrievalMethod::Ptr> &methods,
                    const SignatureOptions &options, const std::string &cache_folder, int threads,
                    const std::function<void (std::size_t, std::size_t)> &progress,
                    const std::function<bool ()> &interrupted, CollectionDescriptors &result, std::string &error);
} // namespace isomatch
} // namespace pcl
