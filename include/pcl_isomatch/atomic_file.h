#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Write a file so that readers see either the old file or the complete new one.
  *
  * \a write_to is called with a temporary path in the same folder as \a path
  * (`<path>.tmp.<process id>.<random>`); when it returns true the temporary file is flushed to
  * disk and renamed over \a path, otherwise it is removed. A run that fails or is killed midway
  * therefore never leaves a half-written \a path nor replaces a good one; what a killed run can
  * leave is its temporary file, which removeStaleTemporaries clears.
  * \param[in] path the destination
  * \param[in] write_to writes the content to the path it is given, returns success
  * \param[out] error one line saying what failed, set when false is returned
  */
bool
writeFileAtomically (const std::string &path, const std::function<bool (const std::string &temporary_path)> &write_to,
                     std::string &error);

/** \brief Write \a text as the whole content of \a path, atomically (writeFileAtomically).
  * \param[in] path the destination
  * \param[in] text the bytes to write
  * \param[out] error one line saying what failed, set when false is returned
  */
bool
writeTextFileAtomically (const std::string &path, const std::string &text, std::string &error);

/** \brief Remove the temporary files that writeFileAtomically left in \a folder in processes
  * that no longer run (killed midway, e.g. by SIGKILL or a power cut).
  *
  * Temporaries of running processes, such as another run writing to the same folder, are kept.
  * \param[in] folder the folder to clean (not its subfolders); a missing folder has nothing to clean
  * \return the number of files removed
  */
std::size_t
removeStaleTemporaries (const std::string &folder);
} // namespace isomatch
} // namespace pcl
