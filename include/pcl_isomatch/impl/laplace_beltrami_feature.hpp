#pragma once

#include <pcl_isomatch/laplace_beltrami_feature.h>
#include <pcl_isomatch/mesh_laplacian.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>

#include <algorithm>
#include <limits>
#include <string>

namespace pcl
{
namespace isomatch
{
template <typename PointInT, typename PointOutT>
bool
LaplaceBeltramiFeature<PointInT, PointOutT>::computeEigenpairs ()
{
  if (eigenpairs_)
    return true;
  LaplaceBeltramiOperator laplacian;
  std::string error;
  bool built = false;
  if (!polygons_.empty ())
  {
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::copyPointCloud (*this->input_, vertices);
    pcl::PolygonMesh mesh;
    pcl::toPCLPointCloud2 (vertices, mesh.cloud);
    mesh.polygons = polygons_;
    built = buildMeshLaplacian (mesh, laplacian, error);
  }
  else
  {
    pcl::PointCloud<pcl::PointNormal> surface;
    if constexpr (pcl::traits::has_normal<PointInT>::value)
      pcl::copyPointCloud (*this->input_, surface);
    else
    {
      // Positions only: copyPointCloud would warn of the normal fields PointInT lacks.
      surface.resize (this->input_->size ());
      for (std::size_t i = 0; i < surface.size (); ++i)
        surface[i].getVector3fMap () = (*this->input_)[i].getVector3fMap ();
      pcl::PointCloud<pcl::Normal> estimated;
      const pcl::PointCloud<pcl::Normal> *normals = normals_.get ();
      if (!normals)
      {
        pcl::NormalEstimation<PointInT, pcl::Normal> estimation;
        estimation.setInputCloud (this->input_);
        estimation.setKSearch (kDefaultLaplacianNormalNeighbours);
        estimation.compute (estimated);
        normals = &estimated;
      }
      if (normals->size () != surface.size ())
      {
        PCL_ERROR ("[pcl::%s::compute] %zu normals for %zu points!\n", this->getClassName ().c_str (), normals->size (),
                   surface.size ());
        return false;
      }
      for (std::size_t i = 0; i < surface.size (); ++i)
        surface[i].getNormalVector3fMap () = (*normals)[i].getNormalVector3fMap ();
    }
    built = buildPointCloudLaplacian (surface, this->k_, laplacian, error);
  }
  LaplacianEigenpairs eigenpairs;
  if (!built || !computeLaplacianEigenpairs (laplacian, eigenpair_count_, eigenpairs, error))
  {
    PCL_ERROR ("[pcl::%s::compute] %s!\n", this->getClassName ().c_str (), error.c_str ());
    return false;
  }
  eigenpairs_ = std::make_shared<const LaplacianEigenpairs> (std::move (eigenpairs));
  return true;
}

template <typename PointInT, typename PointOutT>
std::vector<int>
LaplaceBeltramiFeature<PointInT, PointOutT>::rowsOfIndices () const
{
  const std::vector<int> &vertices = eigenpairs_->vertices;
  std::vector<int> rows;
  rows.reserve (this->indices_->size ());
  for (const pcl::index_t index : *this->indices_)
  {
    const auto found = std::lower_bound (vertices.begin (), vertices.end (), static_cast<int> (index));
    rows.push_back (found != vertices.end () && *found == index ? static_cast<int> (found - vertices.begin ()) : -1);
  }
  return rows;
}

template <typename PointInT, typename PointOutT>
void
LaplaceBeltramiFeature<PointInT, PointOutT>::writePerPoint (const Eigen::MatrixXd &values,
                                                            const std::vector<int> &rows_of_indices,
                                                            PointCloudOut &output) const
{
  constexpr int size = PointOutT::descriptorSize ();
  output.resize (rows_of_indices.size ());
  output.width = static_cast<std::uint32_t> (rows_of_indices.size ());
  output.height = 1;
  output.is_dense = true;
  Eigen::Index next = 0;
  for (std::size_t i = 0; i < rows_of_indices.size (); ++i)
  {
    const bool present = rows_of_indices[i] >= 0;
    output.is_dense = output.is_dense && present;
    for (int c = 0; c < size; ++c)
      output[i].histogram[c] =
          present ? static_cast<float> (values (next, c)) : std::numeric_limits<float>::quiet_NaN ();
    next += present ? 1 : 0;
  }
}

template <typename PointInT, typename PointOutT>
void
LaplaceBeltramiFeature<PointInT, PointOutT>::fail (const std::string &what, PointCloudOut &output) const
{
  PCL_ERROR ("[pcl::%s::compute] %s!\n", this->getClassName ().c_str (), what.c_str ());
  output.clear ();
}
} // namespace isomatch
} // namespace pcl
