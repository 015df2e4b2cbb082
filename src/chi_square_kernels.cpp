#include "chi_square_kernels.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#pragma GCC diagnostic ignored "-Wpsabi" // blocks stay inside inlined helpers; see vector_blocks.h

namespace pcl
{
namespace isomatch
{
namespace detail
{
void
groupByBinValue (const float *signature, int rows, int bins, BinGroups &groups)
{
  groups.rows = rows;
  groups.bins = bins;
  groups.value.clear ();
  groups.bin.clear ();
  groups.row_group.resize (static_cast<std::size_t> (rows) * bins);

  // Open addressing on the values' bit patterns (equal bits, equal terms), at most half full.
  std::size_t slots = 1;
  while (slots < 2 * static_cast<std::size_t> (rows))
    slots *= 2;
  std::vector<std::uint32_t> slot_bits (slots);
  std::vector<int> slot_group (slots);
  for (int k = 0; k < bins; ++k)
  {
    std::fill (slot_group.begin (), slot_group.end (), -1);
    for (int i = 0; i < rows; ++i)
    {
      const float value = signature[static_cast<std::size_t> (i) * bins + k];
      std::uint32_t bits;
      std::memcpy (&bits, &value, sizeof (bits));
      // MurmurHash3's finaliser: counts / (N − 1) have periodic mantissas that plain
      // multiplicative hashing clusters.
      std::uint32_t hash = bits;
      hash ^= hash >> 16;
      hash *= 0x85ebca6bu;
      hash ^= hash >> 13;
      hash *= 0xc2b2ae35u;
      hash ^= hash >> 16;
      std::size_t slot = hash & (slots - 1);
      while (slot_group[slot] >= 0 && slot_bits[slot] != bits)
        slot = (slot + 1) & (slots - 1);
      if (slot_group[slot] < 0)
      {
        slot_bits[slot] = bits;
        slot_group[slot] = static_cast<int> (groups.value.size ());
        groups.value.push_back (value);
        groups.bin.push_back (k);
      }
      groups.row_group[static_cast<std::size_t> (i) * bins + k] = slot_group[slot];
    }
  }
}

namespace
{
constexpr int kRowsAtOnce = 8;

/** Column block by column block: first the terms of every group against the block (the only
  * divisions), then each row's sum of its groups' terms, in bin order like chiSquareDistance. */
template <int Bytes>
inline __attribute__ ((always_inline)) void
chiSquareCostMatrix (const BinGroups &x, const float *y_by_bin, int columns, float *cost, std::vector<float> &terms)
{
  using Values = Block<float, Bytes>;
  constexpr int lanes = lanesOf<Values> ();
  const int groups = static_cast<int> (x.value.size ());
  const int bins = x.bins;
  terms.resize (static_cast<std::size_t> (groups) * lanes);
  float *const term_values = terms.data ();
  const auto termsOf = [term_values] (int group) { return term_values + static_cast<std::ptrdiff_t> (group) * lanes; };
  const auto groupsOf = [&x, bins] (int row) { return x.row_group.data () + static_cast<std::ptrdiff_t> (row) * bins; };
  const auto binOf = [y_by_bin, columns] (int bin) { return y_by_bin + static_cast<std::ptrdiff_t> (bin) * columns; };
  const auto costOf = [cost, columns] (int row, int column) {
    return cost + static_cast<std::ptrdiff_t> (row) * columns + column;
  };
  const Values zero = broadcast<Values> (0.f), one = broadcast<Values> (1.f);
  int j = 0;
  for (; j + lanes <= columns; j += lanes)
  {
    for (int g = 0; g < groups; ++g)
    {
      // chiSquareTerm lane-wise (a scalar minus a block broadcasts it; broadcast () of a
      // variable would compile lane by lane).
      const Values a = x.value[g] - zero;
      const Values b = loadBlock<Values> (binOf (x.bin[g]) + j);
      const Values sum = a + b;
      const Values difference = a - b;
      const Values compared = sum != 0.f ? one : zero;
      storeBlock (termsOf (g), difference * difference * compared / (sum + (one - compared)));
    }
    // Several rows at once: each row's sum is a chain of dependent additions.
    int i = 0;
    for (; i + kRowsAtOnce <= x.rows; i += kRowsAtOnce)
    {
      const int *row_group = groupsOf (i);
      Values sum[kRowsAtOnce];
      for (int r = 0; r < kRowsAtOnce; ++r)
        sum[r] = zero;
      for (int k = 0; k < bins; ++k)
        for (int r = 0; r < kRowsAtOnce; ++r)
          sum[r] += loadBlock<Values> (termsOf (row_group[r * bins + k]));
      for (int r = 0; r < kRowsAtOnce; ++r)
        storeBlock (costOf (i + r, j), 0.5f * sum[r]);
    }
    for (; i < x.rows; ++i)
    {
      const int *row_group = groupsOf (i);
      Values sum = zero;
      for (int k = 0; k < bins; ++k)
        sum += loadBlock<Values> (termsOf (row_group[k]));
      storeBlock (costOf (i, j), 0.5f * sum);
    }
  }
  for (; j < columns; ++j)
    for (int i = 0; i < x.rows; ++i)
    {
      const int *row_group = groupsOf (i);
      float sum = 0.f;
      for (int k = 0; k < bins; ++k)
        sum += chiSquareTerm (x.value[row_group[k]], binOf (k)[j]);
      *costOf (i, j) = 0.5f * sum;
    }
}

void
chiSquareCostMatrixBaseline (const BinGroups &x, const float *y_by_bin, int columns, float *cost,
                             std::vector<float> &terms)
{
  chiSquareCostMatrix<16> (x, y_by_bin, columns, cost, terms);
}
const ChiSquareKernels kKernelsBaseline{chiSquareCostMatrixBaseline};

#ifdef PCL_ISOMATCH_X86_DISPATCH
PCL_ISOMATCH_TARGET_AVX2 void
chiSquareCostMatrixAvx2 (const BinGroups &x, const float *y_by_bin, int columns, float *cost, std::vector<float> &terms)
{
  chiSquareCostMatrix<32> (x, y_by_bin, columns, cost, terms);
}
const ChiSquareKernels kKernelsAvx2{chiSquareCostMatrixAvx2};

PCL_ISOMATCH_TARGET_AVX512 void
chiSquareCostMatrixAvx512 (const BinGroups &x, const float *y_by_bin, int columns, float *cost,
                           std::vector<float> &terms)
{
  chiSquareCostMatrix<64> (x, y_by_bin, columns, cost, terms);
}
const ChiSquareKernels kKernelsAvx512{chiSquareCostMatrixAvx512};
#endif
} // namespace

const ChiSquareKernels &
chiSquareKernels (InstructionSet set)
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
