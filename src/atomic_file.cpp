#include <pcl_isomatch/atomic_file.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

namespace pcl
{
namespace isomatch
{
namespace
{
const char *const kTemporaryMarker = ".tmp.";

std::string
temporaryPathBeside (const std::filesystem::path &destination)
{
  // Same folder as the destination, so the final rename never crosses file systems. The process
  // id tells removeStaleTemporaries whether the writer still runs.
  std::random_device entropy;
  const std::string suffix =
      kTemporaryMarker + std::to_string (::getpid ()) + "." + std::to_string (entropy () % 1000000u);
  return destination.string () + suffix;
}

// Flushes the file's data to the disk, so the rename never publishes a file the kernel has not
// written yet (after a power cut the destination would be empty).
bool
syncToDisk (const std::string &path)
{
  const int descriptor = ::open (path.c_str (), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0)
    return false;
  const bool synced = ::fsync (descriptor) == 0;
  return ::close (descriptor) == 0 && synced;
}

// The process id in a name made by temporaryPathBeside, or 0 when the name is not one.
pid_t
writerOf (const std::string &name)
{
  const std::size_t marker = name.rfind (kTemporaryMarker);
  if (marker == std::string::npos || marker == 0)
    return 0;
  const std::string rest = name.substr (marker + std::strlen (kTemporaryMarker));
  const std::size_t dot = rest.find ('.');
  if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size () ||
      rest.find_first_not_of ("0123456789.") != std::string::npos || rest.find ('.', dot + 1) != std::string::npos ||
      dot > 9)
    return 0;
  return static_cast<pid_t> (std::stol (rest.substr (0, dot)));
}
} // namespace

bool
writeFileAtomically (const std::string &path, const std::function<bool (const std::string &)> &write_to,
                     std::string &error)
{
  namespace fs = std::filesystem;
  const fs::path destination (path);
  std::error_code ec;
  const fs::path folder = destination.has_parent_path () ? destination.parent_path () : fs::path (".");
  if (!fs::is_directory (folder, ec))
  {
    error = "cannot write '" + path + "': folder '" + folder.string () +
            "' does not exist; create it or choose another output path";
    return false;
  }
  if (fs::is_directory (destination, ec))
  {
    error = "cannot write '" + path + "': it is a directory; give a file name";
    return false;
  }
  if (::access (folder.c_str (), W_OK) != 0)
  {
    error =
        "cannot write '" + path + "': folder '" + folder.string () + "' is not writable; choose another output path";
    return false;
  }

  const std::string temporary = temporaryPathBeside (destination);
  if (!write_to (temporary) || !syncToDisk (temporary))
  {
    fs::remove (temporary, ec);
    if (error.empty ())
      error = "cannot write '" + path + "'; check the free space and permissions of its folder";
    return false;
  }
  if (std::rename (temporary.c_str (), path.c_str ()) != 0)
  {
    error = "cannot write '" + path + "': " + std::strerror (errno);
    fs::remove (temporary, ec);
    return false;
  }
  return true;
}

bool
writeTextFileAtomically (const std::string &path, const std::string &text, std::string &error)
{
  return writeFileAtomically (
      path,
      [&text] (const std::string &temporary) {
        std::ofstream out (temporary, std::ios::binary);
        out << text;
        out.flush ();
        return static_cast<bool> (out);
      },
      error);
}

std::size_t
removeStaleTemporaries (const std::string &folder)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  std::size_t removed = 0;
  for (const auto &item : fs::directory_iterator (folder, ec))
  {
    const pid_t writer = writerOf (item.path ().filename ().string ());
    // kill (pid, 0) sends nothing; ESRCH means no such process.
    if (writer > 0 && ::kill (writer, 0) != 0 && errno == ESRCH && item.is_regular_file (ec) &&
        fs::remove (item.path (), ec))
      ++removed;
  }
  return removed;
}
} // namespace isomatch
} // namespace pcl
