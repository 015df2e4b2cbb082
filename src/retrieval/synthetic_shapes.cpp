#include <pcl_isomatch/retrieval/synthetic_shapes.h>

#include <pcl_isomatch/atomic_file.h>

#include "synthetic_meshing.h"

#include <pcl/io/ply_io.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <system_error>

namespace pcl
{
namespace isomatch
{
namespace
{
using Eigen::Vector3d;
using synthetic::Random;
using synthetic::Skeleton;
using synthetic::TriangleMesh;

constexpr double pi = 3.141592653589793238463;
constexpr int pose_attempts = 200;

Eigen::Matrix3d
rotationX (double angle)
{
  return Eigen::AngleAxisd (angle, Vector3d::UnitX ()).toRotationMatrix ();
}

Eigen::Matrix3d
rotationY (double angle)
{
  return Eigen::AngleAxisd (angle, Vector3d::UnitY ()).toRotationMatrix ();
}

Eigen::Matrix3d
rotationZ (double angle)
{
  return Eigen::AngleAxisd (angle, Vector3d::UnitZ ()).toRotationMatrix ();
}

/** Pose angles in degrees, returned in radians: the neutral value for the rest pose, else a
  * uniform draw from [low, high]. */
class PoseAngles
{
public:
  explicit PoseAngles (Random *random) : random_ (random) {}

  double
  operator() (double neutral, double low, double high)
  {
    return (random_ ? random_->uniform (low, high) : neutral) * pi / 180.0;
  }

private:
  Random *random_;
};

/** Member 0 is the neutral pose; the others are random poses whose parts keep \a gap apart,
  * drawn until one does (the neutral pose if none of pose_attempts does). */
Skeleton
posedSkeleton (const std::function<Skeleton (PoseAngles &)> &build, int member, Random &random, double gap)
{
  if (member > 0)
    for (int attempt = 0; attempt < pose_attempts; ++attempt)
    {
      PoseAngles angles (&random);
      Skeleton skeleton = build (angles);
      if (synthetic::hasClearance (skeleton, gap))
        return skeleton;
    }
  PoseAngles neutral (nullptr);
  return build (neutral);
}

/** A draw from member's share of [low, high]: members 1 … members−1 split it into equal
  * strata, so the deformations of one class differ clearly. */
double
stratified (int member, int members, double low, double high, Random &random)
{
  const double width = (high - low) / std::max (1, members - 1);
  return low + width * (member - 1) + random.uniform (0.0, width);
}

/** sheet: 1.414 × 1, flat or rolled about its short side into a cylinder section of
  * 90°–315°, folding only along mesh columns so every edge keeps its length. */
TriangleMesh
makeSheet (int member, int members, int resolution, Random &random)
{
  const double width = 1.414, height = 1.0;
  const int columns = 100 * resolution + 1;
  const double spacing = width / (columns - 1);
  const int rows = static_cast<int> (std::lround (height / spacing)) + 1;
  const double roll = member == 0 ? 0.0 : stratified (member, members, 0.5, 1.75, random) * pi;
  const std::vector<double> turns (columns - 2, roll / (columns - 2));
  return synthetic::ruledSheet (synthetic::polylineFromTurns (spacing, turns), height, rows);
}

/** strip: 4.8 × 0.4, flat or bent sideways along a planar curve of sinusoidal curvature that
  * stays 0.15 away from itself; exact like the sheet. */
TriangleMesh
makeStrip (int member, int /*members*/, int resolution, Random &random)
{
  const double length = 4.8, width = 0.4, gap = 0.15;
  const int columns = 300 * resolution + 1;
  const double spacing = length / (columns - 1);
  const int rows = static_cast<int> (std::lround (width / spacing)) + 1;
  const std::vector<double> straight (columns - 2, 0.0);
  auto curve = synthetic::polylineFromTurns (spacing, straight);
  for (int attempt = 0; member > 0 && attempt < pose_attempts; ++attempt)
  {
    const double mean = random.uniform (-1.0, 1.0);
    const double amplitude = random.uniform (1.5, 4.5);
    const double cycles = random.uniform (0.5, 1.75);
    const double phase = random.uniform (0.0, 2.0 * pi);
    std::vector<double> turns (columns - 2);
    for (std::size_t i = 0; i < turns.size (); ++i)
    {
      const double s = spacing * static_cast<double> (i + 1);
      turns[i] = spacing * (mean + amplitude * std::sin (2.0 * pi * cycles * s / length + phase));
    }
    const auto bent = synthetic::polylineFromTurns (spacing, turns);
    if (synthetic::curveHasClearance (bent, spacing, gap))
    {
      curve = bent;
      break;
    }
  }
  return synthetic::ruledSheet (curve, width, rows);
}

/** tube: capped, 3.2 long, radius 0.14, straight or bent along a circular arc of 45°–270°. */
TriangleMesh
makeTube (int member, int members, int resolution, Random &random)
{
  const double length = 3.2, radius = 0.14;
  const int segments = 32;
  const double bend = member == 0 ? 0.0 : stratified (member, members, 0.25, 1.5, random) * pi;
  Skeleton skeleton;
  std::vector<int> chain;
  for (int k = 0; k <= segments; ++k)
  {
    const double s = length * k / segments - 0.5 * length;
    if (bend == 0.0)
      chain.push_back (skeleton.addJoint (Vector3d (s, 0.0, 0.0)));
    else
    {
      const double arc_radius = length / bend;
      const double angle = s / arc_radius;
      chain.push_back (
          skeleton.addJoint (Vector3d (arc_radius * std::sin (angle), arc_radius * (1.0 - std::cos (angle)), 0.0)));
    }
  }
  skeleton.addLimb (chain, radius);
  return synthetic::skeletonSurface (skeleton, 0.03 / resolution);
}

/** star: three capped tubes (radius 0.11, 1.1 long) from a common centre, each swung out of
  * its 120° slot and bent at its middle by up to 110°. */
TriangleMesh
makeStar (int member, int /*members*/, int resolution, Random &random)
{
  // Every angle is drawn in its own statement: the draw order must not depend on the compiler.
  auto build = [] (PoseAngles &angle) {
    Skeleton skeleton;
    skeleton.blend = 0.05;
    const int centre = skeleton.addJoint (Vector3d::Zero ());
    for (int arm = 0; arm < 3; ++arm)
    {
      const double slot = 120.0 * arm;
      const double azimuth = angle (slot, slot - 20.0, slot + 20.0);
      const double elevation = angle (0.0, -30.0, 30.0);
      const double bend_direction = angle (0.0, -180.0, 180.0);
      const double bend = angle (0.0, 0.0, 110.0);
      const Eigen::Matrix3d swing = rotationZ (azimuth) * rotationY (elevation);
      const Vector3d out = swing * Vector3d::UnitX ();
      const Vector3d elbow_axis = swing * rotationX (bend_direction) * Vector3d::UnitZ ();
      const Vector3d fore = Eigen::AngleAxisd (bend, elbow_axis) * out;
      const int middle = skeleton.addJoint (0.55 * out);
      const int tip = skeleton.addJoint (middle, 0.55 * fore);
      skeleton.addLimb ({centre, middle, tip}, 0.11);
    }
    return skeleton;
  };
  return synthetic::skeletonSurface (posedSkeleton (build, member, random, 0.06), 0.028 / resolution);
}

/** figure: a humanoid 1.9 tall of capsules (torso, head, arms, legs); the pose bends the
  * spine, turns the head, swings arms and legs and bends elbows and knees. */
TriangleMesh
makeFigure (int member, int /*members*/, int resolution, Random &random)
{
  // y up, x the figure's left; positive flexion swings a limb towards −z (the front).
  auto build = [] (PoseAngles &angle) {
    Skeleton skeleton;
    skeleton.blend = 0.04;
    const double spine_bend = angle (0.0, -15.0, 35.0);
    const double spine_lean = angle (0.0, -20.0, 20.0);
    const double spine_twist = angle (0.0, -30.0, 30.0);
    const Eigen::Matrix3d waist_frame =
        rotationX (0.5 * spine_bend) * rotationZ (0.5 * spine_lean) * rotationY (0.5 * spine_twist);
    const Eigen::Matrix3d chest_frame = waist_frame * waist_frame;
    const int pelvis = skeleton.addJoint (Vector3d (0.0, 0.95, 0.0));
    const int waist = skeleton.addJoint (pelvis, waist_frame * Vector3d (0.0, 0.26, 0.0));
    const int chest = skeleton.addJoint (waist, chest_frame * Vector3d (0.0, 0.26, 0.0));
    skeleton.addLimb ({pelvis, waist, chest}, 0.13);

    const double nod = angle (0.0, -25.0, 25.0);
    const double tilt = angle (0.0, -20.0, 20.0);
    const Eigen::Matrix3d head_frame = chest_frame * rotationX (nod) * rotationZ (tilt);
    const int head = skeleton.addJoint (chest, head_frame * Vector3d (0.0, 0.32, 0.0));
    skeleton.addLimb ({chest, head}, 0.1);

    const Vector3d down (0.0, -1.0, 0.0);
    for (const double side : {1.0, -1.0})
    {
      const double arm_flexion = angle (0.0, -45.0, 60.0);
      const double arm_abduction = angle (40.0, 35.0, 150.0);
      const double elbow_turn = angle (0.0, -90.0, 90.0);
      const double elbow_bend = angle (15.0, 0.0, 110.0);
      const int shoulder = skeleton.addJoint (chest, chest_frame * Vector3d (side * 0.26, -0.03, 0.0));
      const Eigen::Matrix3d upper_arm = chest_frame * rotationX (arm_flexion) * rotationZ (side * arm_abduction);
      const int elbow = skeleton.addJoint (shoulder, 0.3 * (upper_arm * down));
      const Eigen::Matrix3d forearm = upper_arm * rotationY (elbow_turn) * rotationX (elbow_bend);
      const int wrist = skeleton.addJoint (elbow, 0.28 * (forearm * down));
      skeleton.addLimb ({chest, shoulder, elbow, wrist}, 0.065);

      const double leg_flexion = angle (0.0, -30.0, 70.0);
      const double leg_abduction = angle (8.0, 4.0, 35.0);
      const double knee_bend = angle (5.0, 0.0, 100.0);
      const int hip = skeleton.addJoint (pelvis, Vector3d (side * 0.11, -0.03, 0.0));
      const Eigen::Matrix3d thigh = rotationX (leg_flexion) * rotationZ (side * leg_abduction);
      const int knee = skeleton.addJoint (hip, 0.45 * (thigh * down));
      const Eigen::Matrix3d shin = thigh * rotationX (-knee_bend);
      const int ankle = skeleton.addJoint (knee, 0.43 * (shin * down));
      skeleton.addLimb ({pelvis, hip, knee, ankle}, 0.075);
    }
    return skeleton;
  };
  return synthetic::skeletonSurface (posedSkeleton (build, member, random, 0.05), 0.026 / resolution);
}

/** quadruped: a four-legged animal of capsules (body, neck, head, legs, tail); the pose bends
  * the body, turns neck, head and tail and swings and bends the legs. */
TriangleMesh
makeQuadruped (int member, int /*members*/, int resolution, Random &random)
{
  // x forward, y up, z the animal's left.
  auto build = [] (PoseAngles &angle) {
    Skeleton skeleton;
    skeleton.blend = 0.04;
    const double body_turn = angle (0.0, -25.0, 25.0);
    const double body_arch = angle (0.0, -10.0, 10.0);
    const Eigen::Matrix3d front_frame = rotationY (0.5 * body_turn) * rotationZ (0.5 * body_arch);
    const Eigen::Matrix3d back_frame = front_frame.transpose ();
    const int middle = skeleton.addJoint (Vector3d (0.0, 0.75, 0.0));
    const int front = skeleton.addJoint (middle, front_frame * Vector3d (0.45, 0.0, 0.0));
    const int back = skeleton.addJoint (middle, back_frame * Vector3d (-0.45, 0.0, 0.0));
    skeleton.addLimb ({back, middle, front}, 0.17);

    const double neck_turn = angle (0.0, -45.0, 45.0);
    const double neck_raise = angle (45.0, 15.0, 75.0);
    const double head_turn = angle (0.0, -30.0, 30.0);
    const double head_raise = angle (-60.0, -100.0, -30.0);
    const Eigen::Matrix3d neck_frame = front_frame * rotationY (neck_turn) * rotationZ (neck_raise);
    const int neck_end = skeleton.addJoint (front, neck_frame * Vector3d (0.38, 0.0, 0.0));
    skeleton.addLimb ({front, neck_end}, 0.075);
    const Eigen::Matrix3d head_frame = neck_frame * rotationY (head_turn) * rotationZ (head_raise);
    const int head = skeleton.addJoint (neck_end, head_frame * Vector3d (0.26, 0.0, 0.0));
    skeleton.addLimb ({neck_end, head}, 0.1);

    const Vector3d down (0.0, -1.0, 0.0);
    for (const bool is_front : {true, false})
      for (const double side : {1.0, -1.0})
      {
        const double swing = angle (0.0, -35.0, 35.0);
        const double splay = angle (6.0, 3.0, 18.0);
        const double knee_bend = angle (10.0, 0.0, 70.0);
        const int end = is_front ? front : back;
        const Eigen::Matrix3d &frame = is_front ? front_frame : back_frame;
        const int hip = skeleton.addJoint (end, frame * Vector3d (0.0, -0.06, side * 0.11));
        const Eigen::Matrix3d upper = frame * rotationZ (swing) * rotationX (-side * splay);
        const int knee = skeleton.addJoint (hip, 0.32 * (upper * down));
        // Front knees bend the paw backwards, hind ones forwards.
        const Eigen::Matrix3d lower = upper * rotationZ (is_front ? -knee_bend : knee_bend);
        const int paw = skeleton.addJoint (knee, 0.3 * (lower * down));
        skeleton.addLimb ({end, hip, knee, paw}, 0.065);
      }

    const double tail_turn = angle (0.0, -40.0, 40.0);
    const double tail_raise = angle (35.0, -20.0, 70.0);
    const double tail_curl_turn = angle (0.0, -40.0, 40.0);
    const double tail_curl_raise = angle (0.0, -40.0, 40.0);
    const Eigen::Matrix3d tail_root = back_frame * rotationY (tail_turn) * rotationZ (-tail_raise);
    const int tail_middle = skeleton.addJoint (back, tail_root * Vector3d (-0.28, 0.0, 0.0));
    const Eigen::Matrix3d tail_tip = tail_root * rotationY (tail_curl_turn) * rotationZ (-tail_curl_raise);
    const int tail_end = skeleton.addJoint (tail_middle, tail_tip * Vector3d (-0.28, 0.0, 0.0));
    skeleton.addLimb ({back, tail_middle, tail_end}, 0.055);
    return skeleton;
  };
  return synthetic::skeletonSurface (posedSkeleton (build, member, random, 0.05), 0.027 / resolution);
}

struct ShapeClass
{
  const char *name;
  TriangleMesh (*make) (int member, int members, int resolution, Random &random);
};

const ShapeClass shape_classes[] = {{"sheet", makeSheet}, {"strip", makeStrip},   {"tube", makeTube},
                                    {"star", makeStar},   {"figure", makeFigure}, {"quadruped", makeQuadruped}};
} // namespace

bool
makeSyntheticCollection (const SyntheticCollectionOptions &options, std::vector<SyntheticShape> &collection,
                         std::string &error)
{
  if (options.members_per_class < 1 || options.resolution < 1)
  {
    error = "the synthetic collection's members per class (" + std::to_string (options.members_per_class) +
            ") and resolution (" + std::to_string (options.resolution) + ") must be at least 1";
    return false;
  }
  std::vector<SyntheticShape> shapes;
  unsigned stream = 0;
  for (const auto &shape_class : shape_classes)
  {
    for (int member = 0; member < options.members_per_class; ++member)
    {
      // One random stream per (seed, class, member): a member does not depend on the others.
      Random random (options.seed, stream, static_cast<unsigned> (member));
      TriangleMesh mesh = shape_class.make (member, options.members_per_class, options.resolution, random);
      synthetic::placeAtRandom (mesh, random);
      shapes.push_back (
          {shape_class.name + std::to_string (member), shape_class.name, synthetic::toPolygonMesh (mesh)});
    }
    ++stream;
  }
  collection = std::move (shapes);
  return true;
}

bool
writeSyntheticCollection (const std::vector<SyntheticShape> &shapes, const std::string &folder, std::string &error)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories (folder, ec);
  if (ec || !fs::is_directory (folder))
  {
    error =
        "cannot create folder '" + folder + "'" + (ec ? ": " + ec.message () : "") + "; choose another output folder";
    return false;
  }
  for (const auto &shape : shapes)
  {
    const std::string path = (fs::path (folder) / (shape.name + ".ply")).string ();
    auto write_ply = [&shape] (const std::string &temporary) {
      return pcl::io::savePLYFileBinary (temporary, shape.mesh) == 0;
    };
    if (!writeFileAtomically (path, write_ply, error))
      return false;
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
