// pcl_isomatch_depth_images: the six depth images of the "depth" retrieval method as PNG files,
// to see what that descriptor looks at.

#include "command_line.h"

#include <pcl_isomatch/retrieval/baselines/depth_image_descriptor.h>
#include <pcl_isomatch/surface_loading.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
void
printHelp (const char *program)
{
  const pcl::isomatch::SurfaceLoadingOptions defaults;
  print_info ("Syntax is: %s INPUT OUT_PREFIX [options]\n", program);
  print_info ("  INPUT      a mesh (.ply/.obj/.off) or a cloud (.pcd/.ply)\n");
  print_info ("  OUT_PREFIX the images are written to OUT_PREFIX_px.png, _nx, _py, _ny, _pz, _nz.png\n");
  print_info ("             (views along ±x, ±y, ±z of the normalised pose; white = nearest)\n");
  print_info ("  where options are:\n");
  print_info ("    -samples X = surfels drawn from a mesh (default: ");
  print_value ("%zu", defaults.samples);
  print_info (")\n");
  print_info ("    -seed X    = seed of the sampling (default: ");
  print_value ("%u", defaults.seed);
  print_info (")\n");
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
  pcl::isomatch::SurfaceLoadingOptions options;
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, {"-samples", "-seed"}, files, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-samples", options.samples, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-seed", options.seed, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  if (files.size () != 2)
  {
    print_error ("expected INPUT OUT_PREFIX, got %zu file names; see %s -h\n", files.size (), argv[0]);
    return 1;
  }
  TicToc timer;
  timer.tic ();
  pcl::PointCloud<pcl::PointNormal> surface;
  if (!pcl::isomatch::loadSurface (files[0], options, surface, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Loaded ");
  print_value ("%zu", surface.size ());
  print_info (" surfels in ");
  print_value ("%.0f", timer.toc ());
  print_info (" ms\n");
  timer.tic ();
  pcl::isomatch::RowMajorMatrixXf descriptor;
  pcl::isomatch::DepthImages images;
  if (!pcl::isomatch::computeDepthImageDescriptor (surface, {}, descriptor, error, &images) ||
      !pcl::isomatch::saveDepthImages (files[1], images, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  print_info ("Rendered and wrote 6 depth images ");
  print_value ("%s_*.png", files[1].c_str ());
  print_info (" in ");
  print_value ("%.0f", timer.toc ());
  print_info (" ms\n");
  return 0;
}
