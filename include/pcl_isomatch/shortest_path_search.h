#pragma once

#include <pcl_isomatch/geodesic_graph.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace shortest_path_detail
{
/** \brief A 4-ary min-heap of graph vertices keyed by float labels, with decrease-key: each
  * vertex is queued at most once. Inline, so that the runs' loops inline it.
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

    explicit IndexedHeap (std::size_t vertices)
      : entries_ (vertices + kArity, kVacant), position_ (vertices, kNotQueued)
    {}

    bool
    empty () const
    {
      return size_ == 0;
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
        if (entries_[parent].key <= key)
          break;
        place (entries_[parent], hole);
        hole = parent;
      }
      place ({key, vertex}, hole);
    }

    /** \brief Remove and return an entry of smallest key. */
    Entry
    popMinimum ()
    {
      const Entry top = entries_[0];
      position_[top.vertex] = kNotQueued;
      const std::size_t size = --size_;
      const Entry last = entries_[size];
      entries_[size] = kVacant;
      if (size == 0)
        return top;
      std::size_t hole = 0;
      for (;;)
      {
        const std::size_t first_child = kArity * hole + 1;
        if (first_child >= size)
          break;
        // Vacant slots past the end hold +inf, so every node has four children to compare. Kept
        // a loop, GCC selects the smallest without branches; unrolled, it branches.
        std::size_t smallest = first_child;
        float smallest_key = entries_[first_child].key;
#pragma GCC unroll 1
        for (std::size_t child = first_child + 1; child < first_child + kArity; ++child)
          if (entries_[child].key < smallest_key)
          {
            smallest_key = entries_[child].key;
            smallest = child;
          }
        if (!(smallest_key < last.key))
          break;
        place (entries_[smallest], hole);
        hole = smallest;
      }
      place (last, hole);
      return top;
    }

    /** \brief Empty the heap. */
    void
    clear ()
    {
      for (std::size_t slot = 0; slot < size_; ++slot)
      {
        position_[entries_[slot].vertex] = kNotQueued;
        entries_[slot] = kVacant;
      }
      size_ = 0;
    }

  private:
    static constexpr Index kNotQueued = static_cast<Index> (-1);
    static constexpr std::size_t kArity = 4;
    static constexpr Entry kVacant = {std::numeric_limits<float>::infinity (), kNotQueued};

    void
    place (const Entry &entry, std::size_t slot)
    {
      entries_[slot] = entry;
      position_[entry.vertex] = static_cast<Index> (slot);
    }

    /** Slots 0 … size_ − 1 hold the heap, the others are kVacant; one slot per vertex, plus
      * the children of the last, is room enough. */
    std::vector<Entry> entries_;
    std::size_t size_ = 0;
    /** The slot of each vertex in entries_, or kNotQueued. */
    std::vector<Index> position_;
};
} // namespace shortest_path_detail

/** \brief Dijkstra's shortest paths on a GeodesicGraph, with buffers reused from run to run.
  *
  * One object serves any number of runs from different sources on one graph without allocating
  * memory after the first; it is not thread-safe, so give each thread its own. The graph must
  * outlive the object.
  *
  * A distance is the float sum of the edge lengths along a path, added from the source outwards,
  * minimised over all paths. That value does not depend on the order in which a run settles
  * vertices with equal labels, so every run gives the distances Boost's
  * dijkstra_shortest_paths gives, bit for bit (test_shortest_path_search checks it). The queue
  * is a 4-ary heap with decrease-key; a vertex's arcs are scanned without branching on each
  * one, and they are prefetched whenever its label drops.
  */
class ShortestPathSearch
{
  public:
    using Index = GeodesicGraph::Index;

    /** \brief Prepare runs on \a graph.
      * \param[in] graph the graph; it must outlive this object
      */
    explicit ShortestPathSearch (const GeodesicGraph &graph);

    /** \brief Distances from one vertex to all.
      * \param[in] source the start vertex
      * \param[out] distances resized to the number of vertices; +inf where \a source cannot reach
      * \return false (after a PCL_ERROR, \a distances untouched) if \a source is not a vertex
      */
    bool
    distancesFrom (Index source, std::vector<float> &distances);

    /** \brief Lower a distance field by one more source: field[v] becomes
      * min (field[v], d (source, v)), bit for bit as from a full run and a minimum.
      *
      * The run enters only vertices that \a source reaches strictly closer than the field says,
      * so it costs the size of that region instead of the whole graph (the update of farthest
      * point sampling). This is exact when the field is +inf everywhere, the distances of a
      * full run, or a minimum of such fields: then field[v] ≤ field[u] + w (float sum) along
      * every arc, so a shortest path into the lowered region never leaves it.
      * \param[in] source the new source
      * \param[in,out] field one value per vertex, as described above
      * \return the number of vertices lowered; 0 (after a PCL_ERROR, \a field untouched) if
      * \a source is not a vertex or the field has the wrong size
      */
    std::size_t
    lowerDistanceField (Index source, std::vector<float> &field);

    /** \brief Distances from one vertex to a few: the run stops as soon as every target is
      * settled, so near targets cost less than a full run.
      * \param[in] source the start vertex
      * \param[in] targets the vertices whose distances are wanted (repeats allowed)
      * \param[out] distances d (source, targets[i]) for each i, +inf where unreachable
      * \return false (after a PCL_ERROR, \a distances untouched) if \a source or a target is
      * not a vertex
      */
    bool
    distancesTo (Index source, const std::vector<Index> &targets, std::vector<float> &distances);

  private:
    /** \brief Settle vertices from \a source in order of distance, on \a labels (the tentative
      * distances, initialised by the caller), until the queue is empty or \a settled (v)
      * returns true; return the number of vertices settled. */
    template <typename SettledCallback> std::size_t
    run (Index source, float *labels, SettledCallback &&settled);

    bool
    checkVertex (Index vertex, const char *method) const;

    const GeodesicGraph &graph_;
    shortest_path_detail::IndexedHeap queue_;
    /** Tentative distances of distancesTo. */
    std::vector<float> labels_;
    /** Marks the targets of distancesTo. */
    std::vector<std::uint8_t> is_target_;
};
} // namespace isomatch
} // namespace pcl
