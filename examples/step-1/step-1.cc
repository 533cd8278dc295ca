// step-1: a cantilever beam with the particle finite element method.
//
// This program bends an elastic beam, clamped at one end and loaded at the
// other, by calling pfem's classes one by one instead of going through the
// Simulator. It is the PFEM step loop of the paper (Box 4) written out in
// about a hundred lines, so that each piece can be seen doing its job:
//
//   particles --(alpha shape)--> mesh --(FE)--> equilibrium --> particles
//
// The result is compared with Euler-Bernoulli beam theory; the program
// returns 1 when the PFEM tip deflection misses it by more than the stated
// tolerance, so that `ctest` can run it as a test. The introduction and the
// discussion of the printed results are in doc/intro.md and doc/results.md.

// @sect3{Include files}
//
// One header per room of the library. Each room owns one step of the loop:
// geometry makes the first particles, meshing turns particles into
// elements, fem solves on them, transfer moves stresses between particles
// and integration points.
#include <pfem/bodies/body.h>
#include <pfem/core/particle_cloud.h>
#include <pfem/fem/mechanics.h>
#include <pfem/geometry/initial_mesh.h>
#include <pfem/materials/material.h>
#include <pfem/meshing/alpha_shape_mesher.h>
#include <pfem/system/fe_space.h>
#include <pfem/transfer/transfer.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

namespace step1
{
  using namespace dealii;
  using namespace pfem;

  // @sect3{The problem}
  //
  // A beam of length L and height H (plane strain, 1 m thick) carries a
  // total downward force P at its free end x = L. With Poisson's ratio zero
  // plane strain and plane stress coincide, and Euler-Bernoulli theory gives
  // the tip deflection P L^3 / (3 E I), I = H^3 / 12. Timoshenko's shear
  // term P L / (kappa G A) (kappa = 5/6) adds 0.6 % for this slenderness.
  //
  // The spacing of the particles sets the resolution: six particle layers
  // through the height, 427 particles. The load is ramped over five
  // quasi-static load steps.
  constexpr double       length    = 1.0;        // L, m
  constexpr double       height    = 0.1;        // H, m
  constexpr double       spacing   = height / 6; // particle distance h, m
  constexpr double       tip_force = 1000.;      // P, N
  constexpr double       youngs    = 1e9;        // E, Pa
  constexpr unsigned int n_steps   = 5;
  constexpr double       end_time  = 1.; // the load ramps from 0 to P, s

  // Boundary ids of generators::rectangle: 1 is the side x = x0, 2 the side
  // x = x1 (see geometry/initial_mesh.h).
  constexpr int clamped_side = 1;
  constexpr int loaded_side  = 2;

  // The acceptance test of this program: PFEM and FEM each within this
  // fraction of the Euler-Bernoulli deflection. It has to cover two errors of
  // opposite sign: linear triangles on six layers are too stiff in bending
  // (plain FEM on the same mesh misses by -8 %), and the smoothing of the
  // stresses by the particle transfer of Box 1 makes PFEM more flexible than
  // FEM (+12 % here); see doc/results.md.
  constexpr double tolerance = 0.10;

  double
    euler_bernoulli(const double force)
  {
    const double I = height * height * height / 12.;
    return force * length * length * length / (3. * youngs * I);
  }

  // @sect3{Particles from an initial mesh}
  //
  // In PFEM the particles are the state (§2.2): positions, kinematics,
  // stresses and labels live on them, and everything else is rebuilt every
  // step. The first particles are the vertices of an initial simplex mesh,
  // here the structured triangulation of a rectangle. We copy them into a
  // ParticleCloud by hand (the Simulator does the same in
  // add_body_particles()): every particle belongs to body 0 and material 0,
  // and starts with the spacing as a provisional alpha size.
  //
  // The loads and supports find their particles through the boundary ids of
  // the initial mesh. A particle remembers the ids it lay on as bits of its
  // boundary_mask; we use bit 0 for the clamped side and bit 1 for the
  // loaded side. The initial cells are returned: they are the first mesh.
  std::vector<std::array<unsigned int, 3>>
    make_particles(ParticleCloud<2> &cloud)
  {
    const InitialMesh<2> mesh = generators::rectangle(Point<2>(0., 0.),
                                                      Point<2>(length, height),
                                                      spacing);
    for (const Point<2> &x : mesh.vertices)
      cloud.add_particle(x, /*body=*/0, /*material=*/0, spacing);
    for (const unsigned int v : mesh.vertices_with_tag(clamped_side))
      cloud.boundary_mask[v] |= 1u << 0;
    for (const unsigned int v : mesh.vertices_with_tag(loaded_side))
      cloud.boundary_mask[v] |= 1u << 1;
    return mesh.cells;
  }

  // @sect3{Supports and loads}
  //
  // A BoundaryCondition is a set of particles and what acts on it. These two
  // are what the input file's "Boundary condition N" subsections make: a
  // clamp (both components fixed) on the particles with bit 0, and a dead
  // point load, shared equally by the particles with bit 1 and ramped
  // linearly from zero at t = 0 to P at t = end_time.
  std::vector<BoundaryCondition<2>>
    make_conditions()
  {
    BoundaryCondition<2> clamp;
    clamp.name           = "clamp";
    clamp.type           = ConditionType::fixed;
    clamp.body           = 0;
    clamp.by_boundary_id = true;
    clamp.boundary_id    = clamped_side;
    clamp.tag_bit        = 0;
    clamp.components     = {{true, true}};

    BoundaryCondition<2> load;
    load.name           = "tip load";
    load.type           = ConditionType::point_load;
    load.body           = 0;
    load.by_boundary_id = true;
    load.boundary_id    = loaded_side;
    load.tag_bit        = 1;
    load.value          = Tensor<1, 2>({0., -tip_force});
    load.ramp_time      = end_time;
    return {clamp, load};
  }

  // The tip deflection we report: the mean vertical displacement of the
  // particles of the loaded end.
  double
    tip_deflection(const ParticleCloud<2> &cloud)
  {
    double       sum = 0.;
    unsigned int n   = 0;
    for (unsigned int p = 0; p < cloud.size(); ++p)
      if (cloud.boundary_mask[p] & (1u << 1))
        {
          sum += cloud.displacement[p][1];
          ++n;
        }
    return -sum / n;
  }

  // @sect3{The step loop}
  //
  // This function runs the whole analysis and returns the final tip
  // deflection. With `remesh` it is PFEM; without, it is a plain
  // updated-Lagrangian FEM on the initial mesh, the reference PFEM is
  // compared with in the paper's Fig. 2.
  double
    run(const bool remesh)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;

    ParticleCloud<2> cloud;
    const auto       initial_cells = make_particles(cloud);

    // The material: the "linear elastic" law of the library, an incremental
    // St. Venant-Kirchhoff law that stays objective under large rotations.
    // The solver keeps references to the materials and the conditions, so
    // they live as long as it does.
    MaterialProperties properties;
    properties.model          = "linear elastic";
    properties.youngs_modulus = youngs;
    properties.poisson_ratio  = 0.;
    properties.density        = 1000.;
    std::vector<std::unique_ptr<Material<2>>> materials;
    materials.push_back(create_material<2>(properties));
    const std::vector<BoundaryCondition<2>> conditions = make_conditions();

    // Quasi-static: every step is an equilibrium under the load of its end
    // time, without inertia. Newton's defaults (tolerance 1e-8, direct
    // solver) are those of the input file.
    TimeIntegrationParameters time_integration;
    time_integration.quasi_static = true;
    const NewtonParameters   newton;
    const MechanicsSolver<2> solver(
      comm, materials, conditions, time_integration, newton, Tensor<1, 2>());

    // The mesher with its default parameters: alpha of Eq. (2), Box 2
    // boundary refinement, sliver removal.
    const AlphaShapeMesher<2> mesher;

    // @sect4{Alpha sizes from the initial mesh (Eq. 1)}
    //
    // Each particle needs the length scale h_j of the elements around it:
    // the mean distance to its neighbours in the initial mesh (Box 4 step
    // 2). from_cells() builds a MeshTopology of given cells without any
    // Delaunay; it also marks the free-surface particles and their normals,
    // which the Box 2 refinement of the first remesh reads.
    compute_alpha_sizes(mesher.from_cells(cloud, initial_cells), cloud);

    // Plain FEM carries its integration-point states from step to step; PFEM
    // cannot (its elements are new every step) and carries them on the
    // particles instead.
    std::vector<MaterialPointState<2>> fem_states;

    const double dt   = end_time / n_steps;
    double       time = 0.;
    std::printf("%s\n",
                remesh ? "PFEM (new alpha-shape mesh every step)" :
                         "FEM (the initial mesh throughout)");
    std::printf("  step  load P [N]  elements  Newton  tip deflection [m]"
                "  Euler-Bernoulli [m]\n");
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        // @sect4{1. A mesh from the particles}
        //
        // build() is the PFEM mesher (§2.3): a CGAL Delaunay triangulation
        // of all particles, the alpha test of Eq. (2) that removes elements
        // larger than the local particle spacing, the Box 2 refinement of
        // the boundary and the removal of slivers. What is left are the
        // body elements of the step, in particle indices.
        const MeshTopology<2> topology =
          remesh ? mesher.build(cloud) :
                   mesher.from_cells(cloud, initial_cells);

        // @sect4{2. A finite element space on it}
        //
        // FESpace turns the elements into a deal.II simplex triangulation
        // with linear vector-valued elements (FE_SimplexP(1)^2) and a
        // one-point Gauss rule, and keeps the maps between particles,
        // vertices and DoFs. It lives for this step only.
        FESpace<2> space(comm);
        space.reinit(cloud, topology);

        // @sect4{3. Particles to integration points (Box 1, step 1)}
        //
        // The stresses and deformation gradients of the particles are
        // interpolated to the integration point of each element: with P1
        // elements and one point, the mean of its three particles.
        const std::vector<MaterialPointState<2>> states =
          (!remesh && !fem_states.empty()) ?
            fem_states :
            particles_to_integration_points(cloud, space);

        // @sect4{4. Equilibrium at t + dt (Box 4 step 5)}
        //
        // solve_step() assembles the residual of the weak form (Eq. 6) on
        // the configuration at t and solves for the displacement increment
        // of the step with Newton-Raphson on the consistent tangent. What
        // it reads is one StepInput: the mesh, the states at t, the time
        // (and the terms other rooms add, such as contact: none here). The
        // cloud is not modified; everything comes back in a StepResult.
        StepInput<2> input;
        input.cloud                = &cloud;
        input.topology             = &topology;
        input.space                = &space;
        input.old_states           = &states;
        input.time                 = time;
        input.dt                   = dt;
        const StepResult<2> result = solver.solve_step(input);
        if (!result.converged)
          {
            std::cerr << "step " << step << " failed: " << result.failure
                      << "\n";
            return std::nan("");
          }
        if (!remesh)
          fem_states = result.new_states;

        // @sect4{5. Integration points to particles (Box 1, steps 4-5)}
        //
        // Only the increment of the step goes back: each particle adds the
        // volume-weighted mean of the stress increments of the elements
        // around it to the stress it already had. Transferring increments
        // rather than the stresses themselves keeps the smoothing of the
        // transfer small.
        integration_points_to_particles(result, space, cloud);

        // @sect4{6. Move the particles (Box 4 step 6)}
        //
        // x^{t+dt} = x^t + Delta u. The moved particles are the only thing
        // the next step starts from; the mesh, the DoFs and the
        // integration-point data are dropped here.
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (topology.particle_in_mesh[p])
            {
              cloud.position[p] += result.delta_u[p];
              cloud.displacement[p] += result.delta_u[p];
              cloud.velocity[p]     = result.velocity[p];
              cloud.acceleration[p] = result.acceleration[p];
            }
        time += dt;

        const double load = tip_force * time / end_time;
        std::printf("  %4u  %10.1f  %8zu  %6u  %18.6e  %19.6e\n",
                    step,
                    load,
                    topology.cells.size(),
                    result.newton_iterations,
                    tip_deflection(cloud),
                    euler_bernoulli(load));
      }
    return tip_deflection(cloud);
  }
} // namespace step1

// @sect3{The main function}
//
// MPI has to be initialised for the Trilinos solvers even on one process.
// We run PFEM and, for comparison, FEM on the same particles, print both
// next to beam theory, and check both against it.
int
  main(int argc, char **argv)
{
  using namespace step1;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double pfem = run(/*remesh=*/true);
  std::printf("\n");
  const double fem = run(/*remesh=*/false);

  const double eb         = euler_bernoulli(tip_force);
  const double kappa_G_A  = 5. / 6. * youngs / 2. * height;
  const double timoshenko = eb + tip_force * length / kappa_G_A;
  const double pfem_error = pfem / eb - 1.;
  const double fem_error  = fem / eb - 1.;
  std::printf("\ntip deflection under P = %.0f N:\n", tip_force);
  std::printf("  Euler-Bernoulli  %.6e m\n", eb);
  std::printf("  Timoshenko       %.6e m\n", timoshenko);
  std::printf("  FEM              %.6e m  (%+.2f %% of Euler-Bernoulli)\n",
              fem,
              100. * fem_error);
  std::printf("  PFEM             %.6e m  (%+.2f %% of Euler-Bernoulli, "
              "%+.2f %% of FEM)\n",
              pfem,
              100. * pfem_error,
              100. * (pfem / fem - 1.));

  const bool pass =
    std::abs(pfem_error) <= tolerance && std::abs(fem_error) <= tolerance;
  std::printf("check: |PFEM / Euler-Bernoulli - 1| = %.4f, "
              "|FEM / Euler-Bernoulli - 1| = %.4f, tolerance %.2f: %s\n",
              std::abs(pfem_error),
              std::abs(fem_error),
              tolerance,
              pass ? "PASSED" : "FAILED");
  return pass ? 0 : 1;
}
