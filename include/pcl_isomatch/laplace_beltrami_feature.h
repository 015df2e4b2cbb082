#pragma once

#include <pcl_isomatch/laplacian_eigenpairs.h>
#include <pcl_isomatch/point_cloud_laplacian.h>

#include <pcl/Vertices.h>
#include <pcl/features/feature.h>

#include <memory>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Neighbours of the normal estimation of a cloud that has no normals, as loadSurface. */
constexpr int kDefaultLaplacianNormalNeighbours = 16;

/** \brief What the spectral features share: the Laplace–Beltrami eigenpairs of the input.
  *
  * With setInputPolygons () the input is a mesh's vertices and the operator is the cotangent
  * Laplacian of its triangles (buildMeshLaplacian); without, the input is a point cloud and the
  * operator comes from local tangent-plane triangulations of getKSearch () neighbours
  * (buildPointCloudLaplacian). A cloud's normals come from the point type (PointNormal), else
  * from setInputNormals (), else they are estimated (pcl::NormalEstimation). The whole input
  * cloud is the surface; the indices, if any, only choose the points a per-point feature is
  * evaluated at. Eigenpairs computed once can be handed to another feature with setEigenpairs ().
  */
template <typename PointInT, typename PointOutT>
class LaplaceBeltramiFeature : public pcl::Feature<PointInT, PointOutT>
{
public:
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;

  LaplaceBeltramiFeature ()
  {
    this->k_ = kDefaultLaplacianNeighbours;
    this->search_radius_ = 0;
  }

  /** \brief Treat the input as a mesh's vertices with these faces (polygons of three or more
      * corners, indices into the input cloud).
      */
  void
  setInputPolygons (const std::vector<pcl::Vertices> &polygons)
  {
    polygons_ = polygons;
    eigenpairs_.reset ();
  }

  /** \brief Normals of a cloud whose point type has none; else they are estimated. */
  void
  setInputNormals (const pcl::PointCloud<pcl::Normal>::ConstPtr &normals)
  {
    normals_ = normals;
    eigenpairs_.reset ();
  }

  /** \brief Set how many eigenpairs (the zero one included) the feature uses.
      * \param[in] count at least 2 (each feature sets its own default)
      */
  void
  setNumberOfEigenpairs (int count)
  {
    eigenpair_count_ = count;
    eigenpairs_.reset ();
  }

  /** \brief The number of eigenpairs the feature uses. */
  int
  getNumberOfEigenpairs () const
  {
    return eigenpair_count_;
  }

  /** \brief Use eigenpairs computed before (of the same input), instead of computing them. */
  void
  setEigenpairs (const std::shared_ptr<const LaplacianEigenpairs> &eigenpairs)
  {
    eigenpairs_ = eigenpairs;
  }

  /** \brief The eigenpairs of the last compute (null before one succeeded). */
  std::shared_ptr<const LaplacianEigenpairs>
  getEigenpairs () const
  {
    return eigenpairs_;
  }

protected:
  /** \brief Compute the eigenpairs unless they were given; PCL_ERROR and false on failure. */
  bool
  computeEigenpairs ();

  /** \brief The eigenpairs' row of each index, −1 for a point the operator left out. */
  std::vector<int>
  rowsOfIndices () const;

  /** \brief One output point per index: the next row of \a values for each index that has a
      * row (in order), NaN for the others, which make the output not dense.
      */
  void
  writePerPoint (const Eigen::MatrixXd &values, const std::vector<int> &rows_of_indices, PointCloudOut &output) const;

  /** \brief Report \a what with PCL_ERROR and leave \a output empty, as PCL's features do. */
  void
  fail (const std::string &what, PointCloudOut &output) const;

  int eigenpair_count_ = 51;

private:
  std::vector<pcl::Vertices> polygons_;
  pcl::PointCloud<pcl::Normal>::ConstPtr normals_;
  std::shared_ptr<const LaplacianEigenpairs> eigenpairs_;
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/laplace_beltrami_feature.hpp>
#endif
