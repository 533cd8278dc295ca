// Simulator::setup(): the particles of every body, checked (Box 4 steps
// 1-2). Apart from simulator.cc so that the loop reads on one screen; it
// shares the loop's Impl.
#include "simulator_impl.h"

#include <pfem/bodies/overlap.h>
#include <pfem/core/version.h>
#include <pfem/materials/neo_hookean.h>

#include <deal.II/base/multithread_info.h>

#include <algorithm>
#include <sstream>

namespace pfem
{
  namespace
  {
    /// "pfem: 2D, 1 body, 729 particles": how the run's first line starts.
    std::string
      header_start(const int          dim,
                   const unsigned int n_bodies,
                   const unsigned int n_particles)
    {
      return "pfem: " + std::to_string(dim) + "D, " + std::to_string(n_bodies) +
             (n_bodies == 1 ? " body, " : " bodies, ") +
             std::to_string(n_particles) + " particles";
    }

    /// The run header's first line: what ran, and on what libraries (the
    /// test harness's numdiff leaves it out of the comparisons,
    /// tests/numdiff.in).
    std::string
      build_line()
    {
      std::string libraries = library_versions();
      while (!libraries.empty() && libraries.back() == '\n')
        libraries.pop_back();
      for (auto at = libraries.find('\n'); at != std::string::npos;
           at      = libraries.find('\n', at))
        libraries.replace(at, 1, ", ");
      return version_line() + ": " + libraries;
    }

    /// The start of the messages about a body nothing holds.
    std::string
      not_held(const std::string &body, const std::string &free_motion)
    {
      return "body '" + body + "' is not held: its constraints leave " +
             free_motion + " free";
    }

    /// "1 MPI rank", "2 MPI ranks".
    std::string
      rank_count(const MPI_Comm comm)
    {
      const unsigned int n = Utilities::MPI::n_mpi_processes(comm);
      return std::to_string(n) + " MPI rank" + (n == 1 ? "" : "s");
    }

    /// Threads = n (0: the cores of this node divided among its ranks).
    void
      set_threads(const MPI_Comm comm, const unsigned int n)
    {
      unsigned int threads = n;
      if (threads == 0)
        {
          MPI_Comm node;
          MPI_Comm_split_type(
            comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
          const unsigned int ranks_here = Utilities::MPI::n_mpi_processes(node);
          MPI_Comm_free(&node);
          threads = std::max(1u, MultithreadInfo::n_cores() / ranks_here);
        }
      MultithreadInfo::set_thread_limit(threads);
    }
    /// Particles of two bodies at one place, or of one body inside
    /// another's mesh: throws InputError (Body N/Geometry).
    template <int dim>
    void
      check_bodies_apart(
        const ParticleCloud<dim>                             &cloud,
        const std::vector<BodyDescription<dim>>              &bodies,
        const std::vector<std::array<unsigned int, dim + 1>> &cells)
    {
      // Particles of two bodies at the same place would be merged by the
      // Delaunay tessellation (one of them would vanish from the mesh).
      if (bodies.size() > 1)
        {
          std::vector<unsigned int> order(cloud.size());
          for (unsigned int p = 0; p < cloud.size(); ++p)
            order[p] = p;
          std::sort(order.begin(), order.end(), [&](unsigned a, unsigned b) {
            for (unsigned int d = 0; d < dim; ++d)
              if (cloud.position[a][d] != cloud.position[b][d])
                return cloud.position[a][d] < cloud.position[b][d];
            return a < b;
          });
          for (unsigned int k = 1; k < order.size(); ++k)
            {
              const unsigned int a = order[k - 1], b = order[k];
              if (cloud.body[a] != cloud.body[b] &&
                  cloud.position[a].distance(cloud.position[b]) <=
                    1e-9 * std::max(cloud.alpha_size[a], cloud.alpha_size[b]))
                {
                  std::ostringstream why;
                  why << "a particle of body " << cloud.body[a] + 1
                      << " and one of body " << cloud.body[b] + 1
                      << " coincide at (" << cloud.position[a] << ")"
                      << "; bodies that touch must be placed apart by about "
                         "the contact prior gap (Contact/Prior gap times the "
                         "finer spacing)";
                  throw InputError("Body " +
                                     std::to_string(
                                       std::max(cloud.body[a], cloud.body[b]) +
                                       1) +
                                     "/Geometry",
                                   why.str());
                }
            }
        }

      // Particles of one body inside another's mesh: the bodies overlap and
      // would pass through each other (contact sees only surfaces).
      if (bodies.size() > 1)
        {
          const Interpenetration<dim> overlap =
            find_interpenetration(cloud, cells);
          if (overlap.n_inside > 0)
            {
              std::ostringstream why;
              why << overlap.n_inside << " particle"
                  << (overlap.n_inside == 1 ? "" : "s") << " of body '"
                  << bodies[overlap.inside_body].name << "' lie inside body '"
                  << bodies[overlap.host_body].name << "' (the deepest at ("
                  << overlap.point << "), " << overlap.depth
                  << " m from that body's nearest surface particle): the "
                     "bodies overlap. Place them apart by about the contact "
                     "prior gap (Contact/Prior gap times the finer spacing)";
              throw InputError("Body " +
                                 std::to_string(overlap.inside_body + 1) +
                                 "/Geometry",
                               why.str());
            }
        }
    }

    /// Each condition's region selects a particle (and a surface load a
    /// free-surface facet); marks the prescribed particles. Throws
    /// InputError (Boundary condition N/Region).
    template <int dim>
    void
      check_condition_regions(
        ParticleCloud<dim>                        &cloud,
        const std::vector<BoundaryCondition<dim>> &conditions,
        const MeshTopology<dim>                   &topology)
    {
      for (unsigned int c = 0; c < conditions.size(); ++c)
        {
          const auto  &bc = conditions[c];
          unsigned int n  = 0;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (bc.selects(cloud, p))
              {
                ++n;
                if (bc.is_constraint())
                  cloud.set_flag(p, ParticleFlags::prescribed, true);
              }
          if (n == 0)
            throw InputError("Boundary condition " + std::to_string(c + 1) +
                               "/Region",
                             "the region selects no particle");
          // a surface load acts on the free-surface facets whose nodes are
          // all selected: a set without one would load nothing
          if (bc.type == ConditionType::traction ||
              bc.type == ConditionType::pressure)
            {
              const auto &faces = topology.boundary_faces;
              const bool  any =
                std::any_of(faces.begin(), faces.end(), [&](const auto &face) {
                  return std::all_of(face.begin(),
                                     face.end(),
                                     [&](const unsigned int p) {
                                       return bc.selects(cloud, p);
                                     });
                });
              if (!any)
                throw InputError(
                  "Boundary condition " + std::to_string(c + 1) + "/Region",
                  "the region selects " + std::to_string(n) + " particle" +
                    (n == 1 ? "" : "s") + " but no free-surface facet (a " +
                    (dim == 2 ? "segment" : "triangle") +
                    " of the body's surface all of whose nodes it selects), "
                    "so the " +
                    (bc.type == ConditionType::pressure ? "pressure" :
                                                          "traction") +
                    " would act on nothing. Select a whole side (e.g. "
                    "'boundary id(N)' or a box around it), or use 'point "
                    "load' for single particles");
            }
        }
    }
  } // namespace

  template <int dim>
  Simulator<dim>::Simulator(const MPI_Comm     comm,
                            ParameterHandler  &prm,
                            const InputLayout &layout,
                            const std::string &input_directory,
                            std::ostream      &out)
      : impl(std::make_unique<Impl>(comm, out, cloud))
  {
    Impl                &m = *impl;
    const Tensor<1, dim> gravity =
      parse_vector<dim>(prm.get("Gravity"), "Gravity");
    bool   plane_stress = false;
    double thickness    = 1.;
    if (dim == 2)
      {
        plane_stress = prm.get("Plane model") == "plane stress";
        thickness    = prm.get_double("Thickness");
        if (!(thickness > 0.))
          throw InputError("Thickness", "must be > 0 m");
      }
    set_threads(comm, prm.get_integer("Threads"));
    prm.enter_subsection("Time");
    m.stepper.parse_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Time integration");
    m.time_parameters.parse_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Newton");
    m.newton.parse_parameters(prm);
    prm.leave_subsection();
    MeshingSettings<dim>::table().parse(prm, "Meshing", m.meshing_settings);
    const bool remesh = m.meshing_settings.remesh;

    m.parse_output_and_checkpoint(prm);
    const std::vector<std::string> names =
      m.parse_bodies_and_conditions(prm, layout, input_directory, plane_stress);
    m.contact_parameters.parse_parameters(prm, layout.n_bodies);
    if (m.contact_parameters.enabled && !remesh && layout.n_bodies > 1)
      throw InputError("Contact/Enabled",
                       "contact is detected from the new mesh of every "
                       "step and needs Meshing/Remesh = true (or set "
                       "Enabled = false)");
    m.contact_parameters.thickness = thickness;
    m.contact.set_parameters(m.contact_parameters);
    m.model.n_bodies     = m.bodies.size();
    m.model.gravity      = gravity;
    m.model.quasi_static = m.time_parameters.quasi_static;
    m.model.remesh       = remesh;
    m.model.plane_stress = plane_stress;
    m.model.thickness    = thickness;

    m.create_modules(prm);
    m.checkpoint_layout.body_names   = names;
    m.checkpoint_layout.n_conditions = layout.n_conditions;
    m.checkpoint_layout.remesh       = remesh;
    m.checkpoint_layout.inputs       = run_fingerprint(prm, input_directory);
    m.input_copy                     = input_copy(prm, input_directory);
    {
      ParameterHandler unread;
      declare_all_parameters(unread, layout);
      m.checkpoint_layout.default_inputs =
        run_fingerprint(unread, input_directory);
    }
  }

  template <int dim>
  void
    Simulator<dim>::Impl::parse_output_and_checkpoint(ParameterHandler &prm)
  {
    // a program that runs the Simulator without naming its output
    name_output_after(prm, "solution");
    OutputSettings::table().parse(prm, "Output", output);
    stepper.set_output_schedule(output.interval, output.time_interval);
    if (output.directory.empty())
      throw InputError("Output/Directory", "the directory is empty");
    if (Utilities::trim(output.base_name).empty())
      throw InputError("Output/Base name",
                       "is empty: the output files would be hidden "
                       "(.pvd, _00000.vtu, .csv)");
    if (output.base_name.find('/') != std::string::npos)
      throw InputError("Output/Base name",
                       "'" + output.base_name +
                         "' holds a '/': set the folder in Output/Directory");

    CheckpointSettings::table().parse(prm, "Checkpoint", checkpoints);
  }

  template <int dim>
  std::vector<std::string>
    Simulator<dim>::Impl::parse_bodies_and_conditions(
      ParameterHandler  &prm,
      const InputLayout &layout,
      const std::string &input_directory,
      const bool         plane_stress)
  {
    std::vector<std::string> names;
    for (unsigned int b = 0; b < layout.n_bodies; ++b)
      {
        const std::string path = "Body " + std::to_string(b + 1);
        prm.enter_subsection(path);
        BodyDescription<dim> body;
        try
          {
            body.parse_parameters(prm, path, input_directory);
          }
        catch (...)
          {
            prm.leave_subsection();
            throw;
          }
        prm.leave_subsection();
        // the boundary conditions and the messages name bodies: one name
        // one body
        for (unsigned int a = 0; a < names.size(); ++a)
          if (names[a] == body.name)
            throw InputError(path + "/Name",
                             "'" + body.name + "' is also the name of Body " +
                               std::to_string(a + 1) +
                               ": every body needs a name of its own");
        names.push_back(body.name);
        body.material.plane_stress        = plane_stress;
        body.region_material.plane_stress = plane_stress;
        for (const auto *props : {&body.material, &body.region_material})
          if (plane_stress && props->model == NeoHookean<dim>::model_name &&
              (props == &body.material || body.has_material_region))
            throw InputError(
              "Plane model",
              "plane stress is the small-strain reduction (lambda* = E nu "
              "/ (1 - nu^2)); body '" +
                body.name +
                "' uses the Neo-Hookean law, whose plane stress needs the "
                "thickness stretch solved at every point. Use plane "
                "strain or 3D for it, or a small-strain law");
        // materials 2 b and 2 b + 1 (BodyDescription::material_index)
        materials.push_back(create_material<dim>(body.material));
        materials.push_back(create_material<dim>(body.region_material));
        bodies.push_back(body);
      }
    for (unsigned int c = 0; c < layout.n_conditions; ++c)
      {
        const std::string path = "Boundary condition " + std::to_string(c + 1);
        prm.enter_subsection(path);
        BoundaryCondition<dim> bc;
        try
          {
            bc.parse_parameters(prm, path, names, registry);
          }
        catch (...)
          {
            prm.leave_subsection();
            throw;
          }
        prm.leave_subsection();
        conditions.push_back(bc);
      }
    return names;
  }

  template <int dim>
  void
    Simulator<dim>::Impl::create_modules(ParameterHandler &prm)
  {
    // the step modules the input enables
    for (auto &[info, module] : create_step_modules<dim>())
      {
        module->parse_parameters(prm, model);
        if (module->enabled())
          modules.emplace_back(info, std::move(module));
      }
  }

  template <int dim>
  void
    Simulator<dim>::Impl::make_meshing()
  {
    bool track_damage = false;
    for (const auto &law : materials)
      track_damage = track_damage || law->has_damage();
    meshing = create_meshing_strategy<dim>(model.remesh,
                                           meshing_settings.mesher,
                                           meshing_settings.refinement,
                                           meshing_settings.transfer,
                                           track_damage,
                                           initial_cells,
                                           initial_topology);
  }

  template <int dim>
  void
    Simulator<dim>::Impl::start_at_zero()
  {
    MeshTopology<dim> topology = meshing->build(cloud);
    check_crack_band(topology);
    FESpace<dim> space(comm);
    space.reinit(cloud, topology);
    const auto        states = particles_to_integration_points(cloud, space);
    StepResult<dim>   initial;
    ContactStatistics statistics;
    auto              contact_elements = contact_parameters.enabled ?
                                           contact.detect(cloud, topology, statistics) :
                                           std::vector<ContactElement<dim>>();
    const auto        closure =
      settle_initial_closure(topology, contact_elements, statistics);
    if (!time_parameters.quasi_static)
      {
        StepContext<dim> c = context();
        c.step             = 0;
        c.topology         = &topology;
        c.space            = &space;
        c.parts.lend(contact_elements);
        c.parts.lend(statistics);
        StepInput<dim> input;
        input.cloud      = &cloud;
        input.topology   = &topology;
        input.space      = &space;
        input.old_states = &states;
        input.time       = 0.;
        for (auto &module : modules)
          module.second->add_contributions(c, input.contributions);
        initial = solver->initial_state(input);
        for (unsigned int p = 0; p < cloud.size(); ++p)
          cloud.acceleration[p] = topology.particle_in_mesh[p] ?
                                    initial.acceleration[p] :
                                    model.gravity;
      }
    StepContext<dim> c = context();
    c.step             = 0;
    c.topology         = &topology;
    c.space            = &space;
    c.result           = time_parameters.quasi_static ? nullptr : &initial;
    for (auto &module : modules)
      module.second->at_start(c);
    if (root)
      {
        print_header(topology, space);
        for (auto &module : modules)
          module.second->write_header(c, out);
        out << closure.at_rest;
        if (!closure.warning.empty())
          out << "warning: " << closure.warning << "\n";
        for (const auto &line : model_warnings())
          out << "warning: " << line << "\n";
      }
    if (output.write_vtu)
      vtu->write(0.,
                 cloud,
                 topology.cells,
                 topology.cell_body,
                 owners(space),
                 out_of_plane_stress());
    meshing->start(std::move(topology));
  }

  template <int dim>
  void
    Simulator<dim>::Impl::resume_from_checkpoint()
  {
    // Rank 0 picks the file, so that every rank reads the same one.
    std::string file;
    if (root)
      file = newest_checkpoint(output.directory);
    file = Utilities::MPI::broadcast(comm, file, 0);
    if (file.empty())
      throw std::runtime_error("--resume: there is no checkpoint-<step>.h5 "
                               "in '" +
                               output.directory + "' to resume from");
    RunState<dim> state;
    for (const auto &module : modules)
      state.modules.emplace_back(module.first.name, CheckpointGroup());
    read_checkpoint(file, checkpoint_layout, cloud, state);
    const std::string changed =
      fingerprint_difference(state.inputs,
                             checkpoint_layout.inputs,
                             checkpoint_layout.default_inputs);
    if (!changed.empty() && !checkpoints.resume_with_changed_input)
      throw std::runtime_error(
        "checkpoint " + file + " was written by another run: " + changed +
        ". At a resume only the end time, the time step, the solver, "
        "checkpoint and output schedules may change (doc/checkpoint.md); "
        "for a staged analysis set Checkpoint/Resume with changed input = "
        "true");
    if (state.time > stepper.end_time() * (1. + 1e-12))
      {
        std::ostringstream why;
        why << "is " << stepper.end_time()
            << " s, before the time of the checkpoint " << file
            << " (t = " << state.time << " s, step " << state.step
            << "): there is nothing to continue; set an End time beyond it";
        throw InputError("Time/End time", why.str());
      }
    for (unsigned int i = 0; i < modules.size(); ++i)
      try
        {
          modules[i].second->load(state.modules[i].second);
        }
      catch (const std::exception &e)
        {
          // the module's load names the module and the dataset
          throw std::runtime_error("checkpoint " + file +
                                   " is incompatible: " + e.what());
        }
    // the per-body contact data of the restored particles, and the rest
    // distances taken at t = 0
    setup_contact();
    contact.restore_rest_distances(state.contact_rest_distances);
    vtu->restore(state.vtu_counter, state.vtu_records);
    meshing->load(state);
    stepper.restore(state.step, state.time, state.dt, state.next_output_time);
    step_cuts          = state.step_cuts;
    newton_iterations  = state.total_newton_iterations;
    csv_continue_after = state.step;
    if (root)
      out << build_line() << "\n"
          << header_start(dim, bodies.size(), cloud.size()) << ", "
          << rank_count(comm) << ", resumed from " << file << " at step "
          << state.step << ", t = " << state.time << " s\n";
    if (root && !changed.empty())
      out << "  with a changed input (Checkpoint/Resume with changed input "
             "= true): "
          << changed << "\n";
  }

  template <int dim>
  void
    Simulator<dim>::Impl::setup_contact()
  {
    std::vector<double> moduli;
    for (const auto &body : bodies)
      moduli.push_back(body.material.bulk_modulus());
    contact.setup_bodies(cloud, moduli);
  }

  template <int dim>
  void
    Simulator<dim>::Impl::print_header(const MeshTopology<dim> &topology,
                                       const FESpace<dim>      &space) const
  {
    out << build_line() << "\n"
        << header_start(dim, bodies.size(), cloud.size()) << ", "
        << topology.cells.size() << " elements, " << space.n_dofs() << " DoFs, "
        << rank_count(comm) << "\n";
    if (dim == 2)
      out << "  " << (model.plane_stress ? "plane stress" : "plane strain")
          << ", a slab of thickness " << model.thickness
          << " m: the forces, energies, masses and volumes reported are the "
             "slab's\n";
    for (unsigned int b = 0; b < bodies.size(); ++b)
      out << "  body " << b + 1 << " '" << bodies[b].name
          << "': " << materials[2 * b]->name()
          << (bodies[b].has_material_region ?
                ", " + materials[2 * b + 1]->name() + " in " +
                  bodies[b].material_region.description() :
                std::string())
          // in 2D the slab's (area times Thickness): every number of the
          // report is the slab's
          << ", volume "
          << topology.volume(cloud, b) * (dim == 2 ? model.thickness : 1.)
          << " m^3\n";
  }

  template <int dim>
  void
    Simulator<dim>::setup()
  {
    Impl &m = *impl;
    cloud.clear();
    m.initial_cells.clear();
    for (unsigned int b = 0; b < m.bodies.size(); ++b)
      {
        InitialMesh<dim> mesh;
        try
          {
            mesh = m.bodies[b].make_initial_mesh();
          }
        catch (const std::exception &e)
          {
            throw InputError("Body " + std::to_string(b + 1) + "/" +
                               (m.bodies[b].source == "gmsh" ? "Mesh file" :
                                                               "Geometry"),
                             e.what());
          }
        if (mesh.cells.empty())
          throw InputError("Body " + std::to_string(b + 1) + "/Geometry",
                           "the body has no element");
        const auto cells =
          add_body_particles(cloud, b, m.bodies[b], mesh, m.registry);
        m.initial_cells.insert(m.initial_cells.end(),
                               cells.begin(),
                               cells.end());
      }
    // In a spatially coherent order, as the mesher orders a new
    // tessellation (the FE space keeps the element order).
    sort_cells_spatially<dim>(m.initial_cells, cloud);
    // Eq. (1) on the initial mesh (Box 4 step 2).
    m.initial_topology =
      m.meshing_settings.mesher.from_cells(cloud, m.initial_cells);
    compute_alpha_sizes(m.initial_topology, cloud);

    check_bodies_apart(cloud, m.bodies, m.initial_cells);
    check_condition_regions(cloud, m.conditions, m.initial_topology);
    m.setup_warnings = m.check_model_at_setup();

    // Quasi-static: a body that nothing holds makes the system singular
    // (Newton would fail and the step be cut to the minimum time step). A
    // body that may touch another is left alone: contact may hold it.
    const bool contact_may_hold =
      m.contact_parameters.enabled && m.bodies.size() > 1;
    // Then each step checks that contact holds it (Impl::free_motion).
    m.free_motion.clear();
    if (m.time_parameters.quasi_static && contact_may_hold)
      for (unsigned int b = 0; b < m.bodies.size(); ++b)
        m.free_motion.push_back(free_rigid_motion(cloud, m.conditions, b));
    if (m.time_parameters.quasi_static && !contact_may_hold)
      for (unsigned int b = 0; b < m.bodies.size(); ++b)
        {
          const std::string free = free_rigid_motion(cloud, m.conditions, b);
          if (!free.empty())
            throw InputError(
              "Time integration/Quasi-static",
              not_held(m.bodies[b].name, free) +
                ", and a quasi-static system with a free rigid-body "
                "motion is singular. Add a support (a fixed, displacement, "
                "velocity or rigid motion condition on enough of its "
                "particles) or run dynamic (Quasi-static = false)");
        }
  }

  template <int dim>
  void
    Simulator<dim>::Impl::check_bodies_held(
      const std::vector<ContactElement<dim>> &elements) const
  {
    std::vector<bool>                         touched(bodies.size(), false);
    const std::array<Tensor<1, dim>, dim + 1> at_rest{};
    for (const auto &e : elements)
      if (Contact<dim>::evaluate(e, at_rest, false).pressure > 0.)
        for (const unsigned int p : e.nodes)
          touched[cloud.body[p]] = true;
    for (unsigned int b = 0; b < free_motion.size(); ++b)
      if (!free_motion[b].empty() && !touched[b])
        {
          std::ostringstream why;
          why << "step " << stepper.step() + 1 << " from t = " << stepper.time()
              << " s: " << not_held(bodies[b].name, free_motion[b])
              << " and no contact holds it (it touches no other body at the "
                 "start of the step). A quasi-static system with a free "
                 "rigid-body motion is singular whatever the time step, so "
                 "the step is not cut: place the body on its support "
                 "(contact acts within the prior gap), add a support, or run "
                 "dynamic (Time integration/Quasi-static = false)";
          throw std::runtime_error(why.str());
        }
  }

#define PFEM_INSTANTIATE(d)                                                 \
  template Simulator<d>::Simulator(const MPI_Comm,                          \
                                   ParameterHandler &,                      \
                                   const InputLayout &,                     \
                                   const std::string &,                     \
                                   std::ostream &);                         \
  template void Simulator<d>::setup();                                      \
  template void Simulator<d>::Impl::start_at_zero();                        \
  template void Simulator<d>::Impl::make_meshing();                         \
  template void Simulator<d>::Impl::resume_from_checkpoint();               \
  template void Simulator<d>::Impl::setup_contact();                        \
  template void Simulator<d>::Impl::print_header(const MeshTopology<d> &,   \
                                                 const FESpace<d> &) const; \
  template void Simulator<d>::Impl::check_bodies_held(                      \
    const std::vector<ContactElement<d>> &) const;
  PFEM_INSTANTIATE(2)
  PFEM_INSTANTIATE(3)
#undef PFEM_INSTANTIATE
} // namespace pfem
