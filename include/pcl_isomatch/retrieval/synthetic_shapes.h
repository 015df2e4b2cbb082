#pragma once

#include <pcl/PolygonMesh.h>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief One member of the synthetic collection. */
struct SyntheticShape
{
  std::string name;       ///< class name + member index, e.g. "sheet2" (also the file stem)
  std::string class_name; ///< e.g. "sheet"; equals classFromFileName (name)
  pcl::PolygonMesh mesh;  ///< one connected, consistently wound triangle mesh (x, y, z only)
};

/** \brief How to generate the synthetic collection. */
struct SyntheticCollectionOptions
{
  int members_per_class = 4; ///< members of every class, at least 1
  unsigned seed = 0;         ///< the same seed gives the same collection
  int resolution = 1;        ///< mesh density multiplier: edge length / resolution, so the
                             ///< vertex count grows as resolution² (2k–20k vertices at 1)
};

/** \brief A retrieval test collection of near-isometric deformations, built from closed forms.
  *
  * Classes, in this order (member 0 is the neutral pose, the others are drawn from the seed):
  *  - sheet:     a 1.414 × 1 sheet, flat or rolled into a cylinder section of 90°–315°
  *               (folded along its mesh columns only, so every edge length is kept exactly);
  *  - strip:     a 4.8 × 0.4 strip, flat or bent sideways along a planar curve (exact, as sheet);
  *  - tube:      a capped tube 3.2 long, radius 0.14, straight or bent along an arc of 45°–270°;
  *  - star:      three capped tubes joined at a centre, each arm swung and bent at its middle;
  *  - figure:    a humanoid of capsules (torso, head, two arms, two legs) in a random pose;
  *  - quadruped: a four-legged animal of capsules (body, neck, head, legs, tail) in a random pose.
  * Sheet and strip are open discs; the others are the zero level set of a smooth union of
  * capsules, meshed by marching tetrahedra: closed, genus 0, outward-facing. Poses keep parts
  * that are far apart along the skeleton at least ~3 % of the shape size apart, so no surface
  * touches itself. Each member is then rotated at random, scaled by a factor in [0.5, 2] and
  * translated, so a method must be invariant to similarity transforms.
  *
  * The same options give the same meshes. A member depends on the seed, its class, its index
  * and members_per_class (roll and bend angles are spread over the members).
  * \param[in] options members per class, seed and mesh resolution
  * \param[out] shapes the shapes grouped by class
  * \param[out] error one line, set when false is returned
  * \return false when an option is below 1
  */
bool
makeSyntheticCollection (const SyntheticCollectionOptions &options, std::vector<SyntheticShape> &shapes,
                         std::string &error);

/** \brief Write each shape as a binary PLY file `<folder>/<name>.ply`, creating the folder if
  * missing. Files are written atomically (writeFileAtomically).
  * \param[in] shapes the shapes to write
  * \param[in] folder the output folder
  * \param[out] error one line saying what failed, set when false is returned
  * \return true when every file was written
  */
bool
writeSyntheticCollection (const std::vector<SyntheticShape> &shapes, const std::string &folder, std::string &error);
} // namespace isomatch
} // namespace pcl
