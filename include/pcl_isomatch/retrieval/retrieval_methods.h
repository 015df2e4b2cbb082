#pragma once

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/retrieval/shape_descriptor.h>
#include <pcl_isomatch/signature_matrix.h>
#include <pcl_isomatch/signature_options.h>
#include <pcl_isomatch/signature_pipeline.h>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief The signatures computed for one surface so far, keyed by
  * describeSignatureParameters () of their settings. */
using ComputedSignatures = std::map<std::string, SignatureResult>;

/** \brief The Laplace–Beltrami eigenpairs computed for one surface so far, keyed by their count. */
using ComputedEigenpairs = std::map<int, LaplacianEigenpairs>;

/** \brief A shape as the methods describe it: its oriented points and, when they were sampled
  * from a mesh, the mesh itself and its own area (SurfaceLoadingReport::mesh_area). Methods that
  * compare sizes take that exact area; for a cloud (mesh_area 0) they estimate it from the points.
  * The spectral methods take the mesh's cotangent Laplacian, or for a cloud the points' own.
  *
  * Several methods build on one signature: fps and fps_area on the same histograms, g2fps and
  * hamza03 on the same GDM of 1024 points. When \a computed is set, each signature a method
  * computes is kept there and the next method that needs it takes it instead of computing it
  * again, the same bits. Like the surface itself, it belongs to one thread at a time.
  */
struct ShapeSurface
{
  pcl::PointCloud<pcl::PointNormal>::ConstPtr points;
  double mesh_area = 0.0;
  /** Null: every method computes its own signature. */
  std::shared_ptr<ComputedSignatures> computed;
  /** The mesh the points were sampled from; null for a cloud. */
  pcl::PolygonMesh::ConstPtr mesh;
  /** Null: every spectral method computes its own eigenpairs. */
  std::shared_ptr<ComputedEigenpairs> eigenpairs;
};

/** \brief One row of the paper's Table 1: how a shape is described and how two are compared. */
class RetrievalMethod
{
public:
  using Ptr = std::shared_ptr<RetrievalMethod>;
  virtual ~RetrievalMethod () = default;

  /** \brief The short name used by -methods and in file names, e.g. "fps". */
  virtual std::string
  getName () const = 0;

  /** \brief The name of Table 1, e.g. "Our method FPS". */
  virtual std::string
  getTitle () const = 0;

  /** \brief Every parameter the descriptor depends on; descriptors cached under other
    * parameters are never reused.
    */
  virtual std::string
  describeParameters () const = 0;

  /** \brief How many global values (ShapeDescriptor::global) the descriptors hold. */
  virtual int
  getGlobalValueCount () const
  {
    return 0;
  }

  /** \brief Compute the descriptor of one surface (thread-safe, deterministic). */
  virtual bool
  describe (const ShapeSurface &surface, ShapeDescriptor &descriptor, std::string &error) const = 0;

  /** \brief The all-against-all dissimilarity of descriptors (symmetric, zero diagonal), on
    * \a threads threads (0 = all cores), the same for any thread count.
    */
  virtual bool
  dissimilarityMatrix (const std::vector<ShapeDescriptor> &descriptors, int threads, Eigen::MatrixXd &dissimilarity,
                       std::string &error) const = 0;

  /** \brief The dissimilarity of every query's descriptor to every gallery descriptor, queries ×
    * gallery, on \a threads threads (0 = all cores), the same for any thread count; entry (q, g)
    * compares the two as dissimilarityMatrix compares a pair (up to the rounding of a sum when
    * the comparison runs the other way round).
    */
  virtual bool
  queryDissimilarityMatrix (const std::vector<ShapeDescriptor> &queries, const std::vector<ShapeDescriptor> &gallery,
                            int threads, Eigen::MatrixXd &dissimilarity, std::string &error) const = 0;
};

/** \brief The names -methods accepts: the paper's Table 1 in its order, PCL's ESF, then our method
  * with the surface area as a size cue (fps_area, for collections in one unit of length) and the
  * area alone (area), which shows how far size by itself separates a collection's classes. */
std::vector<std::string>
retrievalMethodNames ();

/** \brief Make a method by name.
  * \param[in] name one of retrievalMethodNames ()
  * \param[in] options the signature options (N, B, eSIG, seed…) that the method uses
  * \param[out] error one line listing the known names when \a name is unknown
  * \return the method, or nullptr
  */
RetrievalMethod::Ptr
makeRetrievalMethod (const std::string &name, const SignatureOptions &options, std::string &error);
} // namespace isomatch
} // namespace pcl
