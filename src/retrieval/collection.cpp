#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/retrieval/collection.h>
#include <pcl_isomatch/retrieval/retrieval.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

namespace pcl
{
namespace isomatch
{
namespace
{
bool
isShapeFile (const std::filesystem::path &path)
{
  const std::string extension = lowercaseExtension (path.string ());
  return extension == ".ply" || extension == ".obj" || extension == ".off" || extension == ".pcd";
}

// The trailing number of a stem (cat10 → 10), or -1 when it has none.
long
trailingNumber (const std::string &stem)
{
  std::size_t start = stem.size ();
  while (start > 0 && std::isdigit (static_cast<unsigned char> (stem[start - 1])))
    --start;
  if (start == stem.size () || stem.size () - start > 9)
    return -1;
  return std::stol (stem.substr (start));
}

std::string
trim (const std::string &text)
{
  const auto first = text.find_first_not_of (" \t\r");
  const auto last = text.find_last_not_of (" \t\r");
  return first == std::string::npos ? "" : text.substr (first, last - first + 1);
}

bool
readLabels (const std::string &path, std::map<std::string, std::string> &labels, std::string &error)
{
  std::ifstream in (path);
  if (!in)
  {
    error = "cannot read labels file '" + path + "'; give a CSV of name,class lines";
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline (in, line))
  {
    ++number;
    if (trim (line).empty () || (number == 1 && trim (line) == "name,class"))
      continue;
    const auto comma = line.find (',');
    const std::string name = comma == std::string::npos ? "" : trim (line.substr (0, comma));
    const std::string label = comma == std::string::npos ? "" : trim (line.substr (comma + 1));
    if (name.empty () || label.empty () || label.find (',') != std::string::npos)
    {
      error = "labels file '" + path + "' line " + std::to_string (number) + " is not 'name,class'; fix that line";
      return false;
    }
    labels[name] = label;
  }
  return true;
}
} // namespace

bool
listCollection (const std::string &folder, const std::string &labels_file, std::vector<CollectionEntry> &entries,
                std::string &error)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory (folder, ec))
  {
    error = "collection folder '" + folder + "' does not exist or is not a folder; give a folder of meshes or clouds";
    return false;
  }
  std::map<std::string, std::string> labels;
  if (!labels_file.empty () && !readLabels (labels_file, labels, error))
    return false;

  std::vector<CollectionEntry> found;
  for (const auto &item : fs::directory_iterator (folder, ec))
  {
    if (!item.is_regular_file (ec) || !isShapeFile (item.path ()))
      continue;
    CollectionEntry entry;
    entry.path = item.path ().string ();
    entry.name = item.path ().stem ().string ();
    const auto label = labels.find (entry.name);
    if (!labels_file.empty () && label == labels.end ())
    {
      error = "labels file '" + labels_file + "' has no class for '" + entry.name + "'; add a line " + entry.name +
              ",<class>";
      return false;
    }
    entry.label = label != labels.end () ? label->second : classFromFileName (entry.name);
    found.push_back (entry);
  }
  if (ec)
  {
    error = "cannot list collection folder '" + folder + "': " + ec.message ();
    return false;
  }
  if (found.empty ())
  {
    error = "collection folder '" + folder + "' holds no .ply, .obj, .off or .pcd file";
    return false;
  }
  std::sort (found.begin (), found.end (), [] (const CollectionEntry &a, const CollectionEntry &b) {
    return std::make_tuple (a.label, trailingNumber (a.name), a.name) <
           std::make_tuple (b.label, trailingNumber (b.name), b.name);
  });
  entries = std::move (found);
  return true;
}
} // namespace isomatch
} // namespace pcl
