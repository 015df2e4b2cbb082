#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief A discrete Laplace–Beltrami operator in the weak form S f = λ M f.
  *
  * \a stiffness is symmetric positive semi-definite, (S f)ᵢ = Σⱼ wᵢⱼ (fᵢ − fⱼ) with the
  * cotangent weights wᵢⱼ; \a mass is the lumped (barycentric) area of each vertex, every entry
  * positive. Both are built on one connected part of the input: row r stands for input point
  * \a vertices[r]. The eigenvalues of S φ = λ M φ approximate those of −Δ on the surface with
  * Neumann conditions at its boundary, and scale by 1 / s² when the surface is scaled by s.
  */
struct LaplaceBeltramiOperator
{
  Eigen::SparseMatrix<double> stiffness;
  Eigen::VectorXd mass;
  /** \brief The input index of each row, ascending. */
  std::vector<int> vertices;
  /** \brief Input vertices left out: unused by any triangle, or in a smaller connected part. */
  std::size_t dropped_vertices = 0;
  /** \brief Connected parts of the input (of at least one triangle). */
  std::size_t components = 0;

  /** \brief The surface area of the described part, Σ mass. */
  double
  area () const
  {
    return mass.sum ();
  }
};

/** \brief One triangle's share of a Laplace–Beltrami operator, before assembly. */
struct LaplacianTriangle
{
  int corners[3];
  /** \brief Multiplies the triangle's cotangent weights and area (1 for a mesh; 1/3 where each
    * triangle of a point cloud's local triangulations is listed by each of its corners). */
  double weight;
};

/** \brief Assemble the cotangent stiffness and lumped mass of triangles over \a positions, on the
  * largest connected part (by area) of the triangles that have an area.
  *
  * A triangle whose area is below 1e-12 of the mean triangle area is skipped: its cotangents are
  * not defined. Vertices no kept triangle uses, and smaller connected parts, are left out and
  * counted in \a dropped_vertices; each would add a zero eigenvalue and a spectrum of its own.
  * Obtuse triangles give negative weights, as the cotangent formula does; non-manifold edges sum
  * the weights of every triangle on them.
  * \param[in] positions the vertices, one per column
  * \param[in] triangles indices into \a positions (checked by the callers)
  * \param[out] laplacian the operator; rows empty when no triangle has an area
  */
void
assembleCotangentLaplacian (const Eigen::Matrix3Xd &positions, const std::vector<LaplacianTriangle> &triangles,
                            LaplaceBeltramiOperator &laplacian);
} // namespace isomatch
} // namespace pcl
