#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/system/linear_system.h>

#include <deal.II/base/parallel.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <Epetra_CrsMatrix.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace pfem
{
  namespace
  {
    /// LinearSystem::entry: not in the matrix (a constrained row or
    /// column), and a row another rank owns.
    constexpr std::uint16_t dropped_entry = 0xFFFF, remote_entry = 0xFFFE;
  } // namespace

  template <int dim>
  LinearSystem<dim>::LinearSystem(const MPI_Comm                comm,
                                  const IndexSet               &owned,
                                  const IndexSet               &relevant,
                                  const types::global_dof_index n_dofs)
      : comm(comm)
      , owned(owned)
      , relevant(relevant)
      , n_dofs_(n_dofs)
  {
  }

  template <int dim>
  void
    LinearSystem<dim>::set_constraints(std::vector<bool>   prescribed,
                                       std::vector<double> increments,
                                       const bool impose_by_first_solve)
  {
    prescribed_      = std::move(prescribed);
    prescribed_value = std::move(increments);
    IndexSet all(n_dofs_);
    all.add_range(0, n_dofs_);
    constraints.clear();
    constraints.reinit(all);
    for (types::global_dof_index i = 0; i < n_dofs_; ++i)
      if (prescribed_[i])
        constraints.add_line(i);
    constraints.close();
    has_lifting = false;
    for (types::global_dof_index i = 0; i < n_dofs_; ++i)
      if (prescribed_[i] && prescribed_value[i] != 0.)
        has_lifting = true;
    has_lifting = has_lifting && impose_by_first_solve;
    if (has_lifting)
      {
        lifting.reinit(all);
        for (types::global_dof_index i = 0; i < n_dofs_; ++i)
          if (prescribed_[i])
            {
              lifting.add_line(i);
              lifting.set_inhomogeneity(i, prescribed_value[i]);
            }
        lifting.close();
      }
    use_lifting = has_lifting;
  }

  template <int dim>
  void
    LinearSystem<dim>::first_iterate(Vector<double> &du) const
  {
    du.reinit(n_dofs_);
    if (!has_lifting)
      for (types::global_dof_index i = 0; i < n_dofs_; ++i)
        if (prescribed_[i])
          du[i] = prescribed_value[i];
  }

  template <int dim>
  void
    LinearSystem<dim>::reinit(
      const std::vector<std::array<unsigned int, dim + 1>>        &cell_nodes,
      const std::vector<bool>                                     &cell_owned,
      const std::vector<std::vector<types::global_dof_index>>     &dofs,
      const std::vector<std::array<types::global_dof_index, dim>> &node_dofs,
      const Couplings                                             &couplings)
  {
    cell_dofs = &dofs;
    DynamicSparsityPattern dsp(relevant);
    // What AffineConstraints::add_entries_local_to_global(cell DoFs, dsp,
    // false) adds over the owned cells, for constraints that only fix DoFs
    // (the prescribed ones): a free DoF is coupled with each free DoF of
    // the nodes it shares an owned cell with, a prescribed DoF with
    // itself. Built per node from the cells' unique edges, a sorted row at
    // a time (the per-cell insertion was 0.25 s a step at 162k DoFs).
    {
      std::vector<std::array<unsigned int, dim + 1>> owned_cells;
      for (unsigned int c = 0; c < cell_nodes.size(); ++c)
        if (cell_owned[c])
          owned_cells.push_back(cell_nodes[c]);
      const std::vector<std::pair<unsigned int, unsigned int>> edges =
        unique_edges<dim>(owned_cells);
      const unsigned int  n_nodes = node_dofs.size();
      const NodeAdjacency adjacency(edges, n_nodes);
      std::vector<bool>   in_owned_cell(n_nodes, false);
      for (const auto &cell : owned_cells)
        for (const unsigned int p : cell)
          in_owned_cell[p] = true;
      std::vector<types::global_dof_index> columns;
      for (unsigned int p = 0; p < n_nodes; ++p)
        {
          if (!in_owned_cell[p])
            continue;
          columns.clear();
          const auto add_free = [&](const unsigned int q) {
            for (unsigned int b = 0; b < dim; ++b)
              if (!prescribed_[node_dofs[q][b]])
                columns.push_back(node_dofs[q][b]);
          };
          add_free(p);
          for (unsigned int k = adjacency.start[p]; k < adjacency.start[p + 1];
               ++k)
            add_free(adjacency.neighbour[k]);
          std::sort(columns.begin(), columns.end());
          for (unsigned int a = 0; a < dim; ++a)
            {
              const auto row = node_dofs[p][a];
              if (prescribed_[row])
                dsp.add(row, row);
              else
                dsp.add_entries(row, columns.begin(), columns.end(), true);
            }
        }
    }
    // A coupling (a contact element, a pressure facet) joins nodes that
    // may share no owned element: each rank adds the rows it owns.
    for (unsigned int g = 0; g < couplings.size(); ++g)
      for (unsigned int k = couplings.start[g]; k < couplings.start[g + 1]; ++k)
        for (unsigned int a = 0; a < dim; ++a)
          {
            const auto row = node_dofs[couplings.nodes[k]][a];
            if (!owned.is_element(row) || prescribed_[row])
              continue;
            for (unsigned int l = couplings.start[g];
                 l < couplings.start[g + 1];
                 ++l)
              for (unsigned int b = 0; b < dim; ++b)
                if (!prescribed_[node_dofs[couplings.nodes[l]][b]])
                  dsp.add(row, node_dofs[couplings.nodes[l]][b]);
          }
    SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
    matrix_.reinit(owned, owned, dsp, comm);
    rhs_.reinit(owned, comm);
    solution_.reinit(owned, comm);
    full_residual_.reinit(n_dofs_);
    locate_cell_entries(cell_owned, dofs);
  }

  // The position of every entry of every owned cell's matrix in the
  // matrix's value array, found once per step: the assembly then adds an
  // element matrix without a search per entry (the index lookups of
  // Epetra's SumIntoGlobalValues were half of the assembly).
  template <int dim>
  void
    LinearSystem<dim>::locate_cell_entries(
      const std::vector<bool>                                 &cell_owned,
      const std::vector<std::vector<types::global_dof_index>> &dofs_of)
  {
    const Epetra_CrsMatrix &M       = matrix_.trilinos_matrix();
    int                    *offsets = nullptr, *columns = nullptr;
    entry.clear();
    if (M.ExtractCrsDataPointers(offsets, columns, values) != 0)
      {
        values = nullptr; // the deal.II path
        return;
      }
    row_start                  = offsets;
    const unsigned int n_cells = cell_owned.size();
    const unsigned int n_local = dim * (dim + 1);
    // Epetra sorts the columns of a row when it fills the matrix (checked:
    // a binary search needs it)
    bool sorted = true;
    for (int r = 0; r < M.NumMyRows() && sorted; ++r)
      sorted = std::is_sorted(columns + offsets[r], columns + offsets[r + 1]);
    entry_cell.assign(n_cells, numbers::invalid_unsigned_int);
    unsigned int n_owned = 0;
    for (unsigned int c = 0; c < n_cells; ++c)
      if (cell_owned[c])
        entry_cell[c] = n_owned++;
    entry.assign(std::size_t(n_owned) * n_local * n_local, dropped_entry);
    entry_row.assign(std::size_t(n_owned) * n_local, -1);
    // The local row and column of each DoF, looked up in Epetra's maps
    // once, before the threads (and not once per cell the DoF is in).
    std::vector<int> local_row(n_dofs_, -1), local_col(n_dofs_, -1);
    for (const auto dof : relevant)
      {
        local_row[dof] = M.LRID(static_cast<int>(dof));
        local_col[dof] = M.LCID(static_cast<int>(dof));
      }
    // Each cell's entries are its own: the cells are located on the
    // threads. A node's DoFs are consecutive columns of a row, so an entry
    // is first looked for right after the one found before it.
    std::atomic<bool> missing{false}, too_long{false};
    parallel::apply_to_subranges(
      0u,
      n_cells,
      [&](const unsigned int first, const unsigned int last) {
        std::vector<int> local_column(n_local);
        for (unsigned int c = first; c < last; ++c)
          {
            if (!cell_owned[c])
              continue;
            const auto &dofs = dofs_of[c];
            for (unsigned int j = 0; j < n_local; ++j)
              local_column[j] = local_col[dofs[j]];
            std::uint16_t *e =
              &entry[std::size_t(entry_cell[c]) * n_local * n_local];
            for (unsigned int i = 0; i < n_local; ++i)
              {
                const int row = local_row[dofs[i]];
                entry_row[std::size_t(entry_cell[c]) * n_local + i] = row;
                const int *begin = nullptr, *end = nullptr;
                if (row >= 0)
                  {
                    begin = columns + offsets[row];
                    end   = columns + offsets[row + 1];
                  }
                const int *last_found = nullptr;
                for (unsigned int j = 0; j < n_local; ++j)
                  {
                    std::uint16_t &where = e[i * n_local + j];
                    // a constrained row keeps its diagonal only
                    if (prescribed_[dofs[i]] ? i != j : prescribed_[dofs[j]])
                      continue;
                    if (row < 0)
                      {
                        where = remote_entry;
                        continue;
                      }
                    const int *it;
                    if (last_found != nullptr && last_found + 1 < end &&
                        last_found[1] == local_column[j])
                      it = last_found + 1;
                    else
                      it = sorted ?
                             std::lower_bound(begin, end, local_column[j]) :
                             std::find(begin, end, local_column[j]);
                    if (it == end || *it != local_column[j])
                      {
                        missing = true;
                        return;
                      }
                    if (it - begin >= remote_entry)
                      {
                        too_long = true;
                        return;
                      }
                    where      = static_cast<std::uint16_t>(it - begin);
                    last_found = it;
                  }
              }
          }
      },
      64);
    if (missing)
      throw std::logic_error("an element's entry is not in the sparsity "
                             "pattern");
    if (too_long) // the deal.II path
      {
        values = nullptr;
        entry.clear();
      }
  }

  template <int dim>
  void
    LinearSystem<dim>::zero(const bool with_matrix)
  {
    if (with_matrix)
      matrix_ = 0.;
    rhs_           = 0.;
    full_residual_ = 0.;
    force_scale_   = 0.;
  }

  template <int dim>
  void
    LinearSystem<dim>::add_cell(const unsigned int        c,
                                const FullMatrix<double> *cell_matrix,
                                const Vector<double>     &cell_rhs)
  {
    const auto &dofs = (*cell_dofs)[c];
    for (unsigned int i = 0; i < dofs.size(); ++i)
      {
        full_residual_[dofs[i]] -= cell_rhs(i);
        if (!prescribed_[dofs[i]])
          force_scale_ += cell_rhs(i) * cell_rhs(i);
      }
    if (cell_matrix != nullptr && use_lifting)
      lifting.distribute_local_to_global(*cell_matrix,
                                         cell_rhs,
                                         dofs,
                                         matrix_,
                                         rhs_,
                                         /*use_inhomogeneities_for_rhs=*/true);
    else if (cell_matrix != nullptr && values != nullptr)
      {
        add_cell_rhs(c, cell_rhs);
        add_cell_matrix(c, *cell_matrix);
      }
    else if (cell_matrix != nullptr)
      constraints.distribute_local_to_global(
        *cell_matrix, cell_rhs, dofs, matrix_, rhs_);
    else
      constraints.distribute_local_to_global(cell_rhs, dofs, rhs_);
  }

  /// Adds an owned cell's right-hand side as AffineConstraints::
  /// distribute_local_to_global does for homogeneous constraints (the
  /// constrained entries dropped), at the rows found once per step.
  template <int dim>
  void
    LinearSystem<dim>::add_cell_rhs(const unsigned int    c,
                                    const Vector<double> &cell_rhs)
  {
    const auto        &dofs    = (*cell_dofs)[c];
    const unsigned int n_local = dofs.size();
    const int         *row = &entry_row[std::size_t(entry_cell[c]) * n_local];
    double            *rhs = rhs_.trilinos_vector()[0];
    for (unsigned int i = 0; i < n_local; ++i)
      {
        if (prescribed_[dofs[i]])
          continue;
        if (row[i] >= 0)
          rhs[row[i]] += cell_rhs(i);
        else
          {
            const types::global_dof_index dof   = dofs[i];
            const double                  value = cell_rhs(i);
            rhs_.add(1, &dof, &value);
          }
      }
  }

  /// Adds an owned cell's matrix as AffineConstraints::
  /// distribute_local_to_global does for homogeneous constraints: the
  /// constrained rows and columns dropped, a constrained DoF's diagonal
  /// given |its local diagonal| (the average |diagonal| of the cell when
  /// that is 0). The same sums in the same order: the same matrix to the
  /// last bit.
  template <int dim>
  void
    LinearSystem<dim>::add_cell_matrix(const unsigned int        c,
                                       const FullMatrix<double> &cell_matrix)
  {
    const auto          &dofs    = (*cell_dofs)[c];
    const unsigned int   n_local = dofs.size();
    const std::uint16_t *e =
      &entry[std::size_t(entry_cell[c]) * n_local * n_local];
    const int *row     = &entry_row[std::size_t(entry_cell[c]) * n_local];
    double     average = 0.;
    for (unsigned int i = 0; i < n_local; ++i)
      average += std::abs(cell_matrix(i, i));
    average /= n_local;
    for (unsigned int i = 0; i < n_local; ++i)
      {
        double *row_values = row[i] >= 0 ? values + row_start[row[i]] : nullptr;
        for (unsigned int j = 0; j < n_local; ++j)
          {
            const std::uint16_t where = e[i * n_local + j];
            if (where == dropped_entry)
              continue;
            double value = cell_matrix(i, j);
            if (prescribed_[dofs[i]])
              value = std::abs(value) != 0. ? std::abs(value) : average; // i==j
            if (where == remote_entry)
              matrix_.add(dofs[i], dofs[j], value);
            else
              row_values[where] += value;
          }
      }
  }

  template <int dim>
  void
    LinearSystem<dim>::compress(const bool with_matrix)
  {
    if (with_matrix)
      matrix_.compress(VectorOperation::add);
    rhs_.compress(VectorOperation::add);
  }

  template <int dim>
  void
    LinearSystem<dim>::correction(Vector<double> &delta)
  {
    if (use_lifting)
      lifting.distribute(solution_);
    else
      constraints.distribute(solution_);
    delta.reinit(n_dofs_);
    for (const auto dof : owned)
      delta[dof] = solution_[dof];
    Utilities::MPI::sum(delta, comm, delta);
    for (types::global_dof_index i = 0; i < n_dofs_; ++i)
      if (prescribed_[i])
        delta[i] = use_lifting ? prescribed_value[i] : 0.;
    use_lifting = false;
  }

  template class LinearSystem<2>;
  template class LinearSystem<3>;
} // namespace pfem
