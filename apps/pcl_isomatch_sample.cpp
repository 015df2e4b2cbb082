// pcl_isomatch_sample: draw an oriented point cloud (surfels) from a triangle mesh.

#include "command_line.h"
#include "mesh_tool_steps.h"

#include <pcl_isomatch/surfel_sampling.h>

#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/conversions.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace pcl::console;

namespace
{
const std::size_t default_samples = pcl::isomatch::SurfelSampling ().getNumberOfSamples ();
const unsigned default_seed = pcl::isomatch::SurfelSampling ().getSeed ();

void
printHelp (const char *program)
{
  print_info ("Syntax is: %s IN_MESH OUT_CLOUD [options]\n", program);
  print_info ("  IN_MESH   a triangle mesh: .ply, .obj or .off (polygons are split into triangle fans)\n");
  print_info ("  OUT_CLOUD the oriented points: .pcd (binary) or .ply\n");
  print_info ("  where options are:\n");
  print_info ("    -samples X = number of points to draw, uniform per unit area (default: ");
  print_value ("%zu", default_samples);
  print_info (")\n");
  print_info ("    -seed X    = seed of the random generator; equal seeds give equal clouds (default: ");
  print_value ("%u", default_seed);
  print_info (")\n");
  print_info ("    -xyz       = write the positions only (x y z), without normals, as a scanner gives them\n");
  print_info ("    -noise X   = with -xyz, move every coordinate by Gaussian noise of σ = X × the mesh's\n");
  print_info ("                 bounding-box diagonal, seeded by -seed (default: 0, exact positions)\n");
  print_info ("    -h         = this help\n");
}

/** The length of the diagonal of the box around the mesh's vertices. */
double
boundingBoxDiagonal (const pcl::PolygonMesh &mesh)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2 (mesh.cloud, vertices);
  pcl::PointXYZ lowest, highest;
  pcl::getMinMax3D (vertices, lowest, highest);
  return (highest.getVector3fMap () - lowest.getVector3fMap ()).cast<double> ().norm ();
}

/** Gaussian noise of σ on every coordinate, from its own generator so that the samples drawn do
  * not depend on it. */
void
addPositionNoise (pcl::PointCloud<pcl::PointXYZ> &cloud, double sigma, unsigned seed)
{
  std::mt19937_64 generator (seed);
  std::normal_distribution<double> noise (0.0, sigma);
  for (auto &point : cloud)
    for (int axis = 0; axis < 3; ++axis)
      point.data[axis] = static_cast<float> (point.data[axis] + noise (generator));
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
  if (argc < 2)
  {
    printHelp (argv[0]);
    print_error ("no mesh given; see the syntax above\n");
    return 1;
  }

  const bool positions_only = find_switch (argc, argv, "-xyz");
  std::size_t samples = default_samples;
  unsigned seed = default_seed;
  double noise = 0.0;
  std::vector<std::string> files;
  std::string error;
  if (!pcl::isomatch::positionalArguments (argc, argv, {"-samples", "-seed", "-noise"}, files, error, {"-xyz"}) ||
      !pcl::isomatch::parseOption (argc, argv, "-samples", samples, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-seed", seed, error) ||
      !pcl::isomatch::parseOption (argc, argv, "-noise", noise, error))
  {
    print_error ("%s\n", error.c_str ());
    return 1;
  }
  if (!(noise >= 0.0 && noise < 1.0))
  {
    print_error ("option -noise must be in [0, 1), a fraction of the bounding-box diagonal; see %s -h\n", argv[0]);
    return 1;
  }
  if (noise > 0.0 && !positions_only)
  {
    print_error ("option -noise moves positions only and needs -xyz (noisy points keep no exact normals); "
                 "see %s -h\n",
                 argv[0]);
    return 1;
  }
  if (samples == 0)
  {
    print_error ("option -samples must be at least 1; see %s -h\n", argv[0]);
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
  print_highlight ("Sampling ");
  print_value ("%zu", samples);
  print_info (" surfels (seed ");
  print_value ("%u", seed);
  print_info (") ");
  pcl::isomatch::SurfelSampling sampling;
  sampling.setInputMesh (mesh);
  sampling.setNumberOfSamples (samples);
  sampling.setSeed (seed);
  pcl::PointCloud<pcl::PointNormal> cloud;
  const auto verbosity = getVerbosityLevel ();
  setVerbosityLevel (L_ALWAYS);
  const bool sampled = sampling.compute (cloud);
  setVerbosityLevel (verbosity);
  if (!sampled)
  {
    print_info ("\n");
    print_error ("cannot sample mesh '%s': its total area is zero (every face is degenerate); "
                 "give a mesh with area\n",
                 input.c_str ());
    return 1;
  }
  print_info ("[done, ");
  print_value ("%g", timer.toc ());
  print_info (" ms]\n");

  pcl::PointCloud<pcl::PointXYZ> positions;
  if (positions_only)
    pcl::copyPointCloud (cloud, positions);
  if (noise > 0.0)
    addPositionNoise (positions, noise * boundingBoxDiagonal (*mesh), seed);
  return (positions_only ? pcl::isomatch::saveCloudLogged (output, positions)
                         : pcl::isomatch::saveCloudLogged (output, cloud))
             ? 0
             : 1;
}
