#include <pcl_isomatch/linear_assignment.h>

#include "assignment_kernels.h"
#include "value_range.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl
{
namespace isomatch
{
namespace
{
using detail::CheapestTwo;
using detail::Nearest;

constexpr double kInfinity = std::numeric_limits<double>::infinity ();

/** The auction's bid budget per row: on the χ² matrices of TOSCA's signatures it ends after
  * 20 bids per row on average and 41 at most; price wars on matrices with many ties are cut off
  * here and left to the exact phase. */
constexpr int kBidsPerRow = 48;
/** ε-scaling: ε starts at the cost spread / 32 and shrinks 8-fold per phase down to the spread
  * / 8192, far above float resolution so that every bid moves a price. */
constexpr float kFirstEpsilon = 1.f / 32.f;
constexpr float kLastEpsilon = 1.f / 8192.f;
constexpr float kEpsilonFactor = 8.f;

/** The solver's state, kept per thread so that repeated solves (a retrieval run does thousands)
  * do not allocate. */
struct Workspace
{
  std::vector<float> price;
  std::vector<float> completed_price;
  std::vector<int> completed_row_to_column;
  std::vector<double> column_potential;
  std::vector<int> row_to_column;
  std::vector<int> column_to_row;
  std::vector<int> free_rows;
  std::vector<float> slack;
  std::vector<double> open_distance;
  std::vector<double> open_potential;
  std::vector<double> settled_distance;
  std::vector<std::int64_t> predecessor;
  std::vector<std::int64_t> column_order;
  std::vector<int> settled_columns;

  void
  resize (int n)
  {
    const auto size = static_cast<std::size_t> (n);
    price.resize (size);
    completed_price.resize (size);
    completed_row_to_column.resize (size);
    column_potential.resize (size);
    row_to_column.resize (size);
    column_to_row.resize (size);
    free_rows.resize (size);
    slack.resize (size);
    open_distance.resize (size);
    open_potential.resize (size);
    settled_distance.resize (size);
    predecessor.resize (size);
    column_order.resize (size);
    settled_columns.resize (size);
  }
};

/** An ε-scaling auction in float finds a near-optimal assignment and prices fast; an exact
  * shortest augmenting path phase in double (Jonker & Volgenant's) then makes it optimal.
  *
  * The exact phase only needs the invariant that every assigned row's column has the smallest
  * reduced cost cost (i, j) − v (j) of its row, checked in double: that makes (u, v) dual
  * feasible with u_i = cost (i, x_i) − v (x_i), and every assigned edge tight. So the auction is
  * a pure heuristic: whatever it leaves (bids cut off, float rounding), the rows that break the
  * invariant are freed and assigned again exactly, and the optimum does not depend on it. */
class AssignmentSolver
{
public:
  AssignmentSolver (const RowMajorMatrixXf &cost, float cost_spread, Workspace &workspace)
      : kernels_ (detail::assignmentKernels (detail::bestInstructionSet ())), n_ (static_cast<int> (cost.rows ())),
        cost_ (cost.data ()), spread_ (cost_spread), price_ (workspace.price.data ()),
        completed_price_ (workspace.completed_price.data ()), completed_x_ (workspace.completed_row_to_column.data ()),
        v_ (workspace.column_potential.data ()), x_ (workspace.row_to_column.data ()),
        y_ (workspace.column_to_row.data ()), free_ (workspace.free_rows.data ()), slack_ (workspace.slack.data ()),
        open_distance_ (workspace.open_distance.data ()), open_potential_ (workspace.open_potential.data ()),
        settled_distance_ (workspace.settled_distance.data ()), pred_ (workspace.predecessor.data ()),
        order_ (workspace.column_order.data ()), settled_ (workspace.settled_columns.data ())
  {}

  /** Runs the phases; returns the row → column assignment in the workspace. */
  void
  solve ()
  {
    std::fill (x_, x_ + n_, -1);
    std::fill (y_, y_ + n_, -1);
    std::fill (price_, price_ + n_, 0.f);
    // A constant matrix gives no scale to bid by (and every assignment is optimal).
    if (spread_ > 0.f && std::isfinite (spread_))
      auction ();
    const int free_count = tightenAssignment ();
    for (int f = 0; f < free_count; ++f)
      augment (free_[f]);
  }

private:
  const float *
  row (int i) const
  {
    return cost_ + static_cast<std::ptrdiff_t> (i) * n_;
  }

  /** Bertsekas' forward auction with ε-scaling, in float. Prices play the part of v, reduced
    * costs are cost (i, j) − price (j): a free row bids for its cheapest column by lowering
    * that column's price until the column is ε dearer than its second choice, and the row
    * holding the column becomes free. Each phase frees every row and keeps the prices.
    *
    * Free rows bid two at a time against the same prices (one pass over both rows): if both
    * want the same column, only the first bids and the second waits; otherwise the second's bid
    * is computed without the first's price change, which can only have made one of its other
    * columns dearer, so it still ends within ε of its cheapest column. */
  void
  auction ()
  {
    int budget = kBidsPerRow * n_;
    const float last_epsilon = spread_ * kLastEpsilon;
    const auto bid = [this] (int i, const CheapestTwo &best, float epsilon, int &queued) {
      price_[best.column] += (best.first - best.second) - epsilon;
      const int displaced = y_[best.column];
      x_[i] = best.column;
      y_[best.column] = i;
      if (displaced >= 0)
      {
        x_[displaced] = -1;
        free_[queued++] = displaced;
      }
    };
    bool completed_a_phase = false;
    for (float epsilon = spread_ * kFirstEpsilon;; epsilon = std::max (epsilon / kEpsilonFactor, last_epsilon))
    {
      if (completed_a_phase)
      {
        // The last complete assignment and its prices, kept in case this phase is cut off.
        std::copy (x_, x_ + n_, completed_x_);
        std::copy (price_, price_ + n_, completed_price_);
      }
      std::fill (x_, x_ + n_, -1);
      std::fill (y_, y_ + n_, -1);
      // Queued in reverse so that rows bid in increasing order; displaced rows bid next.
      int queued = 0;
      for (int i = n_ - 1; i >= 0; --i)
        free_[queued++] = i;
      while (queued > 0)
      {
        budget -= std::min (queued, 2);
        if (budget < 0)
        {
          // Out of bids (a price war on ties): the last complete phase leaves fewer rows to the
          // exact phase than this one's half-made assignment.
          if (completed_a_phase)
          {
            std::copy (completed_x_, completed_x_ + n_, x_);
            std::copy (completed_price_, completed_price_ + n_, price_);
            for (int i = 0; i < n_; ++i)
              y_[x_[i]] = i;
          }
          return;
        }
        if (queued == 1)
        {
          const int i = free_[--queued];
          bid (i, kernels_.cheapest_two (row (i), price_, n_), epsilon, queued);
          continue;
        }
        const int first = free_[--queued];
        const int second = free_[--queued];
        CheapestTwo best[2];
        kernels_.cheapest_two_of_pair (row (first), row (second), price_, n_, best);
        bid (first, best[0], epsilon, queued);
        if (best[1].column == best[0].column)
          free_[queued++] = second;
        else
          bid (second, best[1], epsilon, queued);
      }
      if (epsilon == last_epsilon)
        return;
      completed_a_phase = true;
    }
  }

  /** Turns the auction's ε-complementary slackness into the exact invariant: each assigned
    * column's potential rises by its row's slack (how much dearer the column is than the row's
    * cheapest other column), so that the row sits on its cheapest column again; then every row
    * not on its cheapest column, in exactly the double arithmetic augment () uses, is freed (a
    * rise can undercut another row's column, and rounding can leave a row just off). Returns
    * the number of free rows, listed in free_. */
  int
  tightenAssignment ()
  {
    for (int i = 0; i < n_; ++i)
    {
      const int j = x_[i];
      if (j < 0)
        continue;
      const CheapestTwo best = kernels_.cheapest_two (row (i), price_, n_);
      const float other = best.column == j ? best.second : best.first;
      slack_[i] = std::max (0.f, (row (i)[j] - price_[j]) - other);
    }
    for (int j = 0; j < n_; ++j)
      v_[j] = price_[j];
    for (int i = 0; i < n_; ++i)
      if (x_[i] >= 0)
        v_[x_[i]] += slack_[i];

    int free_count = 0;
    for (int i = 0; i < n_; ++i)
    {
      const int j = x_[i];
      if (j >= 0 && row (i)[j] - v_[j] <= kernels_.smallest_reduced_cost (row (i), v_, n_))
        continue;
      if (j >= 0)
      {
        x_[i] = -1;
        y_[j] = -1;
      }
      free_[free_count++] = i;
    }
    for (int j = 0; j < n_; ++j)
      order_[j] = y_[j] < 0 ? j - n_ : j;
    return free_count;
  }

  /** Assigns free row f along a shortest augmenting path (Dijkstra over reduced costs), then
    * lowers the potentials of the columns it settled so that the invariant holds again.
    *
    * The loops run densely over all columns so that they vectorise: a settled column has open
    * distance +inf (never chosen again) and open potential −inf (its candidate distance is
    * +inf, so it is never relaxed and its predecessor stays fixed). Among columns at the same
    * distance a free one is settled first, ending the search: on costs with many ties (small
    * integers) the search would otherwise settle every tied column. */
  void
  augment (int f)
  {
    const int n = n_;
    double *const open = open_distance_;
    std::fill (open, open + n, kInfinity);
    std::copy (v_, v_ + n, open_potential_);
    Nearest nearest = kernels_.relax_and_find_nearest (row (f), open_potential_, 0., f, order_, open, pred_, n);
    int settled_count = 0;
    int sink;
    while (true)
    {
      const int j1 = static_cast<int> (nearest.order < 0 ? nearest.order + n : nearest.order);
      settled_[settled_count++] = j1;
      settled_distance_[j1] = nearest.distance;
      open[j1] = kInfinity;
      open_potential_[j1] = -kInfinity;
      if (y_[j1] < 0)
      {
        sink = j1;
        break;
      }
      // Going on from j1 to column j through the row i holding j1 costs the reduced cost of
      // (i, j) relative to i's tight column j1.
      const int i = y_[j1];
      const double offset = row (i)[j1] - v_[j1] - nearest.distance;
      nearest = kernels_.relax_and_find_nearest (row (i), open_potential_, offset, i, order_, open, pred_, n);
    }

    // Lower the potential of each column settled at distance d by (sink distance − d): reduced
    // costs stay >= 0 and the path becomes tight. The sink's change is 0.
    const double sink_distance = settled_distance_[sink];
    order_[sink] = sink;
    for (int k = 0; k < settled_count - 1; ++k)
    {
      const int j = settled_[k];
      v_[j] += settled_distance_[j] - sink_distance;
    }
    int i;
    do
    {
      i = static_cast<int> (pred_[sink]);
      y_[sink] = i;
      std::swap (sink, x_[i]);
    } while (i != f);
  }

  const detail::AssignmentKernels &kernels_;
  const int n_;
  const float *const cost_;
  const float spread_;
  float *const price_;
  float *const completed_price_;
  int *const completed_x_;
  double *const v_;
  int *const x_;
  int *const y_;
  int *const free_;
  float *const slack_;
  double *const open_distance_;
  double *const open_potential_;
  double *const settled_distance_;
  std::int64_t *const pred_;
  /** Ties between open columns go to the lowest order: free columns j get j − n, assigned j. */
  std::int64_t *const order_;
  int *const settled_;
};

std::string
shapeOf (const RowMajorMatrixXf &cost)
{
  return std::to_string (cost.rows ()) + "×" + std::to_string (cost.cols ());
}
} // namespace

bool
solveLinearAssignment (const RowMajorMatrixXf &cost, std::vector<int> &row_to_column, double &total_cost,
                       std::string &error)
{
  if (cost.rows () == 0 || cost.cols () == 0)
  {
    error = "cost matrix is empty (" + shapeOf (cost) + "); there is nothing to assign";
    return false;
  }
  if (cost.rows () != cost.cols ())
  {
    error = "cost matrix is " + shapeOf (cost) + "; the assignment needs a square matrix (as many rows as columns)";
    return false;
  }
  const detail::ValueRange range = detail::valueRange (cost.data (), static_cast<std::size_t> (cost.size ()));
  if (!range.finite ())
  {
    Eigen::Index bad_row = 0, bad_column = 0;
    (!cost.array ().isFinite ()).cast<int> ().maxCoeff (&bad_row, &bad_column);
    error = "cost matrix holds a NaN or infinite value at (" + std::to_string (bad_row) + ", " +
            std::to_string (bad_column) + "); every cost must be finite";
    return false;
  }

  const int n = static_cast<int> (cost.rows ());
  thread_local Workspace workspace;
  workspace.resize (n);
  if (n == 1)
    workspace.row_to_column[0] = 0;
  else
    AssignmentSolver (cost, range.highest - range.lowest, workspace).solve ();

  row_to_column.assign (workspace.row_to_column.begin (), workspace.row_to_column.end ());
  total_cost = 0.;
  for (int i = 0; i < n; ++i)
    total_cost += cost (i, row_to_column[i]);
  return true;
}
} // namespace isomatch
} // namespace pcl
