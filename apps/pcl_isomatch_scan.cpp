// pcl_isomatch_scan: what a depth camera sees of a mesh, as a bare x y z cloud.

#include "command_line.h"
#include "mesh_tool_steps.h"

#include <pcl_isomatch/depth_scan_simulation.h>
#include <pcl_isomatch/detail/text_values.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cmath>
#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
const pcl::isomatch::DepthScanSimulation defaults;

void
printHelp (const char *program)
{
  print_info ("Syntax is: %s IN_MESH OUT_CLOUD [options]\n", program);
  print_info ("  IN_MESH   a triangle mesh: .ply, .obj or .off\n");
  print_info ("  OUT_CLOUD the points seen, x y z only, in the mesh's units and frame: .pcd (binary) or .ply\n");
  print_info ("  A pinhole depth camera on a sphere around the mesh looks at its centre; the nearest surface\n");
  print_info ("  behind every pixel is back-projected, with a disparity sensor's noise (growing with depth²).\n");
  print_info ("  where options are:\n");
  print_info ("    -views X        = views merged into the scan, at seeded viewpoints (default: ");
  print_value ("%d", defaults.getNumberOfViews ());
  print_info (")\n");
  print_info ("    -seed X         = seed of the viewpoints and the noise; equal seeds give equal scans (default: ");
  print_value ("%u", defaults.getSeed ());
  print_info (")\n");
  print_info ("    -noise X        = depth noise σ at the centre's depth, a fraction of the bounding-box diagonal\n");
  print_info ("                      (default: ");
  print_value ("%g", defaults.getNoiseSigma ());
  print_info ("; 0 for exact depths)\n");
  print_info ("    -quantisation X = depth step at the centre's depth, a fraction of the diagonal (default: ");
  print_value ("%g", defaults.getNoiseQuantisation ());
  print_info (")\n");
  print_info ("    -resolution WxH = image size in pixels (default: ");
  print_value ("%dx%d", defaults.getImageWidth (), defaults.getImageHeight ());
  print_info (")\n");
  print_info ("    -fov X          = horizontal field of view, degrees (default: ");
  print_value ("%g", defaults.getFieldOfView () * 180.0 / M_PI);
  print_info (")\n");
  print_info ("    -distance X     = camera distance from the centre, in bounding-sphere radii, above 1 (default: ");
  print_value ("%g", defaults.getCameraDistance ());
  print_info (")\n");
  print_info ("    -h              = this help\n");
}

// "640x480" into its two positive sizes.
bool
parseResolution (const std::string &text, int &width, int &height)
{
  const std::size_t x = text.find ('x');
  return x != std::string::npos && text.find_first_of (" \t\n") == std::string::npos &&
         pcl::isomatch::detail::parseWholeInteger (text.substr (0, x).c_str (), width) &&
         pcl::isomatch::detail::parseWholeInteger (text.substr (x + 1).c_str (), height) && width > 0 && height > 0;
}
} // namespace

int
main (int argc, char **argv)
{
  if (find_switch (argc, argv, "-h") || find_switch (argc, argv, "--help"))
  {
    printHelp (argv[0]);
    return 0;
  }
  int views = defaults.getNumberOfViews ();
  unsigned seed = defaults.getSeed ();
  double sigma = defaults.getNoiseSigma (), quantisation = defaults.getNoiseQuantisation ();
  double fov_degrees = defaults.getFieldOfView () * 180.0 / M_PI, distance = defaults.getCameraDistance ();
  std::string resolution =
      std::to_string (defaults.getImageWidth ()) + "x" + std::to_string (defaults.getImageHeight ());
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (
          argc, argv, {"-views", "-seed", "-noise", "-quantisation", "-resolution", "-fov", "-distance"}, files,
          error) ||
      !pcl::isomatch::parseOption (argc, argv, "-views", views, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-seed", seed, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-noise", sigma, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-quantisation", quantisation, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-resolution", resolution, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-fov", fov_degrees, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-distance", distance, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  int width = 0, height = 0;
  if (!parseResolution (resolution, width, height))
  {
    print_error ("option -resolution got '%s' but needs WxH, two positive pixel counts such as 640x480; see -h\n",
                 resolution.c_str ());
    return 1;
  }
  if (files.size () != 2)
  {
    print_error ("expected 2 file names (input mesh, output cloud), got %zu; see %s -h\n", files.size (), argv[0]);
    return 1;
  }
  const std::string &input = files[0], &output = files[1];

  pcl::PolygonMesh::Ptr mesh (new pcl::PolygonMesh);
  if (!pcl::isomatch::loadMeshLogged (input, *mesh))
    return 1;

  TicToc timer;
  timer.tic ();
  print_highlight ("Scanning ");
  print_value ("%d", views);
  print_info (" view(s) of ");
  print_value ("%dx%d", width, height);
  print_info (" pixels (seed ");
  print_value ("%u", seed);
  print_info (") ");
  pcl::isomatch::DepthScanSimulation scan;
  scan.setInputMesh (mesh);
  scan.setNumberOfViews (views);
  scan.setSeed (seed);
  scan.setNoise (sigma, quantisation);
  scan.setImageSize (width, height);
  scan.setFieldOfView (fov_degrees * M_PI / 180.0);
  scan.setCameraDistance (distance);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!scan.compute (cloud, error))
  {
    print_info ("\n");
    print_error ("cannot scan '%s': %s\n", input.c_str (), error.c_str ());
    return 1;
  }
  print_info ("[done, ");
  print_value ("%g", timer.toc ());
  print_info (" ms : ");
  print_value ("%zu", cloud.size ());
  print_info (" points]\n");

  return pcl::isomatch::saveCloudLogged (output, cloud) ? 0 : 1;
}
