#include <pcl_isomatch/laplacian_eigenpairs.h>

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <numeric>

namespace pcl
{
namespace isomatch
{
namespace
{
// Lanczos stops when every wanted Ritz value is this accurate, relative to its size.
constexpr double kTolerance = 1e-10;
constexpr int kMaxRestarts = 1000;
// Lanczos from one start vector finds the copies of a repeated eigenvalue only one by one, late:
// it converges this many more pairs than asked (count / 5 + 5), so that a copy it has not yet
// found falls among the extra ones, which are then dropped.
constexpr int kExtraPairsShare = 5, kExtraPairsMinimum = 5;

// (A − σ I)⁻¹ x for Spectra, A = M^-½ S M^-½, through one sparse LDLᵀ factorisation.
class ShiftInvertOperation
{
public:
  using Scalar = double;

  explicit ShiftInvertOperation (const Eigen::SparseMatrix<double> &matrix) : matrix_ (matrix) {}

  Eigen::Index rows () const { return matrix_.rows (); }
  Eigen::Index cols () const { return matrix_.cols (); }

  void
  set_shift (double sigma)
  {
    Eigen::SparseMatrix<double> identity (matrix_.rows (), matrix_.cols ());
    identity.setIdentity ();
    factorisation_.compute (matrix_ - sigma * identity);
  }

  bool succeeded () const { return factorisation_.info () == Eigen::Success; }

  void
  perform_op (const double *x_in, double *y_out) const
  {
    Eigen::Map<Eigen::VectorXd> (y_out, matrix_.rows ()) =
        factorisation_.solve (Eigen::Map<const Eigen::VectorXd> (x_in, matrix_.rows ()));
  }

private:
  const Eigen::SparseMatrix<double> &matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> factorisation_;
};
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
  const Eigen::Index wanted = std::min<Eigen::Index> (rows - 1, count + count / kExtraPairsShare + kExtraPairsMinimum);
  const Eigen::VectorXd scale = laplacian.mass.cwiseSqrt ().cwiseInverse ();
  const Eigen::SparseMatrix<double> standard = scale.asDiagonal () * laplacian.stiffness * scale.asDiagonal ();
  ShiftInvertOperation operation (standard);
  const Eigen::Index subspace = std::min<Eigen::Index> (rows, std::max<Eigen::Index> (2 * wanted + 1, wanted + 20));
  Spectra::SymEigsShiftSolver<ShiftInvertOperation> solver (operation, wanted, subspace, -1.0 / laplacian.area ());
  if (!operation.succeeded ())
  {
    error = "the shifted Laplacian could not be factorised";
    return false;
  }
  solver.init ();
  solver.compute (Spectra::SortRule::LargestMagn, kMaxRestarts, kTolerance);
  if (solver.info () != Spectra::CompInfo::Successful)
  {
    error = "Lanczos did not converge to " + std::to_string (wanted) + " eigenpairs";
    return false;
  }
  const Eigen::VectorXd values = solver.eigenvalues ();
  const Eigen::MatrixXd vectors = solver.eigenvectors ();
  std::vector<Eigen::Index> order (static_cast<std::size_t> (values.size ()));
  std::iota (order.begin (), order.end (), Eigen::Index (0));
  std::sort (order.begin (), order.end (), [&] (Eigen::Index a, Eigen::Index b) { return values (a) < values (b); });
  eigenpairs.values.resize (count);
  eigenpairs.vectors.resize (rows, count);
  for (Eigen::Index k = 0; k < count; ++k)
  {
    eigenpairs.values (k) = values (order[static_cast<std::size_t> (k)]);
    eigenpairs.vectors.col (k) = scale.cwiseProduct (vectors.col (order[static_cast<std::size_t> (k)]));
  }
  eigenpairs.area = laplacian.area ();
  eigenpairs.vertices = laplacian.vertices;
  return true;
}
} // namespace isomatch
} // namespace pcl
