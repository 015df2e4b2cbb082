#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/file_extension.h>
#include <pcl_isomatch/mesh_io.h>

#include "io_support.h"
#include "point_fields.h"

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <new>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace
{
bool
fail (std::string &error, const std::string &path, const std::string &reason)
{
  error = "cannot read mesh '" + path + "': " + reason;
  return false;
}

std::string_view
trim (std::string_view text)
{
  const char *space = " \t\r\n\v\f";
  const std::size_t first = text.find_first_not_of (space);
  if (first == std::string_view::npos)
    return {};
  return text.substr (first, text.find_last_not_of (space) - first + 1);
}

// The meaningful lines of a text file: '#' comments stripped, blank lines skipped.
class TextLines
{
public:
  explicit TextLines (std::string_view text) : text_ (text) {}

  bool
  next (std::string_view &line)
  {
    while (position_ < text_.size ())
    {
      std::size_t end = text_.find ('\n', position_);
      if (end == std::string_view::npos)
        end = text_.size ();
      std::string_view raw = text_.substr (position_, end - position_);
      position_ = end + 1;
      ++number_;
      raw = trim (raw.substr (0, raw.find ('#')));
      if (!raw.empty ())
      {
        line = raw;
        return true;
      }
    }
    return false;
  }

  /** \brief 1-based number of the line last returned, for messages. */
  std::size_t
  number () const
  {
    return number_;
  }

private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t number_ = 0;
};

void
splitTokens (std::string_view line, std::vector<std::string_view> &tokens)
{
  tokens.clear ();
  const char *space = " \t\r\v\f";
  std::size_t start = line.find_first_not_of (space);
  while (start != std::string_view::npos)
  {
    const std::size_t end = line.find_first_of (space, start);
    tokens.push_back (line.substr (start, end == std::string_view::npos ? end : end - start));
    start = line.find_first_not_of (space, end);
  }
}

// Locale-independent and whole-token: "1.5x" is not a number.
template <typename T>
bool
parseNumber (std::string_view token, T &value)
{
  if (!token.empty () && token.front () == '+')
    token.remove_prefix (1);
  const char *end = token.data () + token.size ();
  const auto result = std::from_chars (token.data (), end, value);
  return result.ec == std::errc () && result.ptr == end;
}

std::string
lineLabel (const TextLines &lines)
{
  return "line " + std::to_string (lines.number ()) + ": ";
}

bool
readTextFile (const std::string &path, const char *format, std::string &text, std::string &error)
{
  std::ifstream stream (path, std::ios::binary);
  text.assign (std::istreambuf_iterator<char> (stream), std::istreambuf_iterator<char> ());
  if (stream.bad ())
    return fail (error, path, "reading failed midway; check the disk and try again");
  if (text.find ('\0') != std::string::npos)
    return fail (error, path,
                 std::string ("it holds binary data, not a text ") + format +
                     " file; check that the extension matches the content");
  return true;
}

void
storeVertices (const pcl::PointCloud<pcl::PointXYZ> &vertices, pcl::PolygonMesh &mesh)
{
  pcl::toPCLPointCloud2 (vertices, mesh.cloud);
}

bool
readOff (const std::string &path, pcl::PolygonMesh &mesh, std::string &error)
{
  std::string text;
  if (!readTextFile (path, "OFF", text, error))
    return false;
  TextLines lines (text);
  std::string_view line;
  std::vector<std::string_view> tokens;

  if (!lines.next (line))
    return fail (error, path, "it holds only comments; export the mesh again");
  splitTokens (line, tokens);
  const std::string_view keyword = tokens.front ();
  const std::size_t off = keyword.find ("OFF");
  const std::string_view prefix = keyword.substr (0, off == std::string_view::npos ? 0 : off);
  if (off == std::string_view::npos || prefix.find_first_not_of ("STCN4n") != std::string_view::npos)
    return fail (error, path,
                 "not an OFF file (the first line must be the OFF keyword); "
                 "check that the extension matches the content");
  if (prefix.find_first_of ("4n") != std::string_view::npos)
    return fail (error, path,
                 "the 4OFF and nOFF variants (homogeneous or n-dimensional "
                 "coordinates) are not supported; export a 3D OFF, PLY or OBJ");

  // The counts follow the keyword on its line (even glued to it) or open the next line.
  std::vector<std::string_view> counts;
  if (keyword.size () > off + 3)
    counts.push_back (keyword.substr (off + 3));
  counts.insert (counts.end (), tokens.begin () + 1, tokens.end ());
  if (!counts.empty () && counts.front () == "BINARY")
    return fail (error, path, "binary OFF is not supported; export an ASCII OFF, a PLY or an OBJ");
  if (counts.empty ())
  {
    if (!lines.next (line))
      return fail (error, path, "truncated after the OFF keyword: the vertex and face counts are missing");
    splitTokens (line, counts);
  }
  long long vertex_count = -1, face_count = -1;
  if (counts.size () < 2 || !parseNumber (counts[0], vertex_count) || !parseNumber (counts[1], face_count) ||
      vertex_count < 0 || face_count < 0)
    return fail (error, path,
                 lineLabel (lines) + "expected the counts 'vertices faces edges'; "
                                     "fix the header or export the mesh again");
  // Every vertex and face takes more than one byte, so larger counts mean a corrupt header.
  if (static_cast<unsigned long long> (vertex_count) + static_cast<unsigned long long> (face_count) > text.size ())
    return fail (error, path,
                 "the header announces " + std::to_string (vertex_count) + " vertices and " +
                     std::to_string (face_count) + " faces, more than the file can hold; it is truncated or corrupt");

  pcl::PointCloud<pcl::PointXYZ> vertices;
  vertices.reserve (static_cast<std::size_t> (vertex_count));
  for (long long i = 0; i < vertex_count; ++i)
  {
    if (!lines.next (line))
      return fail (error, path,
                   "truncated: it ends after " + std::to_string (i) + " of " + std::to_string (vertex_count) +
                       " vertices; export it again");
    splitTokens (line, tokens);
    pcl::PointXYZ p;
    if (tokens.size () < 3 || !parseNumber (tokens[0], p.x) || !parseNumber (tokens[1], p.y) ||
        !parseNumber (tokens[2], p.z))
      return fail (error, path,
                   lineLabel (lines) + "vertex " + std::to_string (i) +
                       " needs three numbers x y z; fix the line or export the mesh again");
    vertices.push_back (p);
  }

  mesh.polygons.clear ();
  mesh.polygons.reserve (static_cast<std::size_t> (face_count));
  for (long long f = 0; f < face_count; ++f)
  {
    if (!lines.next (line))
      return fail (error, path,
                   "truncated: it ends after " + std::to_string (f) + " of " + std::to_string (face_count) +
                       " faces; export it again");
    splitTokens (line, tokens);
    long long corners = 0;
    if (!parseNumber (tokens[0], corners) || corners < 3)
      return fail (error, path,
                   lineLabel (lines) + "face " + std::to_string (f) +
                       " must start with its vertex count, at least 3; fix the face or export the mesh again");
    if (static_cast<long long> (tokens.size ()) < corners + 1)
      return fail (error, path,
                   lineLabel (lines) + "face " + std::to_string (f) + " announces " + std::to_string (corners) +
                       " vertices but lists fewer; fix the face or export the mesh again");
    pcl::Vertices face;
    for (long long c = 1; c <= corners; ++c)
    {
      long long index = 0;
      if (!parseNumber (tokens[c], index))
        return fail (error, path,
                     lineLabel (lines) + "face " + std::to_string (f) + ": '" + std::string (tokens[c]) +
                         "' is not a vertex index");
      if (index < 0 || index >= vertex_count)
        return fail (error, path,
                     lineLabel (lines) + "face " + std::to_string (f) + " refers to vertex " + std::to_string (index) +
                         ", but the vertices are numbered 0 to " + std::to_string (vertex_count - 1) +
                         "; fix the face or export the mesh again");
      face.vertices.push_back (static_cast<pcl::index_t> (index));
    }
    mesh.polygons.push_back (std::move (face));
  }
  storeVertices (vertices, mesh);
  return true;
}

bool
readObj (const std::string &path, pcl::PolygonMesh &mesh, std::string &error)
{
  std::string text;
  if (!readTextFile (path, "OBJ", text, error))
    return false;
  TextLines lines (text);
  std::string_view line;
  std::vector<std::string_view> tokens;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  mesh.polygons.clear ();
  while (lines.next (line))
  {
    splitTokens (line, tokens);
    if (tokens.front () == "v")
    {
      pcl::PointXYZ p;
      if (tokens.size () < 4 || !parseNumber (tokens[1], p.x) || !parseNumber (tokens[2], p.y) ||
          !parseNumber (tokens[3], p.z))
        return fail (error, path,
                     lineLabel (lines) + "a 'v' line needs three numbers x y z; "
                                         "fix the line or export the mesh again");
      vertices.push_back (p);
    }
    else if (tokens.front () == "f")
    {
      if (tokens.size () < 4)
        return fail (error, path,
                     lineLabel (lines) + "a face needs at least 3 vertices; fix the face or export the mesh again");
      pcl::Vertices face;
      for (std::size_t c = 1; c < tokens.size (); ++c)
      {
        // A corner is "v", "v/vt", "v//vn" or "v/vt/vn"; only the vertex is needed.
        const std::string_view reference = tokens[c].substr (0, tokens[c].find ('/'));
        long long index = 0;
        if (!parseNumber (reference, index) || index == 0)
          return fail (error, path,
                       lineLabel (lines) + "'" + std::string (tokens[c]) +
                           "' is not a vertex reference (OBJ counts vertices from 1)");
        const long long defined = static_cast<long long> (vertices.size ());
        // Negative references count back from the last vertex defined so far.
        const long long resolved = index < 0 ? defined + index : index - 1;
        if (resolved < 0 || resolved >= defined)
          return fail (error, path,
                       lineLabel (lines) + "the face refers to vertex " + std::to_string (index) + ", but only " +
                           std::to_string (defined) +
                           " vertices are defined before it; fix the face or export the mesh again");
        face.vertices.push_back (static_cast<pcl::index_t> (resolved));
      }
      mesh.polygons.push_back (std::move (face));
    }
    // Every other statement (vn, vt, g, o, s, usemtl, mtllib, l, p, ...) does not shape the surface.
  }
  if (vertices.empty () && mesh.polygons.empty ())
    return fail (error, path, "no 'v' or 'f' lines: not an OBJ mesh; check that the extension matches the content");
  storeVertices (vertices, mesh);
  return true;
}

bool
readPly (const std::string &path, pcl::PolygonMesh &mesh, std::string &error)
{
  detail::PlyHeader header;
  if (!detail::readPlyHeader (path, "mesh", header, error))
    return false;
  int status = 0;
  {
    const detail::QuietConsole quiet;
    status = pcl::io::loadPLYFile (path, mesh);
  }
  if (status < 0)
    return fail (error, path, "corrupt or truncated PLY (header or data do not parse); export it again");
  return true;
}

// Checks what the readers cannot check alone and splits polygons into triangle fans.
bool
finishMesh (const std::string &path, pcl::PolygonMesh &mesh, std::string &error)
{
  std::vector<float> x, y, z;
  if (!detail::readField (mesh.cloud, "x", x) || !detail::readField (mesh.cloud, "y", y) ||
      !detail::readField (mesh.cloud, "z", z))
    return fail (error, path, "its vertices have no numeric x, y, z coordinates; export the mesh again");
  if (mesh.polygons.empty ())
    return fail (error, path,
                 "it has no faces, so it is a point cloud, not a mesh; give a triangle "
                 "mesh, or load the file as a cloud");
  const std::size_t vertex_count = x.size ();
  std::vector<pcl::Vertices> triangles;
  triangles.reserve (mesh.polygons.size ());
  for (std::size_t f = 0; f < mesh.polygons.size (); ++f)
  {
    const auto &corners = mesh.polygons[f].vertices;
    const std::string face = "face " + std::to_string (f);
    if (corners.size () < 3)
      return fail (error, path,
                   face + " has " + std::to_string (corners.size ()) +
                       " vertices; a face needs at least 3, fix it or export the mesh again");
    for (const auto index : corners)
    {
      const long long value = static_cast<long long> (index);
      if (value < 0 || static_cast<std::size_t> (value) >= vertex_count)
        return fail (error, path,
                     face + " refers to vertex " + std::to_string (value) + ", but the vertices are numbered 0 to " +
                         std::to_string (static_cast<long long> (vertex_count) - 1) +
                         "; fix the face or export the mesh again");
      const auto vertex = static_cast<std::size_t> (value);
      if (!std::isfinite (x[vertex]) || !std::isfinite (y[vertex]) || !std::isfinite (z[vertex]))
        return fail (error, path,
                     face + " uses vertex " + std::to_string (vertex) +
                         ", whose coordinates are NaN or infinite; fix the mesh");
    }
    for (std::size_t c = 1; c + 1 < corners.size (); ++c)
    {
      pcl::Vertices triangle;
      triangle.vertices = {corners[0], corners[c], corners[c + 1]};
      triangles.push_back (std::move (triangle));
    }
  }
  mesh.polygons = std::move (triangles);
  return true;
}
} // namespace

bool
loadMesh (const std::string &path, pcl::PolygonMesh &mesh, std::string &error)
{
  if (!detail::checkInputFile (path, "mesh", error))
    return false;
  const std::string extension = lowercaseExtension (path);
  if (extension != ".ply" && extension != ".obj" && extension != ".off")
    return fail (error, path, "unknown extension '" + extension + "'; give a .ply, .obj or .off mesh");
  pcl::PolygonMesh loaded;
  try
  {
    const bool read = extension == ".ply"   ? readPly (path, loaded, error)
                      : extension == ".obj" ? readObj (path, loaded, error)
                                            : readOff (path, loaded, error);
    if (!read || !finishMesh (path, loaded, error))
      return false;
  }
  catch (const std::bad_alloc &)
  {
    return fail (error, path, "not enough memory to hold it; free memory or simplify the mesh");
  }
  catch (const std::exception &e)
  {
    // PCL's PLY parser throws on some malformed files.
    return fail (error, path, std::string ("corrupt file (") + e.what () + "); export it again");
  }
  mesh = std::move (loaded);
  return true;
}

namespace
{
template <typename PointT>
bool
saveCloudAs (const std::string &path, const pcl::PointCloud<PointT> &cloud, std::string &error)
{
  const std::string extension = lowercaseExtension (path);
  if (extension != ".pcd" && extension != ".ply")
  {
    error = "cannot write '" + path + "': unknown extension '" + extension + "'; use .pcd or .ply";
    return false;
  }
  if (cloud.empty ())
  {
    error = "cannot write '" + path + "': the cloud is empty, there is nothing to write";
    return false;
  }
  return writeFileAtomically (
      path,
      [&cloud, &extension] (const std::string &temporary) {
        const detail::QuietConsole quiet;
        if (extension == ".pcd")
          return pcl::io::savePCDFileBinary (temporary, cloud) == 0;
        return pcl::io::savePLYFileBinary (temporary, cloud) == 0;
      },
      error);
}
} // namespace

bool
saveCloud (const std::string &path, const pcl::PointCloud<pcl::PointNormal> &cloud, std::string &error)
{
  return saveCloudAs (path, cloud, error);
}

bool
saveCloud (const std::string &path, const pcl::PointCloud<pcl::PointXYZ> &cloud, std::string &error)
{
  return saveCloudAs (path, cloud, error);
}
} // namespace isomatch
} // namespace pcl
