#pragma once

#include <pcl_isomatch/retrieval/collection.h>
#include <pcl_isomatch/retrieval/retrieval_methods.h>
#include <pcl_isomatch/surface_loading.h>

#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Where the descriptor of one shape under one method is cached.
  *
  * `<cache_folder>/<method>/<shape name>-<key>.pcd`, the key a hash of everything the
  * descriptor depends on: the method's parameters, the surface options, and the source file's
  * size and modification time. A changed parameter or file therefore never reuses a stale
  * descriptor, and a re-run with the same ones recomputes nothing. Files are written atomically,
  * so an interrupted run leaves only complete descriptors behind.
  */
std::string
descriptorCachePath (const std::string &cache_folder, const RetrievalMethod &method,
                     const SurfaceLoadingOptions &surface, const CollectionEntry &entry);
} // namespace isomatch
} // namespace pcl
