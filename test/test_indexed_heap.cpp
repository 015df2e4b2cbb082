#include <pcl_isomatch/detail/indexed_heap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

using pcl::isomatch::detail::IndexedHeap;
using Index = IndexedHeap::Index;

namespace
{
constexpr float kNotQueued = std::numeric_limits<float>::infinity ();

/** Drives the heap and a brute-force model (each vertex's key, +inf when not queued) with the
  * same random inserts, decreases and pops; every pop must return a queued vertex whose key is
  * the model's smallest. Keys come from \a distinct_keys values, so ties are frequent when it is
  * small. */
void
checkAgainstBruteForce (std::size_t vertices, int distinct_keys, unsigned seed)
{
  SCOPED_TRACE (::testing::Message () << vertices << " vertices, " << distinct_keys << " keys, seed " << seed);
  std::mt19937 generator (seed);
  IndexedHeap heap (vertices);
  std::vector<float> model (vertices, kNotQueued);
  std::size_t queued = 0;
  for (int step = 0; step < 20000; ++step)
  {
    if (generator () % 3 != 0)
    {
      const Index vertex = static_cast<Index> (generator () % vertices);
      const float key = static_cast<float> (generator () % distinct_keys) * 0.25f;
      // A queued vertex's key may only go down.
      if (!(key < model[vertex]))
        continue;
      queued += model[vertex] == kNotQueued;
      model[vertex] = key;
      heap.insertOrDecrease (vertex, key);
    }
    else if (queued > 0)
    {
      const IndexedHeap::Entry top = heap.popMinimum ();
      ASSERT_LT (top.vertex, vertices);
      ASSERT_EQ (top.key, model[top.vertex]) << "step " << step;
      ASSERT_EQ (top.key, *std::min_element (model.begin (), model.end ())) << "step " << step;
      model[top.vertex] = kNotQueued;
      --queued;
    }
    ASSERT_EQ (heap.size (), queued);
    ASSERT_EQ (heap.empty (), queued == 0);
  }
  // Drained, the keys come out in order and every queued vertex once.
  float previous = -1.f;
  while (!heap.empty ())
  {
    const IndexedHeap::Entry top = heap.popMinimum ();
    ASSERT_LT (top.vertex, vertices);
    EXPECT_GE (top.key, previous);
    EXPECT_EQ (top.key, model[top.vertex]);
    model[top.vertex] = kNotQueued;
    previous = top.key;
  }
  EXPECT_TRUE (std::all_of (model.begin (), model.end (), [] (float key) { return key == kNotQueued; }));
}
} // namespace

TEST (IndexedHeap, PopsTheSmallestKeyLikeBruteForce)
{
  // Sizes around the arity and the alignment padding, and larger heaps several levels deep.
  for (const std::size_t vertices : {1u, 2u, 7u, 8u, 9u, 64u, 65u, 1000u, 5000u})
    for (const int distinct_keys : {3, 1000000})
      checkAgainstBruteForce (vertices, distinct_keys, static_cast<unsigned> (vertices) + distinct_keys);
}

TEST (IndexedHeap, AFullHeapSortsItsKeys)
{
  const std::size_t vertices = 4099;
  std::mt19937 generator (5);
  std::uniform_real_distribution<float> uniform (0.f, 10.f);
  IndexedHeap heap (vertices);
  std::vector<float> keys (vertices);
  for (Index v = 0; v < vertices; ++v)
  {
    // Inserted high, then lowered: every vertex goes through a decrease.
    keys[v] = uniform (generator);
    heap.insertOrDecrease (v, keys[v] + 10.f);
    heap.insertOrDecrease (v, keys[v]);
  }
  std::vector<float> popped;
  while (!heap.empty ())
    popped.push_back (heap.popMinimum ().key);
  std::sort (keys.begin (), keys.end ());
  EXPECT_EQ (popped, keys);
}

TEST (IndexedHeap, ClearEmptiesItForReuse)
{
  IndexedHeap heap (100);
  for (Index v = 0; v < 100; ++v)
    heap.insertOrDecrease (v, static_cast<float> (100 - v));
  // 99 leaves and 98 moves up to the root, slot 0.
  ASSERT_EQ (heap.popMinimum ().vertex, 99u);
  heap.clear ();
  EXPECT_TRUE (heap.empty ());
  EXPECT_EQ (heap.size (), 0u);
  // Vertices queued before the clear are new again: had 98 kept slot 0, inserting it after 50
  // would take it for queued and overwrite 50.
  heap.insertOrDecrease (50, 3.f);
  heap.insertOrDecrease (98, 2.f);
  heap.insertOrDecrease (10, 1.f);
  EXPECT_EQ (heap.size (), 3u);
  EXPECT_EQ (heap.popMinimum ().vertex, 10u);
  EXPECT_EQ (heap.popMinimum ().vertex, 98u);
  EXPECT_EQ (heap.popMinimum ().vertex, 50u);
  EXPECT_TRUE (heap.empty ());
}

TEST (IndexedHeap, ACopyWorksOnItsOwn)
{
  // The copy's key storage lies elsewhere, and may be aligned differently.
  IndexedHeap heap (37);
  for (Index v = 0; v < 37; ++v)
    heap.insertOrDecrease (v, static_cast<float> ((v * 7) % 37));
  IndexedHeap copy = heap;
  heap.clear ();
  std::vector<float> popped;
  while (!copy.empty ())
    popped.push_back (copy.popMinimum ().key);
  std::vector<float> expected (37);
  for (Index v = 0; v < 37; ++v)
    expected[v] = static_cast<float> (v);
  EXPECT_EQ (popped, expected);
}
