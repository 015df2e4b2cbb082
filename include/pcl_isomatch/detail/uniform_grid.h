#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Points sorted into cubic cells of one size: fixed-radius neighbour queries in time
  * proportional to the points nearby, for point sets of even density such as sampled surfaces.
  *
  * Only non-empty cells are stored, in a hash table keyed by their integer coordinates (21 bits
  * per axis, relative to the smallest coordinates; larger coordinates are clamped, which merges
  * far cells but loses no neighbour). Each cell lists the non-empty cells touching it, itself
  * included: every point closer than the cell size to a point of the cell lies in one of them.
  * A point's cell is computed in double precision, so that the cells of two points closer than
  * the cell size differ by at most one along each axis.
  *
  * Squared distances are computed in float exactly as FLANN's L2_Simple does (pcl::search::KdTree),
  * ((dx² + dy²) + dz²), so the answers of the queries below agree with a k-d tree's bit for bit.
  */
class UniformGrid
{
public:
  using Index = std::uint32_t;
  static constexpr Index kNone = std::numeric_limits<Index>::max ();

  /** \brief An empty grid. */
  UniformGrid () = default;

  /** \brief Sort points into cells.
      * \param[in] points finite positions (the grid keeps a copy and refers to them by their
      * position here)
      * \param[in] cell_size the side of the cells, positive and finite
      */
  UniformGrid (const std::vector<Eigen::Vector3f> &points, double cell_size);

  /** \brief Sort points into cells of a size that puts about \a points_per_cell points in a
      * non-empty cell (the size is found by three trial counts of the non-empty cells).
      * \param[in] points finite positions, at least one
      * \param[in] points_per_cell the aim, positive
      */
  static UniformGrid
  forSurface (const std::vector<Eigen::Vector3f> &points, double points_per_cell);

  /** \brief The squared distance from \a a to \a b, as a k-d tree computes it. */
  static float
  squaredDistance (const Eigen::Vector3f &a, const Eigen::Vector3f &b)
  {
    const float dx = a.x () - b.x (), dy = a.y () - b.y (), dz = a.z () - b.z ();
    float sum = dx * dx;
    sum += dy * dy;
    sum += dz * dz;
    return sum;
  }

  /** \brief The number of non-empty cells. */
  std::size_t
  getNumberOfCells () const
  {
    return cell_keys_.size ();
  }

  /** \brief The side of the cells. */
  double
  getCellSize () const
  {
    return cell_size_;
  }

  /** \brief The cell of point \a point. */
  Index
  cellOf (Index point) const
  {
    return cell_of_[point];
  }

  /** \brief The points of cell \a cell, in increasing order: [pointsBegin (cell), pointsEnd (cell)). */
  const Index *
  pointsBegin (Index cell) const
  {
    return sorted_points_.data () + point_offsets_[cell];
  }

  /** \brief One past the last point of cell \a cell. */
  const Index *
  pointsEnd (Index cell) const
  {
    return sorted_points_.data () + point_offsets_[cell + 1];
  }

  /** \brief The non-empty cells touching cell \a cell, itself included. */
  const Index *
  touchingBegin (Index cell) const
  {
    return touching_.data () + touching_offsets_[cell];
  }

  /** \brief One past the last cell touching cell \a cell. */
  const Index *
  touchingEnd (Index cell) const
  {
    return touching_.data () + touching_offsets_[cell + 1];
  }

  /** \brief A radius around \a position within which every point lies in a cell touching
      * the cell \a position falls in: the cell size plus the distance to that cell's nearest
      * face, a little reduced against round-off. */
  double
  coveredRadius (const Eigen::Vector3f &position) const;

  /** \brief The non-empty cells meeting the cube of half side \a radius around
      * \a position: every point within \a radius of \a position lies in one of them.
      * \param[in] position the centre of the query
      * \param[in] radius the half side, non-negative
      * \param[out] cells the cells, in no particular order
      */
  void
  cellsNear (const Eigen::Vector3f &position, double radius, std::vector<Index> &cells) const;

  /** \brief The squared distance from point \a point to its \a count-th nearest point,
      * itself included (count 1 gives 0): the (count)-th smallest of the squared distances to
      * all points; +inf if there are fewer points.
      * \param[in] point a point of the grid
      * \param[in] count at least 1
      * \param[in,out] cells scratch space for the cells searched
      * \param[in,out] nearest scratch space for the smallest squared distances
      */
  float
  nearestSquaredDistance (Index point, std::size_t count, std::vector<Index> &cells, std::vector<float> &nearest) const;

  /** \brief The points whose squared distance to point \a point is at most radius² (in
      * float; itself included), in no particular order, with those squared distances.
      * \param[in] point a point of the grid
      * \param[in] radius the radius, non-negative
      * \param[out] neighbours the points
      * \param[out] squared_distances their squared distances
      * \param[in,out] cells scratch space for the cells searched
      */
  void
  radiusSearch (Index point, double radius, std::vector<Index> &neighbours, std::vector<float> &squared_distances,
                std::vector<Index> &cells) const;

private:
  using Key = std::uint64_t;

  /** \brief Integer cell coordinates of a position, clamped to the 21-bit range. */
  void
  coordinates (const Eigen::Vector3f &position, std::int64_t (&c)[3]) const;

  static Key
  pack (std::int64_t x, std::int64_t y, std::int64_t z);

  /** \brief The cell with \a key, or kNone. */
  Index
  find (Key key) const;

  std::vector<Eigen::Vector3f> points_;
  double cell_size_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero ();
  std::vector<Index> cell_of_;
  /** The points cell by cell, and their positions in that order (scanned contiguously). */
  std::vector<Index> sorted_points_;
  std::vector<Eigen::Vector3f> sorted_positions_;
  std::vector<Index> point_offsets_;
  std::vector<Key> cell_keys_;
  std::vector<Index> touching_;
  std::vector<Index> touching_offsets_;
  /** Open addressing with linear probing: (key, cell) pairs, kEmptyKey where free. */
  std::vector<std::pair<Key, Index>> table_;
};
} // namespace isomatch
} // namespace pcl
