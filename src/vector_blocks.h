#pragma once

/* Blocks of lanes (GCC vector extensions) for the hot loops of the χ² cost matrix and of the
 * assignment solver, written once as templates on the block width and compiled for AVX-512,
 * AVX2 and the baseline ISA; the best one the processor supports is picked at run time.
 *
 * The width is a template parameter rather than one width for every ISA because GCC lowers a
 * comparison or a selection on a block wider than the target's registers to scalar code.
 *
 * Only exactly rounded IEEE operations are applied to blocks (+, −, ×, ÷, comparisons,
 * selections, float → double), and no product is ever added to anything, so no width can fuse a
 * multiply-add: every instruction set gives the same bits. Helpers must stay free of lane
 * shuffles (__builtin_shufflevector), which GCC lowers for the baseline ISA before inlining. */

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#if defined(__GNUC__) && defined(__x86_64__)
#define PCL_ISOMATCH_X86_DISPATCH 1
#define PCL_ISOMATCH_TARGET_AVX2 __attribute__ ((target ("avx2")))
#define PCL_ISOMATCH_TARGET_AVX512 __attribute__ ((target ("avx512f")))
#endif

// The helpers below pass blocks by value, which GCC warns changes the ABI between ISAs; they
// are always inlined into the per-ISA kernels, so no call ever crosses that boundary.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** The instruction sets the kernels are compiled for, named by their block width in bytes. */
enum class InstructionSet
{
  kBaseline = 16,
  kAvx2 = 32,
  kAvx512 = 64
};

/** The instruction sets the kernels are compiled for on this architecture, the baseline first. */
inline std::vector<InstructionSet>
compiledInstructionSets ()
{
#ifdef PCL_ISOMATCH_X86_DISPATCH
  return {InstructionSet::kBaseline, InstructionSet::kAvx2, InstructionSet::kAvx512};
#else
  return {InstructionSet::kBaseline};
#endif
}

/** Whether this processor runs the kernels compiled for \a set. */
inline bool
processorRuns (InstructionSet set)
{
#ifdef PCL_ISOMATCH_X86_DISPATCH
  // Normally done by a constructor in libgcc, which may not have run yet if this is first called
  // from another static initialiser.
  __builtin_cpu_init ();
  switch (set)
  {
  case InstructionSet::kAvx2: return __builtin_cpu_supports ("avx2");
  case InstructionSet::kAvx512: return __builtin_cpu_supports ("avx512f");
  case InstructionSet::kBaseline: break;
  }
#endif
  return set == InstructionSet::kBaseline;
}

/** The instruction sets this processor runs, the baseline first. */
inline std::vector<InstructionSet>
supportedInstructionSets ()
{
  std::vector<InstructionSet> sets;
  for (const InstructionSet set : compiledInstructionSets ())
    if (processorRuns (set))
      sets.push_back (set);
  return sets;
}

/** The widest instruction set this processor runs, detected once. */
inline InstructionSet
bestInstructionSet ()
{
  static const InstructionSet best = supportedInstructionSets ().back ();
  return best;
}

/** Bytes / sizeof (Scalar) lanes of Scalar; comparisons give a block of same-sized integers. */
template <typename Scalar, int Bytes>
using Block __attribute__ ((vector_size (Bytes))) = Scalar;

template <typename B>
using LaneOf = std::remove_cv_t<std::remove_reference_t<decltype (std::declval<B> ()[0])>>;

template <typename B>
constexpr int
lanesOf ()
{
  return static_cast<int> (sizeof (B) / sizeof (LaneOf<B>));
}

/** A block with every lane set to a constant. For a variable, write `value - zero` with a zero
  * block in the kernel itself: inside a helper GCC builds a variable's block lane by lane
  * (lowered for the baseline ISA before inlining). v − 0 is v for every v, −0, ±inf and NaN
  * included. */
template <typename B>
inline __attribute__ ((always_inline)) B
broadcast (LaneOf<B> value)
{
  return value - B{};
}

/** A block holding first, first + 1, … */
template <typename B>
inline __attribute__ ((always_inline)) B
ascending (LaneOf<B> first)
{
  B block;
  for (int l = 0; l < lanesOf<B> (); ++l)
    block[l] = first + static_cast<LaneOf<B>> (l);
  return block;
}

/** Unaligned loads and stores; memcpy compiles to one vector move. */
template <typename B, typename Scalar>
inline __attribute__ ((always_inline)) B
loadBlock (const Scalar *source)
{
  B block;
  std::memcpy (&block, source, sizeof (B));
  return block;
}

template <typename B, typename Scalar>
inline __attribute__ ((always_inline)) void
storeBlock (Scalar *target, const B &block)
{
  std::memcpy (target, &block, sizeof (B));
}

/** The lower and the upper half of a block's lanes, for reductions by halving. */
template <typename B>
inline __attribute__ ((always_inline)) Block<LaneOf<B>, sizeof (B) / 2>
lowerHalf (const B &block)
{
  Block<LaneOf<B>, sizeof (B) / 2> half;
  std::memcpy (&half, &block, sizeof (half));
  return half;
}

template <typename B>
inline __attribute__ ((always_inline)) Block<LaneOf<B>, sizeof (B) / 2>
upperHalf (const B &block)
{
  Block<LaneOf<B>, sizeof (B) / 2> half;
  std::memcpy (&half, reinterpret_cast<const char *> (&block) + sizeof (half), sizeof (half));
  return half;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl

#pragma GCC diagnostic pop
