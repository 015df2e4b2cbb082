#pragma once

#include <pcl_isomatch/geodesic_graph.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__GNUC__) && defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief An 8-ary min-heap of graph vertices keyed by float labels, with decrease-key: each
  * vertex is queued at most once. Inline, so that the runs' loops inline it.
  *
  * Keys and vertices are kept in separate arrays, and the keys are placed so that the eight
  * children of a node fill one aligned 32-byte group: a sift-down step reads one cache line of
  * keys and picks the smallest with a few vector instructions. Vacant slots hold +inf, so every
  * node has eight children to compare. Keys must not be NaN; among equal keys the order of
  * removal is unspecified.
  */
class IndexedHeap
{
public:
  using Index = GeodesicGraph::Index;
  /** \brief A queued vertex and its key. */
  struct Entry
  {
    float key;
    Index vertex;
  };

  /** \brief An empty heap.
      * \param[in] vertices the vertices that can be queued are 0 … vertices − 1
      */
  explicit IndexedHeap (std::size_t vertices)
      : key_storage_ (vertices + 3 * kArity, kVacantKey), vertices_ (vertices + kArity - 1, kNotQueued),
        position_ (vertices, kNotQueued)
  {
    // Slot s lives at key_storage_[key_offset_ + s + kArity − 1], so the children of slot h,
    // kArity·h + 1 … kArity·h + kArity, start kArity·(h + 1) past key_offset_: aligned groups
    // once the offset aligns the storage.
    const auto misalignment = reinterpret_cast<std::uintptr_t> (key_storage_.data ()) % kGroupBytes;
    key_offset_ = misalignment == 0 ? 0 : (kGroupBytes - misalignment) / sizeof (float);
  }

  /** \brief Whether no vertex is queued. */
  bool
  empty () const
  {
    return size_ == 0;
  }

  /** \brief The number of queued vertices. */
  std::size_t
  size () const
  {
    return size_;
  }

  /** \brief Queue \a vertex with \a key, or lower its key to \a key (not above its current). */
  void
  insertOrDecrease (Index vertex, float key)
  {
    // Whether the vertex is new to the queue is unpredictable, so the slot is chosen by a mask
    // (GCC turns a plain select here into a branch): a queued vertex's slot is below size_,
    // kNotQueued is above it.
    const std::size_t position = position_[vertex];
    const std::size_t is_new = position >= size_;
    std::size_t hole = position ^ ((position ^ size_) & (0 - is_new));
    size_ += is_new;
    while (hole > 0)
    {
      const std::size_t parent = (hole - 1) / kArity;
      if (keyAt (parent) <= key)
        break;
      place (keyAt (parent), vertexAt (parent), hole);
      hole = parent;
    }
    place (key, vertex, hole);
  }

  /** \brief Remove and return an entry of smallest key; the heap must not be empty. */
  Entry
  popMinimum ()
  {
    const Entry top = {keyAt (0), vertexAt (0)};
    position_[top.vertex] = kNotQueued;
    const std::size_t size = --size_;
    const Entry last = {keyAt (size), vertexAt (size)};
    keyAt (size) = kVacantKey;
    vertexAt (size) = kNotQueued;
    if (size == 0)
      return top;
    std::size_t hole = 0;
    for (;;)
    {
      const std::size_t first_child = kArity * hole + 1;
      if (first_child >= size)
        break;
      float smallest_key;
      const std::size_t smallest = first_child + smallestOfGroup (&keyAt (first_child), smallest_key);
      if (!(smallest_key < last.key))
        break;
      place (smallest_key, vertexAt (smallest), hole);
      hole = smallest;
    }
    place (last.key, last.vertex, hole);
    return top;
  }

  /** \brief Empty the heap. */
  void
  clear ()
  {
    for (std::size_t slot = 0; slot < size_; ++slot)
    {
      position_[vertexAt (slot)] = kNotQueued;
      keyAt (slot) = kVacantKey;
      vertexAt (slot) = kNotQueued;
    }
    size_ = 0;
  }

private:
  static constexpr Index kNotQueued = static_cast<Index> (-1);
  static constexpr std::size_t kArity = 8;
  static constexpr std::size_t kGroupBytes = kArity * sizeof (float);
  static constexpr float kVacantKey = std::numeric_limits<float>::infinity ();

  float &
  keyAt (std::size_t slot)
  {
    return key_storage_[key_offset_ + slot + kArity - 1];
  }

  Index &
  vertexAt (std::size_t slot)
  {
    return vertices_[slot + kArity - 1];
  }

  void
  place (float key, Index vertex, std::size_t slot)
  {
    keyAt (slot) = key;
    vertexAt (slot) = vertex;
    position_[vertex] = static_cast<Index> (slot);
  }

  /** \brief The position (0 … 7) of a smallest of the eight keys at \a group, and its
      * value in \a smallest_key. */
  static std::size_t
  smallestOfGroup (const float *group, float &smallest_key)
  {
    std::size_t smallest = 0;
#if defined(__GNUC__) && defined(__SSE__)
    // Lane-wise minima, then the lanes that hold the minimum: no branch, no chain of eight.
    // Unaligned loads, which cost nothing extra on aligned groups, keep a copied heap valid.
    const __m128 low = _mm_loadu_ps (group), high = _mm_loadu_ps (group + 4);
    __m128 minimum = _mm_min_ps (low, high);
    minimum = _mm_min_ps (minimum, _mm_shuffle_ps (minimum, minimum, _MM_SHUFFLE (2, 3, 0, 1)));
    minimum = _mm_min_ps (minimum, _mm_shuffle_ps (minimum, minimum, _MM_SHUFFLE (1, 0, 3, 2)));
    const int holders =
        _mm_movemask_ps (_mm_cmpeq_ps (low, minimum)) | (_mm_movemask_ps (_mm_cmpeq_ps (high, minimum)) << 4);
    smallest = static_cast<std::size_t> (__builtin_ctz (static_cast<unsigned> (holders)));
#else
    for (std::size_t child = 1; child < kArity; ++child)
      if (group[child] < group[smallest])
        smallest = child;
#endif
    smallest_key = group[smallest];
    return smallest;
  }

  /** Room for every vertex, plus up to kArity − 1 keys of alignment shift, the kArity − 1
      * keys before slot 0 and the children group past the last slot; slots 0 … size_ − 1 hold
      * the heap, the others kVacantKey. */
  std::vector<float> key_storage_;
  std::size_t key_offset_ = 0;
  std::size_t size_ = 0;
  /** The vertex of each slot, from index kArity − 1 on. */
  std::vector<Index> vertices_;
  /** The slot of each vertex, or kNotQueued. */
  std::vector<Index> position_;
};
} // namespace detail
} // namespace isomatch
} // namespace pcl
