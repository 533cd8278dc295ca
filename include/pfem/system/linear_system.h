// The linear system of a Newton iteration: the tangent matrix, the
// right-hand side -R on the free DoFs, the constraints of the prescribed
// DoFs, the sparsity pattern and where each element's entries go, and the
// ways a term adds to it (element matrices, single entries, nodal
// residuals). Knows DoFs and nodes, not mechanics: a unit test assembles a
// small problem through it alone (tests/unit/test_fem_linear_system.cc).
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <cstdint>
#include <vector>

namespace pfem
{
  using namespace dealii;

  /// Groups of nodes whose DoFs a term couples, each with each (a contact
  /// element, a pressure facet): the extra entries of the sparsity pattern.
  struct Couplings
  {
    std::vector<unsigned int> nodes;
    std::vector<unsigned int> start{0};

    template <typename Iterator>
    void
      add(Iterator first, Iterator last)
    {
      nodes.insert(nodes.end(), first, last);
      start.push_back(nodes.size());
    }
    unsigned int
      size() const
    {
      return start.size() - 1;
    }
  };

  /**
   * A linear system over `dim` DoFs per node, distributed by rows as the
   * owned IndexSet says (every rank holds every DoF's residual). The
   * order of use in a Newton step:
   *   set_constraints -> reinit (pattern) -> per iteration: zero, add_*,
   *   compress, a linear solve of matrix() solution() = rhs(), correction.
   * Sums are made in the order of the calls, so that the same calls give
   * the same matrix to the last bit whatever the number of threads.
   */
  template <int dim>
  class LinearSystem
  {
  public:
    LinearSystem(const MPI_Comm                comm,
                 const IndexSet               &owned,
                 const IndexSet               &relevant,
                 const types::global_dof_index n_dofs);

    /// The prescribed DoFs and their increments over the step. With
    /// `impose_by_first_solve`, the first correction imposes the
    /// increments through the linear system (inhomogeneous constraints),
    /// and the first iterate is 0 on them; else the first iterate takes
    /// them (first_iterate()) and every correction is 0 there.
    void
      set_constraints(std::vector<bool>   prescribed,
                      std::vector<double> increments,
                      const bool          impose_by_first_solve);

    /// The sparsity pattern: the owned cells' nodes (cell_nodes, with
    /// cell_owned) and DoFs (cell_dofs, in the element's local order), the
    /// DoFs of each node, and the extra couplings. Then where every
    /// owned cell's entries go.
    void
      reinit(
        const std::vector<std::array<unsigned int, dim + 1>>        &cell_nodes,
        const std::vector<bool>                                     &cell_owned,
        const std::vector<std::vector<types::global_dof_index>>     &cell_dofs,
        const std::vector<std::array<types::global_dof_index, dim>> &node_dofs,
        const Couplings                                             &couplings);

    /// The iterate the step starts from: the prescribed increments unless
    /// the first solve imposes them, 0 elsewhere.
    void
      first_iterate(Vector<double> &du) const;

    /// Before an assembly: matrix (with_matrix), rhs and the residual 0.
    void
      zero(const bool with_matrix);

    /// Owned cell c's rhs (-residual, local order) and matrix (may be
    /// null): the constrained rows and columns dropped, a constrained
    /// DoF's diagonal |its local diagonal| (as AffineConstraints::
    /// distribute_local_to_global), the residual of every DoF kept.
    void
      add_cell(const unsigned int        c,
               const FullMatrix<double> *cell_matrix,
               const Vector<double>     &cell_rhs);

    /// R added to the residual of `dof` (an owned one; others are
    /// ignored): to the right-hand side too when the DoF is free.
    void
      add_residual(const types::global_dof_index dof, const double R)
    {
      if (!owned.is_element(dof))
        return;
      full_residual_[dof] += R;
      if (!prescribed_[dof])
        rhs_[dof] -= R;
    }

    /// dR_row/d(du_column) += value, for an owned free row; a prescribed
    /// column is dropped (its increment is known).
    void
      add_matrix_entry(const types::global_dof_index row,
                       const types::global_dof_index column,
                       const double                  value)
    {
      if (prescribed_[column])
        return;
      matrix_.add(row, column, value);
    }

    /// After the assembly (collective).
    void
      compress(const bool with_matrix);

    /// The correction of the last solve on every DoF (replicated): the
    /// solution on the free DoFs, the prescribed increments (first solve
    /// that imposes them) or 0 on the prescribed ones.
    void
      correction(Vector<double> &delta);

    bool
      owns(const types::global_dof_index dof) const
    {
      return owned.is_element(dof);
    }
    bool
      prescribed(const types::global_dof_index dof) const
    {
      return prescribed_[dof];
    }
    double
      prescribed_increment(const types::global_dof_index dof) const
    {
      return prescribed_value[dof];
    }
    /// Whether the next correction imposes the prescribed increments.
    bool
      imposes_increments() const
    {
      return use_lifting;
    }

    TrilinosWrappers::SparseMatrix &
      matrix()
    {
      return matrix_;
    }
    TrilinosWrappers::MPI::Vector &
      rhs()
    {
      return rhs_;
    }
    const TrilinosWrappers::MPI::Vector &
      rhs() const
    {
      return rhs_;
    }
    TrilinosWrappers::MPI::Vector &
      solution()
    {
      return solution_;
    }
    /// R on every DoF this rank adds to (prescribed ones included: the
    /// reactions), summed over the ranks by the caller.
    Vector<double> &
      full_residual()
    {
      return full_residual_;
    }
    /// Sum of the squares of the element contributions to the free DoFs
    /// at the last assembly (this rank's): their size before they cancel.
    double
      force_scale() const
    {
      return force_scale_;
    }
    const IndexSet &
      owned_dofs() const
    {
      return owned;
    }
    types::global_dof_index
      n_dofs() const
    {
      return n_dofs_;
    }

  private:
    void
      locate_cell_entries(
        const std::vector<bool>                                 &cell_owned,
        const std::vector<std::vector<types::global_dof_index>> &cell_dofs);
    void
      add_cell_rhs(const unsigned int c, const Vector<double> &cell_rhs);
    void
      add_cell_matrix(const unsigned int c, const FullMatrix<double> &m);

    MPI_Comm                       comm;
    IndexSet                       owned, relevant;
    types::global_dof_index        n_dofs_;
    std::vector<bool>              prescribed_;
    std::vector<double>            prescribed_value;
    AffineConstraints<double>      constraints; // homogeneous
    AffineConstraints<double>      lifting;     // the increments
    bool                           has_lifting = false, use_lifting = false;
    TrilinosWrappers::SparseMatrix matrix_;
    TrilinosWrappers::MPI::Vector  rhs_, solution_;
    Vector<double>                 full_residual_;
    double                         force_scale_ = 0.;
    const std::vector<std::vector<types::global_dof_index>> *cell_dofs =
      nullptr;
    /// Where the entries of the owned cells' matrices go: per owned cell
    /// (in cell order) and local entry (i, j), the position in its row of
    /// the matrix's value array (this rank's rows, compressed; the row
    /// starts at row_start[row]), dropped (a constrained row or column)
    /// or another rank's row. 16 bits an entry: 144 a tetrahedron, their
    /// reading and writing bound the assembly's adds and the search of
    /// the positions. Empty when the matrix does not store its values in
    /// one array (or a row is longer than 65533): deal.II's path.
    std::vector<std::uint16_t> entry;
    std::vector<unsigned int>  entry_cell; // owned cell -> its block
    double                    *values    = nullptr;
    const int                 *row_start = nullptr;
    /// per owned cell and local DoF: this rank's row of the DoF (-1:
    /// another rank's)
    std::vector<int> entry_row;
  };
} // namespace pfem
