#pragma once

#include <pcl/PolygonMesh.h>
#include <pcl/memory.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>

namespace pcl
{
namespace isomatch
{
/** \brief Turns a polygon mesh into an oriented point cloud ("surfelizing" in Ruggeri & Saupe).
  *
  * Samples are uniform per unit area: a triangle is drawn with probability proportional to its
  * area (cumulative areas and a binary search), then a point inside it uniformly, with the
  * square-root mapping of two uniform numbers to barycentric coordinates. Each sample's normal is
  * the unit normal of its triangle as the mesh winds it, (b - a) × (c - a); curvature is 0.
  * Polygons with more than three vertices are sampled as fans around their first vertex.
  *
  * The result depends only on the mesh, the number of samples and the seed, on every platform:
  * the generator is std::mt19937_64 and the conversion to uniform numbers is done here, because
  * std::uniform_real_distribution differs between standard libraries.
  *
  * \code
  * pcl::isomatch::SurfelSampling sampling;
  * sampling.setInputMesh (mesh);
  * sampling.setNumberOfSamples (30000);
  * pcl::PointCloud<pcl::PointNormal> surfels;
  * sampling.compute (surfels);
  * \endcode
  */
class SurfelSampling
{
public:
  using Ptr = shared_ptr<SurfelSampling>;
  using ConstPtr = shared_ptr<const SurfelSampling>;

  /** \brief Set the mesh to sample; it needs numeric x, y, z vertex fields.
    * \param[in] mesh the input mesh
    */
  void
  setInputMesh (const pcl::PolygonMesh::ConstPtr &mesh)
  {
    mesh_ = mesh;
  }

  /** \brief The mesh set by setInputMesh. */
  pcl::PolygonMesh::ConstPtr
  getInputMesh () const
  {
    return mesh_;
  }

  /** \brief Set how many points to draw (default 30000).
    * \param[in] samples the number of output points, at least 1
    */
  void
  setNumberOfSamples (std::size_t samples)
  {
    samples_ = samples;
  }

  /** \brief The number of points compute draws. */
  std::size_t
  getNumberOfSamples () const
  {
    return samples_;
  }

  /** \brief Set the seed of the random generator (default 0).
    * \param[in] seed equal seeds give equal clouds
    */
  void
  setSeed (unsigned seed)
  {
    seed_ = seed;
  }

  /** \brief The seed of the random generator. */
  unsigned
  getSeed () const
  {
    return seed_;
  }

  /** \brief Draw the samples.
    * \param[out] output getNumberOfSamples () points with unit normals; emptied on failure
    * \return false, with a PCL_ERROR, when there is no mesh, no sample is asked for, a face
    * refers to a missing vertex, or the mesh's total area is zero
    */
  bool
  compute (pcl::PointCloud<pcl::PointNormal> &output);

  /** \brief The total area of the mesh's triangles (fans of its polygons), in squared units of
    * its coordinates, as compute () summed it in double; 0 until a compute () succeeds. It is the
    * surface's exact area, which methods comparing sizes can use instead of an estimate from the
    * samples.
    */
  double
  getSurfaceArea () const
  {
    return surface_area_;
  }

  /** \brief The class name, as used in messages. */
  const std::string &
  getClassName () const
  {
    return class_name_;
  }

private:
  pcl::PolygonMesh::ConstPtr mesh_;
  std::size_t samples_ = 30000;
  unsigned seed_ = 0;
  double surface_area_ = 0;
  std::string class_name_ = "SurfelSampling";
};
} // namespace isomatch
} // namespace pcl
