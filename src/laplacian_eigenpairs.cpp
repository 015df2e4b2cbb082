#include <pcl_isomatch/laplacian_eigenpairs.h>

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace pcl
{
namespace isomatch
{
namespace
{
// Lanczos stops when every wanted Ritz value is this accurate, relative to its size.
constexpr double kTolerance = 1e-10;
constexpr int kMaxRestarts = 1000;
// Operators of at least this many rows are solved in two slices of the spectrum at once, one per
// core: Lanczos' cost grows with the square of the pairs it keeps, so each half-size solve costs
// about a quarter (BM_LaplacianEigenpairs in docs/BENCHMARKS.md); smaller ones are solved whole.
constexpr Eigen::Index kTwoSliceRows = 1000;
// Pairs asked for beyond a slice's count, doubled while Lanczos finds fewer.
constexpr int kFirstMargin = 4;
constexpr int kRounds = 6;
// The first cut is this much above Weyl's estimate of the wanted count's eigenvalue (4πk / area).
constexpr double kWeylMargin = 1.05;

using SparseMatrix = Eigen::SparseMatrix<double>;

// (A − σ I)⁻¹ x for Spectra, A = M^-½ S M^-½, through one sparse LDLᵀ factorisation, whose
// negative pivots count the eigenvalues below σ (Sylvester's law of inertia).
class ShiftInvertOperation
{
public:
  using Scalar = double;

  explicit ShiftInvertOperation (const SparseMatrix &matrix) : matrix_ (matrix) {}

  Eigen::Index
  rows () const
  {
    return matrix_.rows ();
  }
  Eigen::Index
  cols () const
  {
    return matrix_.cols ();
  }

  void
  set_shift (double sigma)
  {
    SparseMatrix identity (matrix_.rows (), matrix_.cols ());
    identity.setIdentity ();
    factorisation_.compute (matrix_ - sigma * identity);
  }

  /** The number of eigenvalues below the last shift, or −1 when it could not be factorised. */
  long
  eigenvaluesBelowShift () const
  {
    if (factorisation_.info () != Eigen::Success)
      return -1;
    const Eigen::VectorXd &d = factorisation_.vectorD ();
    if (!d.allFinite () || (d.array () == 0.0).any ())
      return -1;
    return static_cast<long> ((d.array () < 0.0).count ());
  }

  bool
  succeeded () const
  {
    return factorisation_.info () == Eigen::Success;
  }

  void
  perform_op (const double *x_in, double *y_out) const
  {
    Eigen::Map<Eigen::VectorXd> (y_out, matrix_.rows ()) =
        factorisation_.solve (Eigen::Map<const Eigen::VectorXd> (x_in, matrix_.rows ()));
  }

private:
  const SparseMatrix &matrix_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> factorisation_;
};

// One slice of the spectrum: the eigenpairs in [low, high), found by Lanczos about \a shift.
struct Slice
{
  double shift = 0.0, low = 0.0, high = 0.0;
  int wanted = 0; // pairs asked of Lanczos
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  std::vector<Eigen::Index> inside; // columns of values in [low, high)
  bool converged = false;
};

void
solveSlice (const SparseMatrix &matrix, Slice &slice)
{
  const Eigen::Index rows = matrix.rows ();
  const Eigen::Index wanted = std::min<Eigen::Index> (rows - 1, slice.wanted);
  const Eigen::Index subspace = std::min<Eigen::Index> (rows, std::max<Eigen::Index> (2 * wanted + 1, wanted + 20));
  ShiftInvertOperation operation (matrix);
  Spectra::SymEigsShiftSolver<ShiftInvertOperation> solver (operation, wanted, subspace, slice.shift);
  slice.converged = false;
  slice.inside.clear ();
  if (!operation.succeeded ())
    return;
  solver.init ();
  solver.compute (Spectra::SortRule::LargestMagn, kMaxRestarts, kTolerance);
  if (solver.info () != Spectra::CompInfo::Successful)
    return;
  slice.converged = true;
  slice.values = solver.eigenvalues ();
  slice.vectors = solver.eigenvectors ();
  for (Eigen::Index k = 0; k < slice.values.size (); ++k)
    if (slice.values (k) >= slice.low && slice.values (k) < slice.high)
      slice.inside.push_back (k);
}

long
eigenvaluesBelow (const SparseMatrix &matrix, double cut)
{
  ShiftInvertOperation operation (matrix);
  operation.set_shift (cut);
  return operation.eigenvaluesBelowShift ();
}
} // namespace

bool
computeLaplacianEigenpairs (const LaplaceBeltramiOperator &laplacian, int count, LaplacianEigenpairs &eigenpairs,
                            std::string &error)
{
  eigenpairs = LaplacianEigenpairs ();
  const Eigen::Index rows = laplacian.stiffness.rows ();
  if (count < 1 || count >= rows)
  {
    error = "cannot compute " + std::to_string (count) + " eigenpairs of a Laplacian of " + std::to_string (rows) +
            " points; give more points or ask for fewer eigenvalues";
    return false;
  }
  const Eigen::VectorXd scale = laplacian.mass.cwiseSqrt ().cwiseInverse ();
  const SparseMatrix standard = scale.asDiagonal () * laplacian.stiffness * scale.asDiagonal ();
  const double area = laplacian.area ();

  // Slice boundaries: a cut above the count-th eigenvalue, from Weyl's law, and for two slices its
  // middle. The inertia at each says how many eigenvalues lie below it; the cut is raised until it
  // holds the count, so every eigenvalue below it is found, each copy of a repeated one included.
  const bool two = rows >= kTwoSliceRows;
  double cut = kWeylMargin * 4.0 * M_PI * count / area;
  std::vector<double> bounds;
  std::vector<long> below;
  for (int attempt = 0; attempt < 4 * kRounds; ++attempt)
  {
    bounds = two ? std::vector<double>{0.5 * cut, cut} : std::vector<double>{cut};
    below.assign (bounds.size (), -1);
#pragma omp parallel for num_threads(static_cast <int> (bounds.size())) schedule(static, 1)
    for (int b = 0; b < static_cast<int> (bounds.size ()); ++b)
      below[static_cast<std::size_t> (b)] = eigenvaluesBelow (standard, bounds[static_cast<std::size_t> (b)]);
    if (std::find (below.begin (), below.end (), -1L) != below.end ())
      cut *= 1.001; // a bound on an eigenvalue: move off it
    else if (below.back () < count)
      cut *= std::max (1.1, kWeylMargin * count / std::max (below.back (), 1L));
    else
      break;
  }
  if (std::find (below.begin (), below.end (), -1L) != below.end () || below.back () < count)
  {
    error = "the shifted Laplacian could not be factorised";
    return false;
  }

  // [0, bound₀) about a shift below the spectrum, [bound₀, bound₁) about its centre, at once.
  std::vector<Slice> slices (bounds.size ());
  std::vector<long> expected (bounds.size ());
  for (std::size_t s = 0; s < slices.size (); ++s)
  {
    const double low = s == 0 ? -std::numeric_limits<double>::infinity () : bounds[s - 1];
    slices[s].low = low;
    slices[s].high = bounds[s];
    slices[s].shift = s == 0 ? -1.0 / area : 0.5 * (low + bounds[s]);
    expected[s] = below[s] - (s == 0 ? 0 : below[s - 1]);
    slices[s].wanted = static_cast<int> (expected[s]) + kFirstMargin;
  }
  std::vector<bool> pending (slices.size (), true);
  for (int round = 0; round < kRounds && std::find (pending.begin (), pending.end (), true) != pending.end (); ++round)
  {
#pragma omp parallel for num_threads(static_cast <int> (slices.size())) schedule(static, 1)
    for (int s = 0; s < static_cast<int> (slices.size ()); ++s)
      if (pending[static_cast<std::size_t> (s)])
        solveSlice (standard, slices[static_cast<std::size_t> (s)]);
    for (std::size_t s = 0; s < slices.size (); ++s)
    {
      pending[s] = !slices[s].converged || static_cast<long> (slices[s].inside.size ()) != expected[s];
      if (pending[s])
        slices[s].wanted *= 2;
    }
  }
  if (std::find (pending.begin (), pending.end (), true) != pending.end ())
  {
    error = "Lanczos did not converge to the " + std::to_string (below.back ()) + " eigenpairs below " +
            std::to_string (cut);
    return false;
  }

  std::vector<std::pair<double, std::pair<std::size_t, Eigen::Index>>> all;
  for (std::size_t s = 0; s < slices.size (); ++s)
    for (const Eigen::Index k : slices[s].inside)
      all.push_back ({slices[s].values (k), {s, k}});
  std::sort (all.begin (), all.end ());
  eigenpairs.values.resize (count);
  eigenpairs.vectors.resize (rows, count);
  for (Eigen::Index k = 0; k < count; ++k)
  {
    const auto &[slice, column] = all[static_cast<std::size_t> (k)].second;
    eigenpairs.values (k) = all[static_cast<std::size_t> (k)].first;
    eigenpairs.vectors.col (k) = scale.cwiseProduct (slices[slice].vectors.col (column));
  }
  eigenpairs.area = area;
  eigenpairs.vertices = laplacian.vertices;
  return true;
}
} // namespace isomatch
} // namespace pcl
