// The input of a run: the entries the loop and the rooms it drives read
// (the step modules declare their own).
#include <pfem/bodies/body.h>
#include <pfem/contact/contact.h>
#include <pfem/core/step_module.h>
#include <pfem/fem/mechanics.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/simulator/simulator.h>
#include <pfem/simulator/time_stepper.h>
#include <pfem/transfer/transfer.h>

#include "run_settings.h"

#include <sstream>

namespace pfem
{
  // ---------------------------------------------------------------------
  // Parameters
  // ---------------------------------------------------------------------
  namespace
  {
    void
      declare_layout(ParameterHandler &prm, const InputLayout &layout)
    {
      prm.declare_entry("Dimension",
                        std::to_string(layout.dimension),
                        Patterns::Integer(2, 3),
                        "Space dimension: 2 (plane strain or plane stress, "
                        "see Plane model and Thickness) or 3.");
      prm.declare_entry("Number of bodies",
                        std::to_string(layout.n_bodies),
                        Patterns::Integer(1, 64),
                        "How many 'Body N' subsections follow.");
      prm.declare_entry("Number of boundary conditions",
                        std::to_string(layout.n_conditions),
                        Patterns::Integer(0, 64),
                        "How many 'Boundary condition N' subsections "
                        "follow.");
    }
    /// Gravity, the plane model and thickness (2D), the threads.
    void
      declare_model_entries(ParameterHandler &prm, const InputLayout &layout)
    {
      prm.declare_entry("Gravity",
                        layout.dimension == 2 ? "0, 0" : "0, 0, 0",
                        Patterns::Anything(),
                        "Gravitational acceleration vector, m/s^2 (e.g. "
                        "'0, -9.81').");
      if (layout.dimension == 2)
        {
          prm.declare_entry(
            "Plane model",
            "plane strain",
            Patterns::Selection("plane strain|plane stress"),
            "2D only. plane strain: eps_zz = 0 (a long body: a tunnel "
            "section, a cut in a thick rock block), the output's stress zz "
            "is the sigma_zz that holds it; plane stress: sigma_zz = 0 (a "
            "thin plate loaded in its plane). Plane stress takes the "
            "in-plane law with lambda* = E nu / (1 - nu^2), exact for the "
            "small-strain laws (linear elastic, Simo-Ju and "
            "Drucker-Prager damage); the Neo-Hookean law is refused with "
            "it.");
          prm.declare_entry(
            "Thickness",
            "1",
            Patterns::Double(0.),
            "2D only: the thickness of the slab the 2D model stands for, "
            "m. Masses, body forces, surface loads (traction, pressure) and "
            "contact forces act on the whole thickness, so reactions, "
            "contact forces, torques and energies are those of the slab "
            "(per metre of thickness with the default 1); a point load is "
            "the force on the whole thickness. Displacements and stresses "
            "do not depend on it except through point loads.");
        }
      prm.declare_entry(
        "Threads",
        "0",
        Patterns::Integer(0),
        "Threads per MPI rank for the assembly (deal.II's task pool). 0: "
        "the cores of the machine divided among the ranks that run on it "
        "(1 per rank when there are as many ranks as cores); the "
        "environment variable DEAL_II_NUM_THREADS caps either. The results "
        "do not depend on it: the element contributions are summed in cell "
        "order whatever the threads.");
    }

    /// Subsections "<name> 1" to "<name> n", each with the entries of
    /// Part<dim> (a body, a boundary condition).
    template <template <int> class Part>
    void
      declare_numbered(ParameterHandler  &prm,
                       const std::string &name,
                       const unsigned int n,
                       const InputLayout &layout)
    {
      for (unsigned int k = 0; k < n; ++k)
        {
          prm.enter_subsection(name + " " + std::to_string(k + 1));
          if (layout.dimension == 2)
            Part<2>::declare_parameters(prm);
          else
            Part<3>::declare_parameters(prm);
          prm.leave_subsection();
        }
    }
  } // namespace

  template <int dim>
  const ParameterTable<MeshingSettings<dim>> &
    MeshingSettings<dim>::table()
  {
    // the loop's entries, then the transfer's, the mesher's and the
    // refinement's: one subsection, one table
    static const auto rows =
      ParameterTable<MeshingSettings<dim>>()
        .add("Remesh",
             "true",
             Patterns::Bool(),
             "true: PFEM, a new Delaunay / alpha-shape mesh of "
             "the particles every step. false: plain updated-"
             "Lagrangian FEM on the initial connectivity (no "
             "remeshing, no particle refinement).",
             &MeshingSettings<dim>::remesh)
        .add(
          "Reuse FE space",
          "true",
          Patterns::Bool(),
          "When a step's mesh has the same body elements as the last one (the "
          "same particles in the same order: Reuse Delaunay kept every body's "
          "tessellation and the alpha test, Box 2 and the sliver test kept the "
          "same elements, or Remesh = false), keep the last step's deal.II "
          "triangulation, DoF numbering and particle maps and move their "
          "vertices, instead of building them anew (most of the mesh time in "
          "3D). The result is the same either way: the kept space is what the "
          "rebuild would give. CSV column fe_space_reused.",
          &MeshingSettings<dim>::reuse_space)
        .add(TransferParameters::table(), &MeshingSettings<dim>::transfer)
        .add(AlphaShapeMesher<dim>::table(), &MeshingSettings<dim>::mesher)
        .add(ParticleRefinement<dim>::table(),
             &MeshingSettings<dim>::refinement);
    return rows;
  }

  template struct MeshingSettings<2>;
  template struct MeshingSettings<3>;

  void
    name_output_after(ParameterHandler &prm, const std::string &input_name)
  {
    prm.enter_subsection("Output");
    for (const char *entry : {"Directory", "Base name"})
      {
        std::string       value = prm.get(entry);
        const std::string key   = input_placeholder;
        for (std::size_t at = value.find(key); at != std::string::npos;
             at             = value.find(key, at + input_name.size()))
          value.replace(at, key.size(), input_name);
        prm.set(entry, value);
      }
    prm.leave_subsection();
  }

  const ParameterTable<OutputSettings> &
    OutputSettings::table()
  {
    static const auto rows =
      ParameterTable<OutputSettings>()
        .add("Directory",
             "results/<input>",
             Patterns::Anything(),
             "Where the VTU/PVD files, the CSV time series, the "
             "log, the input copy and the checkpoints go "
             "(created if needed), relative to the working "
             "directory. <input> stands for the input file's "
             "name without its directory and .prm: 'pfem "
             "prm/cantilever_2d.prm' writes into "
             "results/cantilever_2d/. Every example keeps this "
             "default; a study sets its own, e.g. --set "
             "\"Output/Directory=results/<input>-E2e9\".",
             &OutputSettings::directory)
        .add("Base name",
             "<input>",
             Patterns::Anything(),
             "Prefix of the output files: <base>.pvd, "
             "<base>_NNNNN.vtu, <base>.csv; <input> as in "
             "Directory.",
             &OutputSettings::base_name)
        .add("Write VTU",
             "true",
             Patterns::Bool(),
             "Write the mesh and particle fields for ParaView.",
             &OutputSettings::write_vtu)
        .add("VTU format",
             "binary",
             Patterns::Selection("binary|ascii"),
             "How the VTU/PVTU data arrays are stored. binary: "
             "zlib-compressed and base64-encoded inside the XML "
             "(VTK's vtkZLibDataCompressor, what ParaView and "
             "VTK's readers read), about a third of the ascii "
             "size and faster to write and to open; ascii: text, "
             "a tuple a line, to read or diff by eye "
             "(doc/usage.md, \"Output\").",
             &OutputSettings::vtu_format)
        .add("Interval",
             "1",
             Patterns::Integer(1),
             "Write VTU every this many steps (and at the end).",
             &OutputSettings::interval)
        .add("Time interval",
             "0",
             Patterns::Double(0.),
             "If > 0: write VTU every this much simulated time "
             "instead, s.",
             &OutputSettings::time_interval)
        .add("Print timings",
             "true",
             Patterns::Bool(),
             "Print the phase times and the ETA on the progress "
             "line (turn off for reproducible output).",
             &OutputSettings::print_timings)
        .add("Progress",
             "true",
             Patterns::Bool(),
             "Print one progress line per step.",
             &OutputSettings::progress);
    return rows;
  }

  const ParameterTable<CheckpointSettings> &
    CheckpointSettings::table()
  {
    static const auto rows =
      ParameterTable<CheckpointSettings>()
        .add("Interval",
             "0",
             Patterns::Integer(0),
             "Write a checkpoint (the whole run state, HDF5) "
             "to <Output/Directory>/checkpoint-<step>.h5 every "
             "this many steps, and at the end of the run; 0: "
             "off. The two newest checkpoints are kept. "
             "'pfem input.prm --resume' continues from the "
             "newest. SIGTERM / SIGINT / SIGUSR1 / SIGUSR2 "
             "always write one and stop (exit status 3, see "
             "Stop at a signal); under MPI launch with "
             "scripts/pfem-mpirun and signal it, or send "
             "SIGUSR1 to mpirun (doc/checkpoint.md).",
             &CheckpointSettings::interval)
        .add("Wall time interval",
             "0",
             Patterns::Double(0.),
             "Also write a checkpoint when this much wall-clock "
             "time has passed since the last one (or the start), "
             "minutes; 0: off.",
             [](ParameterHandler &prm, CheckpointSettings &c) {
               c.wall_time = 60. * prm.get_double("Wall time interval");
             })
        .add(
          "Stop at a signal",
          "at once",
          Patterns::Selection("at once|after the step"),
          "What a stop signal (SIGTERM, SIGINT, SIGUSR1, SIGUSR2) does "
          "during a step. at once: the step in progress is abandoned at the "
          "next Newton iteration (or after its remesh) and the checkpoint is "
          "that of the last accepted step, written at once; the resumed run "
          "takes the abandoned step again. The state a step starts from is "
          "kept in memory for that (a copy of the particles). after the "
          "step: the step is finished first (a 3D step can take minutes, "
          "longer than a batch scheduler waits before SIGKILL).",
          &CheckpointSettings::stop_at_once,
          "at once")
        .add("Resume with changed input",
             "false",
             Patterns::Bool(),
             "false: --resume refuses a checkpoint written by "
             "a run whose input differs in an entry other than "
             "the end time, the time step, the solver, "
             "checkpoint and output schedules (doc/checkpoint.md)"
             ", naming the first such entry. true: a staged "
             "analysis, resumed on purpose with other loads, "
             "friction or materials; the run's header names "
             "the first difference. The bodies, their particles "
             "and the step modules must still match.",
             &CheckpointSettings::resume_with_changed_input);
    return rows;
  }

  InputLayout
    read_input_layout(const std::string &filename)
  {
    return read_input_layout(InputFile(filename));
  }

  InputLayout
    read_input_layout(const InputFile &input)
  {
    ParameterHandler prm;
    declare_layout(prm, InputLayout());
    // Skip everything else: this pass only reads the three counts.
    std::istringstream text(input.text());
    prm.parse_input(text, input.name(), "", /*skip_undefined=*/true);
    InputLayout layout;
    layout.dimension    = prm.get_integer("Dimension");
    layout.n_bodies     = prm.get_integer("Number of bodies");
    layout.n_conditions = prm.get_integer("Number of boundary conditions");
    return layout;
  }

  void
    declare_all_parameters(ParameterHandler &prm, const InputLayout &layout)
  {
    declare_layout(prm, layout);
    declare_model_entries(prm, layout);
    prm.enter_subsection("Time");
    TimeStepper::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Time integration");
    TimeIntegrationParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Newton");
    NewtonParameters::declare_parameters(prm);
    prm.leave_subsection();
    if (layout.dimension == 2)
      MeshingSettings<2>::table().declare(prm, "Meshing");
    else
      MeshingSettings<3>::table().declare(prm, "Meshing");
    OutputSettings::table().declare(prm, "Output");
    CheckpointSettings::table().declare(prm, "Checkpoint");
    ContactParameters::declare_parameters(prm);
    // each step module declares its own entries
    for (const auto &module : registered_step_modules())
      module.declare_parameters(prm, layout);
    declare_numbered<BodyDescription>(prm, "Body", layout.n_bodies, layout);
    declare_numbered<BoundaryCondition>(prm,
                                        "Boundary condition",
                                        layout.n_conditions,
                                        layout);
  }

} // namespace pfem
