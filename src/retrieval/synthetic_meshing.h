#pragma once

// Mesh-building blocks of the synthetic collection; internal to the library.

#include <pcl/PolygonMesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <random>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace synthetic
{
/** Random numbers that depend only on (seed, stream, member): std::mt19937 and std::seed_seq
  * are fully specified, and the distributions below are written out instead of taking the
  * standard library's, whose algorithms differ between implementations. */
class Random
{
public:
  Random (unsigned seed, unsigned stream, unsigned member);
  /** Uniform in [low, high). */
  double
  uniform (double low, double high);
  /** A rotation drawn uniformly from SO(3). */
  Eigen::Matrix3d
  rotation ();

private:
  double
  normal ();
  std::mt19937 engine_;
};

/** An indexed triangle mesh in double precision, faces wound counter-clockwise seen from the
  * side the surface normal points to. */
struct TriangleMesh
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
};

/** A planar polyline that starts at the origin heading along +x; every segment is \a spacing
  * long and the heading turns by turns[i] after segment i, so it has turns.size () + 2 points. */
std::vector<Eigen::Vector2d>
polylineFromTurns (double spacing, const std::vector<double> &turns);

/** The polyline (x, z) swept along y from 0 to \a height: point i of the curve becomes mesh
  * column i, with \a rows vertices. Each quad between two columns is a planar rectangle, so
  * the mesh is an exact isometry of the flat grid with the same spacings. */
TriangleMesh
ruledSheet (const std::vector<Eigen::Vector2d> &curve, double height, int rows);

/** Whether points of a polyline more than 3 \a gap apart along it are at least \a gap apart
  * in the plane; points are \a spacing apart along the polyline. */
bool
curveHasClearance (const std::vector<Eigen::Vector2d> &curve, double spacing, double gap);

/** A tube-like surface: capsule chains (limbs) around a tree of joints. */
struct Skeleton
{
  struct Limb
  {
    std::vector<int> chain; ///< joint indices; the first one belongs to an earlier limb
    double radius;
  };
  std::vector<Eigen::Vector3d> joints;
  std::vector<Limb> limbs;
  double blend = 0.0; ///< width of the smooth union between limbs (0: plain union)

  /** A new joint at \a position; returns its index. */
  int
  addJoint (const Eigen::Vector3d &position);
  /** A new joint at joints[from] + \a offset; returns its index. */
  int
  addJoint (int from, const Eigen::Vector3d &offset);
  void
  addLimb (const std::vector<int> &chain, double radius);
};

/** Whether points far apart along the skeleton (more than twice their required separation)
  * are at least their radii + \a gap + blend apart in space, i.e. no two parts of the surface
  * come closer than about \a gap except where they join. */
bool
hasClearance (const Skeleton &skeleton, double gap);

/** The zero level set of the skeleton's distance field (exact within a limb, a smooth minimum
  * between limbs), meshed by marching tetrahedra with the given grid spacing. */
TriangleMesh
skeletonSurface (const Skeleton &skeleton, double spacing);

/** Marching tetrahedra (Freudenthal split of each grid cube into six) of `field < 0` over a
  * grid of the given spacing covering \a box. The field must be positive on the box border.
  * The result is closed, manifold and wound so that normals point towards positive values. */
TriangleMesh
levelSetMesh (const std::function<double (const Eigen::Vector3d &)> &field, const Eigen::AlignedBox3d &box,
              double spacing);

/** Move the mesh centroid to the origin, then rotate it at random, scale it by a factor drawn
  * log-uniformly from [0.5, 2] and translate it by a vector drawn from [-1, 1]³. */
void
placeAtRandom (TriangleMesh &mesh, Random &random);

/** The mesh as a pcl::PolygonMesh of pcl::PointXYZ vertices. */
pcl::PolygonMesh
toPolygonMesh (const TriangleMesh &mesh);
} // namespace synthetic
} // namespace isomatch
} // namespace pcl
