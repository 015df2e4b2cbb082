#pragma once

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief One shape of a retrieval collection. */
struct CollectionEntry
{
  std::string path;  ///< the mesh or cloud file
  std::string name;  ///< the file stem, e.g. "michael12"
  std::string label; ///< the class: the stem without trailing digits, or from a labels file
};

/** \brief The shapes of a collection folder, grouped by class.
  *
  * Every .ply, .obj, .off and .pcd file directly inside \a folder is a shape. The class is the
  * file name without its trailing digits ("michael12.ply" → "michael") unless \a labels_file
  * (a CSV of `name,class` lines; a header line `name,class` is allowed) names it. Entries are
  * sorted by class, then by the number in the name (cat2 before cat10), then by name, so the
  * order — and with it every matrix and image — does not depend on the file system.
  * \param[in] folder the collection folder
  * \param[in] labels_file an optional labels CSV ("" for none)
  * \param[out] entries the shapes
  * \param[out] error one line: what is wrong, which file, what to do
  * \return false when the folder is missing or holds no shape, or the labels file is bad
  */
bool
listCollection (const std::string &folder, const std::string &labels_file, std::vector<CollectionEntry> &entries,
                std::string &error);
} // namespace isomatch
} // namespace pcl
