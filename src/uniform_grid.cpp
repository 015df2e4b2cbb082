#include <pcl_isomatch/detail/uniform_grid.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl
{
namespace isomatch
{
namespace
{
constexpr std::int64_t kMaxCoordinate = (std::int64_t{1} << 21) - 1;
constexpr std::uint64_t kEmptyKey = std::numeric_limits<std::uint64_t>::max ();

/** The first slot of a key in an open-addressing table of mask + 1 (a power of two) slots. */
inline std::size_t
firstSlot (std::uint64_t key, std::size_t mask)
{
  return static_cast<std::size_t> ((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
}
} // namespace

UniformGrid::UniformGrid (const std::vector<Eigen::Vector3f> &points, double cell_size)
    : points_ (points), cell_size_ (cell_size)
{
  if (points.empty ())
  {
    point_offsets_.assign (1, 0);
    touching_offsets_.assign (1, 0);
    return;
  }
  Eigen::Vector3f lowest = points.front ();
  for (const Eigen::Vector3f &p : points)
    lowest = lowest.cwiseMin (p);
  origin_ = lowest.cast<double> ();

  // Sort the points by cell key (ties by point), then number the distinct keys.
  std::vector<std::pair<Key, Index>> keyed (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
  {
    std::int64_t c[3];
    coordinates (points[i], c);
    keyed[i] = {pack (c[0], c[1], c[2]), static_cast<Index> (i)};
  }
  std::sort (keyed.begin (), keyed.end ());
  cell_of_.resize (points.size ());
  sorted_points_.resize (points.size ());
  sorted_positions_.resize (points.size ());
  for (std::size_t s = 0; s < keyed.size (); ++s)
  {
    if (cell_keys_.empty () || cell_keys_.back () != keyed[s].first)
    {
      cell_keys_.push_back (keyed[s].first);
      point_offsets_.push_back (static_cast<Index> (s));
    }
    cell_of_[keyed[s].second] = static_cast<Index> (cell_keys_.size () - 1);
    sorted_points_[s] = keyed[s].second;
    sorted_positions_[s] = points[keyed[s].second];
  }
  point_offsets_.push_back (static_cast<Index> (points.size ()));

  std::size_t slots = 1;
  while (slots < 2 * cell_keys_.size ())
    slots *= 2;
  table_.assign (slots, {kEmptyKey, kNone});
  for (std::size_t cell = 0; cell < cell_keys_.size (); ++cell)
  {
    std::size_t slot = firstSlot (cell_keys_[cell], slots - 1);
    while (table_[slot].first != kEmptyKey)
      slot = (slot + 1) & (slots - 1);
    table_[slot] = {cell_keys_[cell], static_cast<Index> (cell)};
  }

  touching_offsets_.assign (1, 0);
  for (const Key key : cell_keys_)
  {
    const auto x = static_cast<std::int64_t> (key >> 42);
    const auto y = static_cast<std::int64_t> ((key >> 21) & kMaxCoordinate);
    const auto z = static_cast<std::int64_t> (key & kMaxCoordinate);
    for (std::int64_t nx = std::max<std::int64_t> (x - 1, 0); nx <= std::min (x + 1, kMaxCoordinate); ++nx)
      for (std::int64_t ny = std::max<std::int64_t> (y - 1, 0); ny <= std::min (y + 1, kMaxCoordinate); ++ny)
        for (std::int64_t nz = std::max<std::int64_t> (z - 1, 0); nz <= std::min (z + 1, kMaxCoordinate); ++nz)
        {
          const Index cell = find (pack (nx, ny, nz));
          if (cell != kNone)
            touching_.push_back (cell);
        }
    touching_offsets_.push_back (static_cast<Index> (touching_.size ()));
  }
}

UniformGrid
UniformGrid::forSurface (const std::vector<Eigen::Vector3f> &points, double points_per_cell)
{
  Eigen::Vector3f lowest = points.front (), highest = points.front ();
  for (const Eigen::Vector3f &p : points)
  {
    lowest = lowest.cwiseMin (p);
    highest = highest.cwiseMax (p);
  }
  const Eigen::Vector3d origin = lowest.cast<double> ();
  const double extent = std::max (static_cast<double> ((highest - lowest).maxCoeff ()), 1e-30);
  const double n = static_cast<double> (points.size ());
  // The points per non-empty cell grow with the cell size h, as h² on a surface once cells are
  // much wider than the spacing, faster near it. Start from a surface of area extent², then
  // correct h twice by the growth measured between trials (a count of distinct cells each, in
  // a hash set: sorting the keys costs several times more).
  std::size_t slots = 1;
  while (slots < 2 * points.size ())
    slots *= 2;
  std::vector<Key> seen (slots);
  const auto pointsPerCell = [&] (double cell_size) {
    std::fill (seen.begin (), seen.end (), kEmptyKey);
    std::size_t cells = 0;
    for (const Eigen::Vector3f &p : points)
    {
      std::int64_t c[3];
      for (int axis = 0; axis < 3; ++axis)
        c[axis] = std::min (static_cast<std::int64_t> ((p[axis] - origin[axis]) / cell_size), kMaxCoordinate);
      const Key key = pack (c[0], c[1], c[2]);
      std::size_t slot = firstSlot (key, slots - 1);
      while (seen[slot] != kEmptyKey && seen[slot] != key)
        slot = (slot + 1) & (slots - 1);
      if (seen[slot] == kEmptyKey)
      {
        seen[slot] = key;
        ++cells;
      }
    }
    return n / static_cast<double> (cells);
  };
  double size = extent * std::sqrt (points_per_cell / n), found = pointsPerCell (size), growth = 2.0;
  for (int correction = 0; correction < 2; ++correction)
  {
    const double next = size * std::pow (points_per_cell / found, 1.0 / growth);
    const double next_found = pointsPerCell (next);
    if (next_found != found && next != size)
      growth = std::min (std::max (std::log (next_found / found) / std::log (next / size), 1.0), 3.0);
    size = next;
    found = next_found;
  }
  return UniformGrid (points, size);
}

void
UniformGrid::coordinates (const Eigen::Vector3f &position, std::int64_t (&c)[3]) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double cell = std::floor ((static_cast<double> (position[axis]) - origin_[axis]) / cell_size_);
    c[axis] = static_cast<std::int64_t> (std::min (std::max (cell, 0.0), static_cast<double> (kMaxCoordinate)));
  }
}

UniformGrid::Key
UniformGrid::pack (std::int64_t x, std::int64_t y, std::int64_t z)
{
  return (static_cast<Key> (x) << 42) | (static_cast<Key> (y) << 21) | static_cast<Key> (z);
}

UniformGrid::Index
UniformGrid::find (Key key) const
{
  if (table_.empty ())
    return kNone;
  const std::size_t mask = table_.size () - 1;
  for (std::size_t slot = firstSlot (key, mask);; slot = (slot + 1) & mask)
  {
    if (table_[slot].first == key)
      return table_[slot].second;
    if (table_[slot].first == kEmptyKey)
      return kNone;
  }
}

double
UniformGrid::coveredRadius (const Eigen::Vector3f &position) const
{
  std::int64_t c[3];
  coordinates (position, c);
  double covered = std::numeric_limits<double>::infinity ();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double low = origin_[axis] + static_cast<double> (c[axis]) * cell_size_;
    const double p = position[axis];
    // Beyond the clamped range the cell reaches farther than computed here: conservative.
    covered = std::min (covered, cell_size_ + std::min (p - low, low + cell_size_ - p));
  }
  return std::max (covered - 1e-6 * cell_size_, 0.0);
}

void
UniformGrid::cellsNear (const Eigen::Vector3f &position, double radius, std::vector<Index> &cells) const
{
  cells.clear ();
  // A slightly larger cube absorbs the round-off of the bounds.
  const double reach = radius * (1.0 + 1e-7) + 1e-7 * cell_size_;
  std::int64_t low[3], high[3];
  double volume = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double p = position[axis];
    const auto bound = [&] (double coordinate) {
      const double cell = std::floor ((coordinate - origin_[axis]) / cell_size_);
      return static_cast<std::int64_t> (std::min (std::max (cell, 0.0), static_cast<double> (kMaxCoordinate)));
    };
    low[axis] = bound (p - reach);
    high[axis] = bound (p + reach);
    volume *= static_cast<double> (high[axis] - low[axis] + 1);
  }
  // A cube holding more cells than exist (a far outlier's query): every cell is nearer to list.
  if (volume > static_cast<double> (cell_keys_.size ()))
  {
    cells.resize (cell_keys_.size ());
    for (std::size_t cell = 0; cell < cells.size (); ++cell)
      cells[cell] = static_cast<Index> (cell);
    return;
  }
  for (std::int64_t x = low[0]; x <= high[0]; ++x)
    for (std::int64_t y = low[1]; y <= high[1]; ++y)
      for (std::int64_t z = low[2]; z <= high[2]; ++z)
      {
        const Index cell = find (pack (x, y, z));
        if (cell != kNone)
          cells.push_back (cell);
      }
}
float
UniformGrid::nearestSquaredDistance (Index point, std::size_t count, std::vector<Index> &cells,
                                     std::vector<float> &nearest) const
{
  const Eigen::Vector3f p = points_[point];
  // Search a cube, keeping the `count` smallest squared distances in increasing order; when the
  // largest of them lies well inside the cube's inscribed ball, no point outside can be nearer.
  // Else double the cube. The first cube is the block of cells touching the point's own.
  nearest.resize (count);
  double radius = coveredRadius (p);
  const Index *first = touchingBegin (cell_of_[point]), *last = touchingEnd (cell_of_[point]);
  for (;;)
  {
    std::size_t found = 0;
    for (const Index *cell = first; cell != last; ++cell)
      for (Index s = point_offsets_[*cell]; s < point_offsets_[*cell + 1]; ++s)
      {
        const float d = squaredDistance (p, sorted_positions_[s]);
        if (found == count && !(d < nearest[count - 1]))
          continue;
        // Insertion into the sorted prefix: count is small (the eSIG's k + 1).
        std::size_t slot = found < count ? found++ : count - 1;
        for (; slot > 0 && d < nearest[slot - 1]; --slot)
          nearest[slot] = nearest[slot - 1];
        nearest[slot] = d;
      }
    const bool everything = static_cast<std::size_t> (last - first) == getNumberOfCells ();
    if (found == count && (everything || nearest[count - 1] <= radius * radius * (1.0 - 1e-5)))
      return nearest[count - 1];
    if (everything)
      return std::numeric_limits<float>::infinity ();
    radius = 2.0 * std::max (radius, cell_size_);
    cellsNear (p, radius, cells);
    first = cells.data ();
    last = cells.data () + cells.size ();
  }
}

void
UniformGrid::radiusSearch (Index point, double radius, std::vector<Index> &neighbours,
                           std::vector<float> &squared_distances, std::vector<Index> &cells) const
{
  const Eigen::Vector3f p = points_[point];
  const Index *first = touchingBegin (cell_of_[point]), *last = touchingEnd (cell_of_[point]);
  if (radius > coveredRadius (p))
  {
    cellsNear (p, radius, cells);
    first = cells.data ();
    last = cells.data () + cells.size ();
  }
  neighbours.clear ();
  squared_distances.clear ();
  const auto squared_radius = static_cast<float> (radius * radius);
  for (const Index *cell = first; cell != last; ++cell)
    for (Index s = point_offsets_[*cell]; s < point_offsets_[*cell + 1]; ++s)
    {
      const float d = squaredDistance (p, sorted_positions_[s]);
      if (d <= squared_radius)
      {
        neighbours.push_back (sorted_points_[s]);
        squared_distances.push_back (d);
      }
    }
}
} // namespace isomatch
} // namespace pcl
