#pragma once

#include <pcl/filters/filter_indices.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Thin a point cloud to an evenly spread subset of at most M points: a greedy
  * Poisson-disk sample.
  *
  * For a radius ρ, the points are visited in a fixed pseudo-random order and a point is kept
  * unless a point kept before it lies closer than ρ. The kept points are therefore at least ρ
  * apart, and every dropped point lies within ρ of a kept one: an even cover whatever the
  * density of the input. The order is that of coordinateHash (), ties (coincident points) by
  * position in the input, so the kept positions do not depend on the order of the input points.
  * The radius is searched for (a few passes, each linear in the number of points) so that
  * between about 0.9·M and M points are kept. No randomness, no threads.
  *
  * A cloud of at most M finite points is returned whole. Points with a non-finite coordinate are
  * never kept.
  *
  * A pcl::FilterIndices: filter (indices) gives the kept points' cloud indices, in increasing
  * order of their position in the input indices; filter (cloud) the kept points;
  * setNegative (true) the points left out instead, and getRemovedIndices () those left out when
  * the filter was built with extract_removed_indices. Without an input cloud the output is left
  * as it is, as every PCL filter leaves it; when M is 0 it is empty, after a PCL_ERROR.
  */
template <typename PointT>
class PoissonDiskThinning : public pcl::FilterIndices<PointT>
{
public:
  using Ptr = shared_ptr<PoissonDiskThinning<PointT>>;
  using ConstPtr = shared_ptr<const PoissonDiskThinning<PointT>>;

  /** \param[in] extract_removed_indices whether getRemovedIndices () is to hold the points left out */
  explicit PoissonDiskThinning (bool extract_removed_indices = false)
      : pcl::FilterIndices<PointT> (extract_removed_indices)
  {
    this->filter_name_ = "PoissonDiskThinning";
  }

  /** \brief Set M, the largest number of points to keep.
      * \param[in] max_points at least 1 (default: no limit, every finite point is kept)
      */
  void
  setMaxPoints (std::size_t max_points)
  {
    max_points_ = max_points;
  }

  /** \brief The largest number of points to keep. */
  std::size_t
  getMaxPoints () const
  {
    return max_points_;
  }

  /** \brief The radius ρ of the last filter (): kept points are at least this far apart;
      * 0 when the input was returned whole. */
  float
  getRadius () const
  {
    return radius_;
  }

  /** \brief The key of a point's place in the visiting order: a 64-bit mix (splitmix64's
      * finaliser) of the bit patterns of its coordinates.
      * \param[in] position the point
      */
  static std::uint64_t
  coordinateHash (const Eigen::Vector3f &position);

protected:
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;
  using pcl::FilterIndices<PointT>::removed_indices_;

  /** \brief The kept points (or with setNegative (true) those left out) as cloud indices. */
  void
  applyFilter (pcl::Indices &indices) override;

private:
  /** \brief The kept points' cloud indices; false after a PCL_ERROR when M is 0. */
  bool
  choose (pcl::Indices &kept);

  /** \brief The greedy sample of \a points visited in \a order for the radius \a radius, as
      * positions in \a points. */
  static void
  thin (const std::vector<Eigen::Vector3f> &points, const std::vector<std::uint32_t> &order, float radius,
        std::vector<std::uint32_t> &kept);

  std::size_t max_points_ = std::numeric_limits<std::size_t>::max ();
  float radius_ = 0.f;
};
} // namespace isomatch
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_isomatch/impl/poisson_disk_thinning.hpp>
#endif
