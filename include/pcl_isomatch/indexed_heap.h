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
namespace shortest_path_detail
{
/** \brief An 8-ary min-heap of graph vertices keyed by float labels, with decrease-key: each
  * vertex is queued at most once. Inline, so that the runs' loops inline it.
  *
  * Keys and vertices are kept in separate arrays, and the keys are placed so that the eight
  * children of a node fill one aligned 32-byte group: a sift-down step reads one cache line of
  * keys and picks the smallest with a few vector instructions. Vacant slots hold +inf, so every
  * node has eight children to compare. Among equal keys the order of removal is unspecified.
  */
class IndexedHeap
{
  public:
    using Index = GeodesicGraph::Index;
    struct Entry
    {
      float key;
      Index vertex;
    };

    /** \brief An empty heap for vertices 0 … \a vertices − 1. */
    explicit IndexedHeap (std::size_t vertices)
      : key_storage_ (vertices + 3 * kArity, kVacantKey)
      , vertices_ (vertices + 2 * kArity, kNotQueued)
      , position_ (vertices, kNotQueued)
    {
      // Slot s lives at keys_[s + kArity − 1]; children groups start at multiples of kArity,
      // which must fall on kGroupBytes boundaries.
      const auto address = reinterpret_cast<std::uintptr_t> (key_storage_.data ());
      const std::size_t misalignment = (address + kArity * sizeof (float)) % kGroupBytes;
      keys_ = key_storage_.data () + (misalignment == 0 ? 0 : (kGroupBytes - misalignment) / sizeof (float));
    }

    IndexedHeap (const IndexedHeap &) = delete;
    IndexedHeap &
    operator= (const IndexedHeap &) = delete;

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
      return keys_[slot + kArity - 1];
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

    /** \brief The position (0 … 7) of a smallest of the eight aligned keys at \a group, and
      * its value in \a smallest_key. */
    static std::size_t
    smallestOfGroup (const float *group, float &smallest_key)
    {
#if defined(__GNUC__) && defined(__SSE__)
      // Lane-wise minima, then the lanes that hold the minimum: no branch, no chain of eight.
      const __m128 low = _mm_load_ps (group), high = _mm_load_ps (group + 4);
      __m128 minimum = _mm_min_ps (low, high);
      minimum = _mm_min_ps (minimum, _mm_shuffle_ps (minimum, minimum, _MM_SHUFFLE (2, 3, 0, 1)));
      minimum = _mm_min_ps (minimum, _mm_shuffle_ps (minimum, minimum, _MM_SHUFFLE (1, 0, 3, 2)));
      const int holders = _mm_movemask_ps (_mm_cmpeq_ps (low, minimum)) |
                          (_mm_movemask_ps (_mm_cmpeq_ps (high, minimum)) << 4);
      smallest_key = _mm_cvtss_f32 (minimum);
      return static_cast<std::size_t> (__builtin_ctz (static_cast<unsigned> (holders)));
#else
      std::size_t smallest = 0;
      for (std::size_t child = 1; child < kArity; ++child)
        if (group[child] < group[smallest])
          smallest = child;
      smallest_key = group[smallest];
      return smallest;
#endif
    }

    /** Room for every vertex plus the padding that aligns keys_ and the children of the last
      * slot; slots 0 … size_ − 1 hold the heap, the others kVacantKey. */
    std::vector<float> key_storage_;
    float *keys_ = nullptr;
    std::size_t size_ = 0;
    /** The vertex of each slot, at the same offset as keys_. */
    std::vector<Index> vertices_;
    /** The slot of each vertex, or kNotQueued. */
    std::vector<Index> position_;
};
} // namespace shortest_path_detail
} // namespace isomatch
} // namespace pcl
