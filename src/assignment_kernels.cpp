#include "assignment_kernels.h"

#include <algorithm>
#include <limits>

#pragma GCC diagnostic ignored "-Wpsabi" // blocks stay inside inlined helpers; see vector_blocks.h

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
constexpr float kFloatInfinity = std::numeric_limits<float>::infinity ();
constexpr double kInfinity = std::numeric_limits<double>::infinity ();

/** Each kernel keeps two independent sets of lanes, for even and odd blocks, so that a running
  * minimum waits for the previous block only every other block. */
constexpr int kChains = 2;

/** Merges the cheapest two (first, second) of some columns with those of others, lane-wise.
  * Every comparison sits inside its selection: GCC turns a comparison kept as a block of its
  * own (a mask) into scalar code when it inlines a helper into a wider ISA. On a tie of the
  * firsts the lower column wins and second = first either way. */
template <typename Value, typename Index>
inline __attribute__ ((always_inline)) void
mergeCheapestTwo (Value &first, Value &second, Index &column, const Value &other_first, const Value &other_second,
                  const Index &other_column)
{
  const Value second_if_other_wins = other_second < first ? other_second : first;
  const Value second_if_this_wins = second < other_first ? second : other_first;
  second = other_first < first ? second_if_other_wins : second_if_this_wins;
  const Index lower_column = other_column < column ? other_column : column;
  column = other_first < first ? other_column : (other_first == first ? lower_column : column);
  first = other_first < first ? other_first : first;
}

/** Merges the nearest (distance, order) of some columns with that of others, lane-wise. */
template <typename Value, typename Index>
inline __attribute__ ((always_inline)) void
mergeNearest (Value &distance, Index &order, const Value &other_distance, const Index &other_order)
{
  const Index lower_order = other_order < order ? other_order : order;
  order = other_distance < distance ? other_order : (other_distance == distance ? lower_order : order);
  distance = other_distance < distance ? other_distance : distance;
}

/** Lane-wise results merged into one, by halving the lanes. */
template <typename Value, typename Index>
inline __attribute__ ((always_inline)) CheapestTwo
reduceCheapestTwo (const Value &first, const Value &second, const Index &column)
{
  if constexpr (lanesOf<Value> () == 1)
    return {first[0], second[0], static_cast<int> (column[0])};
  else
  {
    auto half_first = lowerHalf (first);
    auto half_second = lowerHalf (second);
    auto half_column = lowerHalf (column);
    mergeCheapestTwo (half_first, half_second, half_column, upperHalf (first), upperHalf (second), upperHalf (column));
    return reduceCheapestTwo (half_first, half_second, half_column);
  }
}

template <typename Value, typename Index>
inline __attribute__ ((always_inline)) Nearest
reduceNearest (const Value &distance, const Index &order)
{
  if constexpr (lanesOf<Value> () == 1)
    return {distance[0], order[0]};
  else
  {
    auto half_distance = lowerHalf (distance);
    auto half_order = lowerHalf (order);
    mergeNearest (half_distance, half_order, upperHalf (distance), upperHalf (order));
    return reduceNearest (half_distance, half_order);
  }
}

template <int Bytes>
inline __attribute__ ((always_inline)) CheapestTwo
cheapestTwo (const float *row, const float *price, int n)
{
  using Values = Block<float, Bytes>;
  using Columns = Block<std::int32_t, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  Values first[kChains], second[kChains];
  Columns column[kChains], lane_column[kChains];
  for (int c = 0; c < kChains; ++c)
  {
    first[c] = second[c] = broadcast<Values> (kFloatInfinity);
    column[c] = broadcast<Columns> (-1);
    lane_column[c] = ascending<Columns> (c * lanes);
  }
  int j = 0;
  const auto update = [&] (int c) {
    const Values h = loadBlock<Values> (row + j) - loadBlock<Values> (price + j);
    const Values runner_up = h < first[c] ? first[c] : h;
    second[c] = runner_up < second[c] ? runner_up : second[c];
    column[c] = h < first[c] ? lane_column[c] : column[c];
    first[c] = h < first[c] ? h : first[c];
    lane_column[c] += kChains * lanes;
    j += lanes;
  };
  while (j + kChains * lanes <= n)
    for (int c = 0; c < kChains; ++c)
      update (c);
  if (j + lanes <= n)
    update (0);

  mergeCheapestTwo (first[0], second[0], column[0], first[1], second[1], column[1]);
  CheapestTwo best = reduceCheapestTwo (first[0], second[0], column[0]);
  // The remaining columns come after every lane's, so a strict comparison keeps the lowest.
  for (; j < n; ++j)
  {
    const float h = row[j] - price[j];
    if (h < best.first)
    {
      best.second = best.first;
      best.first = h;
      best.column = j;
    }
    else if (h < best.second)
      best.second = h;
  }
  return best;
}

/** cheapestTwo of two rows against the same prices, in one pass: the rows' running minima are
  * independent chains, and the price loads are shared. */
template <int Bytes>
inline __attribute__ ((always_inline)) void
cheapestTwoOfPair (const float *row_a, const float *row_b, const float *price, int n, CheapestTwo *best)
{
  using Values = Block<float, Bytes>;
  using Columns = Block<std::int32_t, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  const float *const rows[2] = {row_a, row_b};
  Values first[2], second[2];
  Columns column[2];
  for (int r = 0; r < 2; ++r)
  {
    first[r] = second[r] = broadcast<Values> (kFloatInfinity);
    column[r] = broadcast<Columns> (-1);
  }
  Columns lane_column = ascending<Columns> (0);
  int j = 0;
  for (; j + lanes <= n; j += lanes)
  {
    const Values p = loadBlock<Values> (price + j);
    for (int r = 0; r < 2; ++r)
    {
      const Values h = loadBlock<Values> (rows[r] + j) - p;
      const Values runner_up = h < first[r] ? first[r] : h;
      second[r] = runner_up < second[r] ? runner_up : second[r];
      column[r] = h < first[r] ? lane_column : column[r];
      first[r] = h < first[r] ? h : first[r];
    }
    lane_column += lanes;
  }
  for (int r = 0; r < 2; ++r)
  {
    best[r] = reduceCheapestTwo (first[r], second[r], column[r]);
    for (int k = j; k < n; ++k)
    {
      const float h = rows[r][k] - price[k];
      if (h < best[r].first)
      {
        best[r].second = best[r].first;
        best[r].first = h;
        best[r].column = k;
      }
      else if (h < best[r].second)
        best[r].second = h;
    }
  }
}

/** Bytes / 8 floats, widened exactly to a block of doubles. */
template <int Bytes>
inline __attribute__ ((always_inline)) Block<double, Bytes>
loadFloatsAsDoubles (const float *source)
{
  return __builtin_convertvector(loadBlock<Block<float, Bytes / 2>> (source), Block<double, Bytes>);
}

template <int Bytes>
inline __attribute__ ((always_inline)) double
smallestReducedCost (const float *row, const double *potential, int n)
{
  using Values = Block<double, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  Values smallest[kChains];
  for (int c = 0; c < kChains; ++c)
    smallest[c] = broadcast<Values> (kInfinity);
  int j = 0;
  const auto update = [&] (int c) {
    const Values h = loadFloatsAsDoubles<Bytes> (row + j) - loadBlock<Values> (potential + j);
    smallest[c] = h < smallest[c] ? h : smallest[c];
    j += lanes;
  };
  while (j + kChains * lanes <= n)
    for (int c = 0; c < kChains; ++c)
      update (c);
  if (j + lanes <= n)
    update (0);

  double result = kInfinity;
  for (int c = 0; c < kChains; ++c)
    for (int l = 0; l < lanes; ++l)
      result = std::min (result, smallest[c][l]);
  for (; j < n; ++j)
    result = std::min (result, row[j] - potential[j]);
  return result;
}

template <int Bytes>
inline __attribute__ ((always_inline)) Nearest
relaxAndFindNearest (const float *row, const double *open_potential, double offset, int i, const std::int64_t *order,
                     double *open, std::int64_t *predecessor, int n)
{
  using Values = Block<double, Bytes>;
  using Orders = Block<std::int64_t, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  Values nearest[kChains];
  Orders nearest_order[kChains];
  for (int c = 0; c < kChains; ++c)
  {
    nearest[c] = broadcast<Values> (kInfinity);
    nearest_order[c] = broadcast<Orders> (std::numeric_limits<std::int64_t>::max ());
  }
  const Orders row_i = static_cast<std::int64_t> (i) - broadcast<Orders> (0);
  int j = 0;
  const auto update = [&] (int c) {
    const Values before = loadBlock<Values> (open + j);
    const Values candidate = loadFloatsAsDoubles<Bytes> (row + j) - loadBlock<Values> (open_potential + j) - offset;
    const Values after = candidate < before ? candidate : before;
    storeBlock (open + j, after);
    const Orders from = loadBlock<Orders> (predecessor + j);
    storeBlock (predecessor + j, candidate < before ? row_i : from);
    const Orders rank = loadBlock<Orders> (order + j);
    const Orders lower_rank = rank < nearest_order[c] ? rank : nearest_order[c];
    nearest_order[c] = after < nearest[c] ? rank : (after == nearest[c] ? lower_rank : nearest_order[c]);
    nearest[c] = after < nearest[c] ? after : nearest[c];
    j += lanes;
  };
  while (j + kChains * lanes <= n)
    for (int c = 0; c < kChains; ++c)
      update (c);
  if (j + lanes <= n)
    update (0);

  mergeNearest (nearest[0], nearest_order[0], nearest[1], nearest_order[1]);
  Nearest result = reduceNearest (nearest[0], nearest_order[0]);
  for (; j < n; ++j)
  {
    const double candidate = row[j] - open_potential[j] - offset;
    if (candidate < open[j])
    {
      open[j] = candidate;
      predecessor[j] = i;
    }
    if (open[j] < result.distance || (open[j] == result.distance && order[j] < result.order))
      result = {open[j], order[j]};
  }
  return result;
}

/** The kernels for one instruction set: TARGET is its function attribute, BYTES its width. */
#define PCL_ISOMATCH_ASSIGNMENT_KERNELS(NAME, TARGET, BYTES)                                                           \
  TARGET CheapestTwo cheapestTwo##NAME (const float *row, const float *price, int n)                                   \
  {                                                                                                                    \
    return cheapestTwo<BYTES> (row, price, n);                                                                         \
  }                                                                                                                    \
  TARGET void cheapestTwoOfPair##NAME (const float *row_a, const float *row_b, const float *price, int n,              \
                                       CheapestTwo *best)                                                              \
  {                                                                                                                    \
    cheapestTwoOfPair<BYTES> (row_a, row_b, price, n, best);                                                           \
  }                                                                                                                    \
  TARGET double smallestReducedCost##NAME (const float *row, const double *potential, int n)                           \
  {                                                                                                                    \
    return smallestReducedCost<BYTES> (row, potential, n);                                                             \
  }                                                                                                                    \
  TARGET Nearest relaxAndFindNearest##NAME (const float *row, const double *open_potential, double offset, int i,      \
                                            const std::int64_t *order, double *open, std::int64_t *predecessor, int n) \
  {                                                                                                                    \
    return relaxAndFindNearest<BYTES> (row, open_potential, offset, i, order, open, predecessor, n);                   \
  }                                                                                                                    \
  const AssignmentKernels kKernels##NAME{cheapestTwo##NAME, cheapestTwoOfPair##NAME, smallestReducedCost##NAME,        \
                                         relaxAndFindNearest##NAME};

PCL_ISOMATCH_ASSIGNMENT_KERNELS (Baseline, , 16)
#ifdef PCL_ISOMATCH_X86_DISPATCH
PCL_ISOMATCH_ASSIGNMENT_KERNELS (Avx2, PCL_ISOMATCH_TARGET_AVX2, 32)
PCL_ISOMATCH_ASSIGNMENT_KERNELS (Avx512, PCL_ISOMATCH_TARGET_AVX512, 64)
#endif
} // namespace

const AssignmentKernels &
assignmentKernels (InstructionSet set)
{
#ifdef PCL_ISOMATCH_X86_DISPATCH
  if (set == InstructionSet::kAvx512)
    return kKernelsAvx512;
  if (set == InstructionSet::kAvx2)
    return kKernelsAvx2;
#endif
  return kKernelsBaseline;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
