#include <pfem/fem/step_diagnostics.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pfem
{
  namespace
  {
    /// The particle whose free owned DoFs carry the largest |rhs| (and
    /// its square), or invalid_unsigned_int when no particle has one.
    template <int dim>
    std::pair<unsigned int, double>
      particle_of_largest_residual(const LinearSystem<dim>  &system,
                                   const ParticleCloud<dim> &cloud,
                                   const FESpace<dim>       &space)
    {
      double       largest = 0.;
      unsigned int where   = numbers::invalid_unsigned_int;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (space.particle_dofs[p][0] == numbers::invalid_dof_index)
            continue;
          double r2 = 0.;
          for (const auto i : space.particle_dofs[p])
            if (system.owns(i) && !system.prescribed(i))
              r2 += system.rhs()[i] * system.rhs()[i];
          if (r2 > largest)
            {
              largest = r2;
              where   = p;
            }
        }
      return {where, largest};
    }
  } // namespace

  template <int dim>
  std::string
    largest_residual(const LinearSystem<dim>  &system,
                     const ParticleCloud<dim> &cloud,
                     const FESpace<dim>       &space)
  {
    const auto [where, largest] =
      particle_of_largest_residual(system, cloud, space);
    if (where == numbers::invalid_unsigned_int)
      return "";
    std::ostringstream text;
    text << std::setprecision(3) << "; largest at a particle of body "
         << cloud.body[where] + 1 << " at " << cloud.position[where] << ": "
         << std::sqrt(largest) << " N";
    return text.str();
  }

  template <int dim>
  std::string
    tangent_check(LinearSystem<dim>                       &system,
                  const ParticleCloud<dim>                &cloud,
                  const FESpace<dim>                      &space,
                  Vector<double>                          &du,
                  const double                             h,
                  const std::function<bool(AssemblyPart)> &assemble,
                  const MPI_Comm                           comm)
  {
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      return "the tangent check runs on one rank only";
    // before the first correction the right-hand side carries the lifting
    // of the prescribed increments (-K g), not -R alone
    if (system.imposes_increments())
      return "no tangent check before the first correction (it imposes "
             "the prescribed increments)";
    // the particle of the largest residual and its free DoFs
    const unsigned int where =
      particle_of_largest_residual(system, cloud, space).first;
    if (where == numbers::invalid_unsigned_int)
      return "no free DoF to check";
    std::vector<types::global_dof_index> columns;
    for (const auto i : space.particle_dofs[where])
      if (!system.prescribed(i))
        columns.push_back(i);
    const types::global_dof_index n = system.n_dofs();
    const auto residual             = [&]() { // R = -rhs on the free rows
      Vector<double> R(n);
      for (types::global_dof_index i = 0; i < n; ++i)
        if (!system.prescribed(i))
          R[i] = -system.rhs()[i];
      return R;
    };
    std::ostringstream text;
    text << std::setprecision(3) << "tangent against differences "
         << "(h = " << h << " m) at the particle of body "
         << cloud.body[where] + 1 << " at " << cloud.position[where] << ":";
    const std::pair<AssemblyPart, const char *> parts[] = {
      {AssemblyPart::all, "all"},
      {AssemblyPart::elements, "elements"},
      {AssemblyPart::contributions, "contributions"}};
    std::vector<double> column_scale; // the whole tangent's, per column
    for (const auto &[part, name] : parts)
      {
        // the columns K e_j of the part's tangent at du, and R at du
        bool                        ok   = assemble(part);
        const Vector<double>        at_u = ok ? residual() : Vector<double>(n);
        std::vector<Vector<double>> K_columns;
        for (const auto j : columns)
          {
            if (!ok)
              break;
            TrilinosWrappers::MPI::Vector e(system.rhs()), Ke(system.rhs());
            e    = 0.;
            e[j] = 1.;
            e.compress(VectorOperation::insert);
            system.matrix().vmult(Ke, e);
            K_columns.emplace_back(n);
            double largest_entry = 0.;
            for (types::global_dof_index i = 0; i < n; ++i)
              {
                K_columns.back()[i] = Ke[i];
                if (!system.prescribed(i))
                  largest_entry = std::max(largest_entry, std::abs(Ke[i]));
              }
            // the parts are measured against the whole tangent's column
            if (part == AssemblyPart::all)
              column_scale.push_back(largest_entry);
          }
        double       worst = 0., scale_of_worst = 0.;
        unsigned int row_particle = where;
        for (unsigned int k = 0; k < columns.size() && ok; ++k)
          {
            const auto   j             = columns[k];
            const double u_j           = du[j];
            du[j]                      = u_j + h;
            ok                         = assemble(part);
            const Vector<double> plus  = ok ? residual() : Vector<double>(n);
            du[j]                      = u_j - h;
            ok                         = ok && assemble(part);
            const Vector<double> minus = ok ? residual() : Vector<double>(n);
            du[j]                      = u_j;
            if (!ok)
              break;
            // (none when the whole assembly failed: then the scale of
            // this part's own column)
            const double scale = k < column_scale.size() ?
                                   column_scale[k] :
                                   K_columns[k].linfty_norm();
            for (types::global_dof_index i = 0; i < n; ++i)
              {
                if (system.prescribed(i))
                  continue;
                // the nearest of the central and the one-sided
                // differences: a law's switch of state (loading,
                // stick/slip) between u and u + h or u - h leaves the
                // other side on the branch the tangent is of; a term the
                // tangent misses differs on all three
                const double forward  = (plus[i] - at_u[i]) / h;
                const double backward = (at_u[i] - minus[i]) / h;
                const double central  = 0.5 * (forward + backward);
                const double relative =
                  std::min({std::abs(K_columns[k][i] - central),
                            std::abs(K_columns[k][i] - forward),
                            std::abs(K_columns[k][i] - backward)}) /
                  std::max(scale, 1e-300);
                if (relative > worst)
                  {
                    worst          = relative;
                    scale_of_worst = scale;
                    row_particle   = space.dof_to_particle[i].first;
                  }
              }
          }
        text << " " << name << " ";
        if (!ok)
          text << "(an assembly failed)";
        else
          text << worst << " of " << scale_of_worst
               << " N/m at the row of the particle of body "
               << cloud.body[row_particle] + 1 << " at "
               << cloud.position[row_particle];
        text << ";";
      }
    return text.str();
  }

  template <int dim>
  std::function<void(std::vector<Point<3>> &, std::vector<unsigned int> &)>
    owned_dof_geometry(const FESpace<dim>       &space,
                       const ParticleCloud<dim> &cloud)
  {
    return [&space, &cloud](std::vector<Point<3>>     &x,
                            std::vector<unsigned int> &component) {
      x.clear();
      component.clear();
      for (const auto dof : space.locally_owned_dofs)
        {
          const auto pc = space.dof_to_particle[dof];
          Point<3>   y;
          for (unsigned int d = 0; d < dim; ++d)
            y[d] = cloud.position[pc.first][d];
          x.push_back(y);
          component.push_back(pc.second);
        }
    };
  }

#define PFEM_INSTANTIATE(d)                                       \
  template std::string largest_residual(const LinearSystem<d> &,  \
                                        const ParticleCloud<d> &, \
                                        const FESpace<d> &);      \
  template std::string tangent_check(                             \
    LinearSystem<d> &,                                            \
    const ParticleCloud<d> &,                                     \
    const FESpace<d> &,                                           \
    Vector<double> &,                                             \
    const double,                                                 \
    const std::function<bool(AssemblyPart)> &,                    \
    const MPI_Comm);                                              \
  template std::function<void(std::vector<Point<3>> &,            \
                              std::vector<unsigned int> &)>       \
    owned_dof_geometry(const FESpace<d> &, const ParticleCloud<d> &);
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
