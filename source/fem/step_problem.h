// One solve of the mechanics as a NewtonProblem (Box 4 step 5): the
// geometry at t, the constraints, the cells' laws, the assembly of the
// element terms and the contributions at the iterate, the linear solve and
// the results of the step. Private to source/fem: mechanics.cc, the run's
// MechanicsSolver, makes one per try of a step.
#pragma once

#include <pfem/core/step_error.h>
#include <pfem/fem/loads.h>
#include <pfem/fem/mechanics.h>
#include <pfem/fem/newton.h>
#include <pfem/fem/step_diagnostics.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parallel.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace pfem
{
  namespace fem_internal
  {
    /// deal.II's exception text is a page (file, line, stack trace): its
    /// "Additional information" on one line.
    inline std::string
      short_message(const std::string &what)
    {
      const auto  info = what.find("Additional information:");
      std::string message =
        info == std::string::npos ?
          Utilities::trim(what.substr(0, what.find('\n'))) :
          Utilities::trim(
            what.substr(info + 23, what.find("\n\n", info) - info - 23));
      for (char &c : message)
        if (c == '\n')
          c = ' ';
      return message.empty() ? std::string("unknown error") : message;
    }

    /// Constant P1 shape-function gradients and volume of one element in
    /// the configuration at t.
    template <int dim>
    struct ElementGeometry
    {
      std::array<Tensor<1, dim>, dim + 1> grad;
      double                              volume = 0.;
      Point<dim>                          centroid;
    };

    /// What the solver holds for the run, as one solve reads it.
    template <int dim>
    struct RunData
    {
      MPI_Comm                                                   comm;
      const std::vector<std::unique_ptr<Material<dim>>>         &materials;
      const std::vector<BoundaryCondition<dim>>                 &conditions;
      const std::vector<std::unique_ptr<CellContribution<dim>>> &terms;
      const NewtonParameters                                    &newton;
      const std::function<bool()>                               &stop_check;
      LinearSolverChain                                         &solver;
    };

    /**
     * One solve as a NewtonProblem: a step (kind.initial == false) or the
     * initial acceleration M a0 = f_ext - f_int - C v0 (one linear solve
     * with the mass matrix, constrained DoFs at zero acceleration). The
     * set-up builds what stays fixed during Newton (the geometry at t, the
     * constraints, the pattern, the cells' laws); assemble() evaluates the
     * element terms and the contributions at the iterate du; results()
     * fills the StepResult.
     */
    template <int dim>
    class StepProblem : public NewtonProblem
    {
    public:
      StepProblem(const RunData<dim>   &run,
                  const StepInput<dim> &input,
                  const StepKind       &kind,
                  const double          thickness)
          : run(run)
          , input(input)
          , cloud(*input.cloud)
          , space(*input.space)
          , kind(kind)
          , view{input,
                 this->kind,
                 input.time + (kind.initial ? 0. : input.dt),
                 thickness}
          , n_cells(space.triangulation.n_active_cells())
          , system(run.comm,
                   space.locally_owned_dofs,
                   space.locally_relevant_dofs,
                   space.n_dofs())
      {
        AssertDimension(input.old_states->size(), n_cells);
        contributions = input.contributions;
        loads         = create_condition_loads<dim>(run.conditions);
        contributions.push_back(loads.get());
      }

      /// Everything fixed during Newton; the residual's reference.
      double
        setup();

      NewtonAssembly
        assemble() override
      {
        NewtonAssembly a;
        a.ok = assemble_system(a.why);
        if (!a.ok)
          {
            a.inverted = inverted_;
            return a;
          }
        a.residual_norm = system.rhs().l2_norm();
        a.force_scale =
          std::sqrt(Utilities::MPI::sum(system.force_scale(), run.comm));
        a.state_changes = changes;
        return a;
      }
      NewtonCorrection
        solve_and_correct() override
      {
        NewtonCorrection c;
        c.ok = solve_system(c.why);
        return c.ok ? measured(c) : c;
      }
      NewtonCorrection
        halve_correction() override;
      bool
        stop_requested() override
      {
        return !kind.initial && run.stop_check && run.stop_check();
      }
      std::string
        describe_residual() const override
      {
        std::string text = largest_residual(system, cloud, space);
        if (damage_switches > 0)
          text += "; " + std::to_string(damage_switches) +
                  " elements switched between growing and holding damage";
        return text;
      }
      unsigned int
        linear_iterations() const override
      {
        return result.linear_iterations;
      }
      /// Newton/Check tangent (step_diagnostics.h), h 1e-8 of the mean
      /// element size (truncation O(h^2) centrally, O(h) one-sided;
      /// round-off eps |u| / h: below 1e-7 of a column on the tests'
      /// inputs); assembles again at du after it.
      std::string
        check_tangent() override
      {
        double volume = 0.;
        for (const auto &g : geometry)
          volume += g.volume;
        const double h =
          1e-8 * std::pow(volume / std::max<std::size_t>(geometry.size(), 1),
                          1. / dim);
        std::string why;
        const auto  assemble = [&](const AssemblyPart p) {
          part = p;
          return assemble_system(why);
        };
        std::string text =
          (kind.secant_tangent ? "the secant damage tangent (by design not "
                                 "the derivative where damage grows): " :
                                 "") +
          tangent_check(system, cloud, space, du, h, assemble, run.comm);
        assemble(AssemblyPart::all);
        return text;
      }

      void
        results();

      StepResult<dim> result;
      /// The last assembly failed for a reason a smaller time step cannot
      /// change (UnrecoverableStepError).
      bool fatal = false;

    private:
      /// The element terms and the contributions at du; false when an
      /// element fails (on any rank; why says why, inverted_ whether it is
      /// at det F <= 0).
      bool
        assemble_system(std::string &why);
      /// The linear solve and du += its correction; false when the solver
      /// fails (on any rank).
      bool
        solve_system(std::string &why);
      /// c with the norms of the last correction and of du.
      NewtonCorrection
        measured(NewtonCorrection c) const
      {
        c.correction_norm = last_delta.l2_norm();
        c.iterate_norm    = du.l2_norm();
        return c;
      }
      void
        setup_geometry();
      void
        setup_constraints();
      void
        setup_cells();
      /// One cell's contributions, computed on a thread.
      struct CellWork
      {
        FullMatrix<double> matrix;
        Vector<double>     rhs;
        double             mass = 0., kinetic = 0., strain = 0., gravity = 0.;
        double             dissipated = 0.;
        bool               ok         = true;
        /// the failure is an UnrecoverableStepError
        bool fatal = false;
        /// the failure is an element at det F <= 0
        bool        inverted = false;
        std::string why;
      };
      void
        compute_cell(const unsigned int c,
                     CellState<dim>    &cell,
                     CellOutput<dim>   &out,
                     CellWork          &w);
      void
        set_kinematics(const unsigned int c, CellState<dim> &cell) const;
      /// the contributions of a chunk of cells (assemble)
      static constexpr unsigned int chunk = 1024;

      const RunData<dim>       &run;
      const StepInput<dim>     &input;
      const ParticleCloud<dim> &cloud;
      const FESpace<dim>       &space;
      const StepKind            kind;
      const StepView<dim>       view;
      const unsigned int        n_cells;

      LinearSystem<dim>                        system;
      ExternalForces                           forces;
      std::vector<SystemContribution<dim> *>   contributions;
      std::unique_ptr<SystemContribution<dim>> loads;

      std::vector<ElementGeometry<dim>>                 geometry;
      std::vector<bool>                                 owned;
      std::vector<std::vector<types::global_dof_index>> cell_dofs;
      /// The boundary condition whose reaction each DoF counts in (-1:
      /// not constrained).
      std::vector<int> reaction_owner;
      // per cell: the law, the small-strain elasticity of each material
      // (the damping stress), the state at t with its crack-band size
      std::vector<unsigned int>            cell_material;
      std::vector<SymmetricTensor<4, dim>> elasticity;
      std::vector<MaterialPointState<dim>> old_with_size;
      std::vector<unsigned int>            component, node;
      std::vector<CellWork>                work;

      // the iterate and what its assembly gave
      Vector<double>                       du;
      std::vector<MaterialPointState<dim>> new_states;
      std::vector<SymmetricTensor<2, dim>> strain_increment;
      double kinetic = 0., strain = 0., pe = 0., mass = 0.;
      double dissipated = 0.;
      /// the strain energy of the first assembly (du = 0 in a step: the
      /// state at t on this step's mesh), and whether it is taken
      double       strain_at_start = 0.;
      bool         start_taken     = false;
      unsigned int changes         = 0;
      double       stored_energy   = 0.;
      /// the last Newton correction, halved when its iterate inverts an
      /// element
      Vector<double> last_delta;
      /// the last assembly failed at an element with det F <= 0 (on any
      /// rank)
      bool inverted_ = false;
      /// What assemble_system adds (the tangent check's parts).
      AssemblyPart part = AssemblyPart::all;
      /// For the log: whether each element's damage grows in the step at
      /// the last full assembly, and how many switched since the one
      /// before (a switch of state Newton's tangent cannot see coming).
      std::vector<char> damage_grows;
      unsigned int      damage_switches = 0;
    };

    template <int dim>
    double
      StepProblem<dim>::setup()
    {
      setup_geometry();
      setup_constraints();
      forces.reinit(space.n_dofs());
      for (auto *term : contributions)
        term->setup(view, forces);
      {
        ScopedPhase phase(result.timings.build);
        Couplings   couplings;
        for (const auto *term : contributions)
          term->add_couplings(view, couplings);
        system.reinit(space.cell_particles,
                      owned,
                      cell_dofs,
                      space.particle_dofs,
                      couplings);
      }
      setup_cells();
      // Reference for the relative residual: the external forces (gravity
      // + loads on the free DoFs; gravity is in the residual at du = 0 for
      // a body at rest, so the first residual covers it too).
      double local = 0.;
      for (const auto dof : space.locally_owned_dofs)
        if (!system.prescribed(dof))
          local += (forces.fixed[dof] + forces.follower_start[dof]) *
                   (forces.fixed[dof] + forces.follower_start[dof]);
      return std::sqrt(Utilities::MPI::sum(local, run.comm));
    }

    // ---- geometry of the configuration at t (fixed during Newton) ----
    template <int dim>
    void
      StepProblem<dim>::setup_geometry()
    {
      ScopedPhase phase(result.timings.build);
      geometry.resize(n_cells);
      owned.assign(n_cells, false);
      cell_dofs.resize(n_cells);
      FEValues<dim> fe_values(space.mapping,
                              space.fe,
                              space.quadrature,
                              update_gradients | update_JxW_values);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        {
          const unsigned int c = cell->active_cell_index();
          owned[c]             = cell->is_locally_owned();
          if (!owned[c])
            continue;
          cell_dofs[c].resize(space.fe.n_dofs_per_cell());
          cell->get_dof_indices(cell_dofs[c]);
          fe_values.reinit(cell);
          ElementGeometry<dim> &g = geometry[c];
          g.volume                = fe_values.JxW(0);
          if (!(g.volume > 0.))
            throw std::runtime_error("an element of the mesh has no volume");
          for (unsigned int i = 0; i < space.fe.n_dofs_per_cell(); ++i)
            {
              const auto ci = space.fe.system_to_component_index(i);
              if (ci.first == 0)
                g.grad[ci.second] = fe_values.shape_grad_component(i, 0, 0);
            }
          for (unsigned int k = 0; k < dim + 1; ++k)
            g.centroid += cloud.position[space.cell_particles[c][k]] /
                          static_cast<double>(dim + 1);
        }
      result.cell_owned = owned;
    }

    // ---- prescribed motions at t + dt ----
    template <int dim>
    void
      StepProblem<dim>::setup_constraints()
    {
      const types::global_dof_index n_dofs = space.n_dofs();
      const double                  time = input.time, t_new = view.t_new;
      std::vector<bool>             prescribed(n_dofs, false);
      std::vector<double>           value(n_dofs, 0.);
      reaction_owner.assign(n_dofs, -1);
      result.reactions.assign(run.conditions.size(), Tensor<1, dim>());
      for (unsigned int b = 0; b < run.conditions.size(); ++b)
        {
          const auto &bc = run.conditions[b];
          if (!bc.is_constraint())
            continue;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            {
              if (space.particle_dofs[p][0] == numbers::invalid_dof_index ||
                  !bc.selects(cloud, p))
                continue;
              for (unsigned int d = 0; d < dim; ++d)
                if (bc.components[d])
                  {
                    const auto dof    = space.particle_dofs[p][d];
                    double     target = 0.;
                    if (bc.type == ConditionType::displacement)
                      target = bc.value_at(t_new)[d] - cloud.displacement[p][d];
                    else if (bc.type == ConditionType::velocity)
                      // trapezoidal: exact for the linear ramp
                      target = 0.5 * input.dt *
                               (bc.value_at(time)[d] + bc.value_at(t_new)[d]);
                    else if (bc.type == ConditionType::rigid_motion)
                      // from the current position, so that the closed form
                      // motion is followed without drift
                      target = bc.rigid_motion_position(cloud.position[p],
                                                        time,
                                                        t_new)[d] -
                               cloud.position[p][d];
                    if (kind.initial)
                      target = 0.; // prescribed acceleration: zero
                    prescribed[dof] = true;
                    value[dof]      = target;
                    // the condition whose value the DoF takes (the last
                    // that constrains it) owns its reaction
                    reaction_owner[dof] = b;
                  }
            }
        }
      // The first Newton iteration of a step with prescribed motion starts
      // from du = 0 and imposes the prescribed increments through the
      // linear system (inhomogeneous constraints): the predictor spreads
      // them over the body with the tangent of the state at t. Starting
      // from du = the prescribed values instead strains only the elements
      // at the constrained particles, which drives a softening law far past
      // its peak in the first iterate (a singular tangent there).
      system.set_constraints(std::move(prescribed),
                             std::move(value),
                             /*impose_by_first_solve=*/!kind.initial);
      system.first_iterate(du);
    }

    template <int dim>
    void
      StepProblem<dim>::setup_cells()
    {
      for (const auto &material : run.materials)
        elasticity.push_back(material->elasticity_tensor());
      // The law of each cell (cell_material, particle_cloud.h).
      const auto &old_states = *input.old_states;
      cell_material.resize(n_cells);
      old_with_size = old_states;
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const unsigned int best =
            pfem::cell_material(cloud, space.cell_particles[c]);
          AssertThrow(best < run.materials.size(),
                      ExcMessage("particle material index out of range"));
          cell_material[c]                = best;
          old_with_size[c].secant_tangent = kind.secant_tangent;
          old_with_size[c].time_step      = kind.initial ? 0. : input.dt;
          // crack band of the element's reference volume: the current one
          // grows as a crack opens (less dissipation, measured)
          if (owned[c])
            old_with_size[c].element_size = characteristic_length(
              dim,
              geometry[c].volume /
                std::abs(determinant(old_states[c].deformation_gradient)));
        }
      for (const auto *term : contributions)
        term->prepare_cell_states(view, owned, old_with_size);
      for (unsigned int i = 0; i < space.fe.n_dofs_per_cell(); ++i)
        {
          const auto ci = space.fe.system_to_component_index(i);
          component.push_back(ci.first);
          node.push_back(ci.second);
        }
      new_states.resize(n_cells);
      strain_increment.resize(n_cells);
      work.resize(std::min(chunk, n_cells));
      for (auto &w : work)
        {
          w.matrix.reinit(space.fe.n_dofs_per_cell(),
                          space.fe.n_dofs_per_cell());
          w.rhs.reinit(space.fe.n_dofs_per_cell());
        }
    }

    /*
     * Assemble the residual R = f_int + f_inertia + f_damping - f_ext at
     * the iterate du and the tangent dR/d(du): the element terms, then the
     * contributions (the rooms' above fem, then fem's loads). rhs = -R on
     * the free DoFs. Returns false when an element fails (on any rank).
     */
    template <int dim>
    bool
      StepProblem<dim>::assemble_system(std::string &why)
    {
      ScopedPhase phase(result.timings.build);
      inverted_ = false;
      system.zero(/*with_matrix=*/true);
      kinetic = strain = pe = mass = dissipated = 0.;
      bool        ok = true, fatal_here = false, flipped = false;
      std::string local_why;
      // Cells in chunks: the element terms of a chunk are computed on the
      // threads, then added in cell order on this one, so that every sum
      // is the one of a serial run to the last bit whatever the number of
      // threads.
      const bool with_cells = part != AssemblyPart::contributions;
      for (unsigned int first = 0; first < n_cells && ok && with_cells;
           first += chunk)
        {
          const unsigned int last = std::min(first + chunk, n_cells);
          parallel::apply_to_subranges(
            first,
            last,
            [&](const unsigned int begin, const unsigned int end) {
              CellState<dim> cell;
              cell.component = &component;
              cell.node      = &node;
              CellOutput<dim> out;
              for (unsigned int c = begin; c < end; ++c)
                if (owned[c])
                  compute_cell(c, cell, out, work[c - first]);
            },
            16);
          for (unsigned int c = first; c < last; ++c)
            {
              if (!owned[c])
                continue;
              CellWork &w = work[c - first];
              if (!w.ok)
                {
                  ok         = false;
                  fatal_here = w.fatal;
                  flipped    = w.inverted;
                  local_why  = w.why;
                  break;
                }
              mass += w.mass;
              kinetic += w.kinetic;
              strain += w.strain;
              pe += w.gravity;
              dissipated += w.dissipated;
              system.add_cell(c, &w.matrix, w.rhs);
            }
        }
      if (ok && !start_taken)
        {
          strain_at_start = strain;
          start_taken     = true;
        }
      changes         = 0;
      stored_energy   = 0.;
      forces.follower = 0.;
      if (ok && part != AssemblyPart::elements)
        for (auto *term : contributions)
          {
            term->assemble(view, du, /*with_matrix=*/true, system, forces);
            changes += term->state_changes();
            stored_energy += term->energy();
          }
      if (Utilities::MPI::min(ok ? 1 : 0, run.comm) != 1)
        {
          why =
            local_why.empty() ? "an element failed on another rank" : local_why;
          fatal     = Utilities::MPI::max(fatal_here ? 1 : 0, run.comm) != 0;
          inverted_ = Utilities::MPI::max(flipped ? 1 : 0, run.comm) != 0;
          return false;
        }
      system.compress(/*with_matrix=*/true);
      if (part == AssemblyPart::all && run.newton.log_iterations)
        {
          const auto &old_states = *input.old_states;
          const bool  first      = damage_grows.empty();
          damage_grows.resize(n_cells, 0);
          damage_switches = 0;
          for (unsigned int c = 0; c < n_cells; ++c)
            {
              if (!owned[c])
                continue;
              const char grows =
                new_states[c].internal[InternalVariable::damage] >
                old_states[c].internal[InternalVariable::damage];
              if (!first && grows != damage_grows[c])
                ++damage_switches;
              damage_grows[c] = grows;
            }
          damage_switches = Utilities::MPI::sum(damage_switches, run.comm);
        }
      return true;
    }

    /// The nodal kinematics of cell c at the iterate, in local vertex
    /// order: du, and the Newmark velocity and acceleration it implies.
    template <int dim>
    void
      StepProblem<dim>::set_kinematics(const unsigned int c,
                                       CellState<dim>    &cell) const
    {
      const auto &dofs = cell_dofs[c];
      for (unsigned int i = 0; i < dofs.size(); ++i)
        cell.u[node[i]][component[i]] = du[dofs[i]];
      for (unsigned int k = 0; k < dim + 1; ++k)
        {
          const unsigned int p = space.cell_particles[c][k];
          cell.v_old[k]        = cloud.velocity[p];
          cell.a_old[k]        = cloud.acceleration[p];
          if (kind.initial)
            {
              cell.v_new[k] = cell.v_old[k];
              cell.a_new[k] = Tensor<1, dim>();
            }
          else
            {
              const Newmark &nm = kind.newmark;
              cell.a_new[k] =
                nm.acceleration(cell.u[k], cell.v_old[k], cell.a_old[k]);
              cell.v_new[k] =
                nm.velocity(cell.v_old[k], cell.a_old[k], cell.a_new[k]);
            }
        }
    }

    /// The element terms of owned cell c at the iterate (on a thread):
    /// rhs = -residual, the matrix, the energies, the new state.
    template <int dim>
    void
      StepProblem<dim>::compute_cell(const unsigned int c,
                                     CellState<dim>    &cell,
                                     CellOutput<dim>   &out,
                                     CellWork          &w)
    {
      constexpr unsigned int      n_nodes = dim + 1;
      const unsigned int          n_local = dim * n_nodes;
      const ElementGeometry<dim> &g       = geometry[c];
      w.ok                                = true;
      w.fatal                             = false;
      w.inverted                          = false;
      cell.grad                           = g.grad;
      cell.volume                         = g.volume * view.thickness;
      cell.centroid                       = g.centroid;
      cell.material   = run.materials[cell_material[c]].get();
      cell.elasticity = &elasticity[cell_material[c]];
      cell.old_state  = &old_with_size[c];
      cell.density    = cell.material->properties().density /
                     determinant((*input.old_states)[c].deformation_gradient);
      set_kinematics(c, cell);
      Tensor<2, dim> grad_du, grad_v;
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          grad_du += outer_product(cell.u[k], g.grad[k]);
          grad_v += outer_product(cell.v_new[k], g.grad[k]);
        }
      cell.F      = Tensor<2, dim>(unit_symmetric_tensor<dim>()) + grad_du;
      cell.grad_v = grad_v;
      // the digits of a small step strain (MaterialPointState)
      old_with_size[c].step_gradient     = grad_du;
      old_with_size[c].has_step_gradient = true;
      if (!(determinant(cell.F) > 0.))
        {
          // say where: a user finds the body and the place in the VTU
          std::ostringstream where;
          where << std::setprecision(4) << "an element of body "
                << cloud.body[space.cell_particles[c][0]] + 1
                << " inverted (det F <= 0) at (";
          for (unsigned int d = 0; d < dim; ++d)
            where << (d > 0 ? ", " : "") << g.centroid[d];
          where << ")";
          w.ok       = false;
          w.inverted = true;
          w.why      = where.str();
          return;
        }
      out.residual.assign(n_local, 0.);
      w.matrix           = 0.;
      out.matrix         = &w.matrix;
      out.kinetic_energy = out.strain_energy = out.gravity_energy = 0.;
      out.dissipated_energy                                       = 0.;
      try
        {
          for (const auto &term : run.terms)
            term->add(cell, kind, out);
        }
      catch (const UnrecoverableStepError &e)
        {
          w.ok    = false;
          w.fatal = true;
          w.why   = e.what();
          return;
        }
      catch (const std::exception &e)
        {
          w.ok  = false;
          w.why = e.what();
          return;
        }
      new_states[c]       = out.new_state;
      strain_increment[c] = symmetrize(grad_du);
      for (unsigned int i = 0; i < n_local; ++i)
        w.rhs(i) = -out.residual[i];
      w.mass       = cell.density * cell.volume;
      w.kinetic    = out.kinetic_energy;
      w.strain     = out.strain_energy;
      w.dissipated = out.dissipated_energy;
      w.gravity    = out.gravity_energy;
    }

    /// The linear solve of one Newton iteration and du += its correction
    /// (replicated on every rank). A failure may be reported on some ranks
    /// only (the distributed direct solver): every rank leaves the
    /// iteration together.
    template <int dim>
    bool
      StepProblem<dim>::solve_system(std::string &why)
    {
      {
        ScopedPhase        phase(result.timings.solve);
        std::string        solver_failure;
        LinearSolveContext context;
        context.tolerance         = run.newton.linear_tolerance;
        context.max_iterations    = run.newton.linear_max_iterations;
        context.setup_every_solve = run.newton.amg_every_iteration;
        context.block_size        = dim;
        context.dof_geometry      = owned_dof_geometry(space, cloud);
        try
          {
            result.linear_iterations +=
              run.solver.solve(context,
                               system.matrix(),
                               system.solution(),
                               system.rhs(),
                               result.linear_fallbacks);
          }
        catch (const std::exception &e)
          {
            solver_failure = short_message(e.what());
          }
        if (Utilities::MPI::max(solver_failure.empty() ? 0 : 1, run.comm) != 0)
          {
            why = "the linear solver failed (" +
                  (solver_failure.empty() ? std::string("on another rank") :
                                            solver_failure) +
                  "); a singular tangent, e.g. of a fully softened "
                  "element, is one cause";
            return false;
          }
      }
      Vector<double> delta;
      system.correction(delta);
      du += delta;
      last_delta.swap(delta);
      return true;
    }

    template <int dim>
    NewtonCorrection
      StepProblem<dim>::halve_correction()
    {
      for (types::global_dof_index i = 0; i < du.size(); ++i)
        if (!system.prescribed(i))
          {
            last_delta[i] *= 0.5;
            du[i] -= last_delta[i];
          }
      NewtonCorrection c;
      c.ok = true;
      return measured(c);
    }

    // ---- results on every rank ----
    template <int dim>
    void
      StepProblem<dim>::results()
    {
      Vector<double> &full_residual = system.full_residual();
      Utilities::MPI::sum(full_residual, run.comm, full_residual);
      result.delta_u.assign(cloud.size(), Tensor<1, dim>());
      result.velocity.assign(cloud.size(), Tensor<1, dim>());
      result.acceleration.assign(cloud.size(), Tensor<1, dim>());
      // energies of the last assembly: the state at t + dt (at t for the
      // initial state, assembled at du = 0)
      result.kinetic_energy    = Utilities::MPI::sum(kinetic, run.comm);
      result.strain_energy     = Utilities::MPI::sum(strain, run.comm);
      result.dissipated_energy = Utilities::MPI::sum(dissipated, run.comm);
      result.start_strain_energy =
        Utilities::MPI::sum(strain_at_start, run.comm);
      result.gravity_energy = Utilities::MPI::sum(pe, run.comm);
      result.mass           = Utilities::MPI::sum(mass, run.comm);
      result.contact_energy = stored_energy; // the same on every rank
      const auto in_mesh    = [&](const unsigned int p) {
        return space.particle_dofs[p][0] != numbers::invalid_dof_index;
      };
      if (kind.initial)
        {
          // the linear solve gave M a0 = rhs: du holds a0
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (in_mesh(p))
              for (unsigned int d = 0; d < dim; ++d)
                result.acceleration[p][d] = du[space.particle_dofs[p][d]];
          return;
        }
      const Newmark &nm = kind.newmark;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          {
            Tensor<1, dim> u;
            for (unsigned int d = 0; d < dim; ++d)
              u[d] = du[space.particle_dofs[p][d]];
            result.delta_u[p] = u;
            if (kind.quasi_static)
              {
                result.velocity[p]     = u / input.dt;
                result.acceleration[p] = Tensor<1, dim>();
              }
            else
              {
                result.acceleration[p] =
                  nm.acceleration(u, cloud.velocity[p], cloud.acceleration[p]);
                result.velocity[p] = nm.velocity(cloud.velocity[p],
                                                 cloud.acceleration[p],
                                                 result.acceleration[p]);
              }
          }
      // each constrained DoF counted once, for the condition that owns it:
      // the total force the constraints exert (contact included)
      double power = 0., work_done = 0.;
      result.particle_reaction.assign(cloud.size(), Tensor<1, dim>());
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto dof = space.particle_dofs[p][d];
              if (reaction_owner[dof] >= 0)
                {
                  result.reactions[reaction_owner[dof]][d] +=
                    full_residual[dof];
                  result.particle_reaction[p][d] = full_residual[dof];
                }
            }
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh(p))
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto   dof = space.particle_dofs[p][d];
              const double f   = forces.fixed[dof] + forces.follower[dof];
              power += f * result.velocity[p][d];
              work_done +=
                0.5 * (forces.at_start[dof] + f) * result.delta_u[p][d];
            }
      result.external_power          = power;
      result.external_work_increment = work_done;

      // per-cell data for the transfer
      result.old_states       = *input.old_states;
      result.new_states       = std::move(new_states);
      result.strain_increment = std::move(strain_increment);
      result.cell_volume.assign(n_cells, 0.);
      for (unsigned int c = 0; c < n_cells; ++c)
        if (owned[c])
          result.cell_volume[c] = geometry[c].volume;
    }
  } // namespace fem_internal
} // namespace pfem
