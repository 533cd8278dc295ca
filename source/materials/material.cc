// Parameters of a material, the small-strain elasticity tensor, and the one
// place where the constitutive laws are registered by name.
#include <pfem/core/parameter_table.h>
#include <pfem/materials/damage.h>
#include <pfem/materials/linear_elastic.h>
#include <pfem/materials/material.h>
#include <pfem/materials/neo_hookean.h>

#include <deal.II/base/patterns.h>

#include "materials_internal.h"

#include <algorithm>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pfem
{
  namespace
  {
    template <int dim>
    using MaterialFactory =
      std::function<std::unique_ptr<Material<dim>>(const MaterialProperties &)>;

    /// The registry: a new law is added here and nowhere else. The order is
    /// the order of material_model_names(); the first one is the default.
    /// The factory of one law: the law of the given properties.
    template <int dim, class Law>
    std::unique_ptr<Material<dim>>
      make_law(const MaterialProperties &properties)
    {
      return std::make_unique<Law>(properties);
    }

    /// A registry entry: the law's model name and its factory.
    template <int dim, class Law>
    std::pair<std::string, MaterialFactory<dim>>
      law()
    {
      return {Law::model_name, &make_law<dim, Law>};
    }

    template <int dim>
    const std::vector<std::pair<std::string, MaterialFactory<dim>>> &
      material_registry()
    {
      static const std::vector<std::pair<std::string, MaterialFactory<dim>>>
        registry = {law<dim, LinearElastic<dim>>(),
                    law<dim, NeoHookean<dim>>(),
                    law<dim, SimoJuDamage<dim>>(),
                    law<dim, DruckerPragerDamage<dim>>()};
      return registry;
    }

    std::string
      joined_model_names(const std::string &separator)
    {
      std::string result;
      for (const auto &name : material_model_names())
        result += (result.empty() ? "" : separator) + name;
      return result;
    }

    /// The entries of a "Material" subsection. Defaults are the rock of the
    /// paper's Table 2 (undamped), so that a body without a Material
    /// subsection is physical. The numeric entries take any double:
    /// MaterialProperties::parse_parameters() checks the physical ranges
    /// and names the entry, which is clearer than a pattern mismatch.
    const auto &
      material_entries()
    {
      static const ParameterEntry<MaterialProperties> entries[] = {
        {"Model",
         material_model_names().front(),
         Patterns::Selection(joined_model_names("|")).clone(),
         "Constitutive law of the body. 'linear elastic': incremental St. "
         "Venant-Kirchhoff relative to the configuration at t (objective "
         "linear elasticity); 'Neo-Hookean': compressible hyperelasticity of "
         "the total deformation gradient; 'Simo-Ju damage': isotropic damage "
         "sigma = (1 - d) C : E (Eq. 5) driven by the strain-energy norm, "
         "exponential softening regularised by Fracture energy and the element "
         "size (crack band); 'Drucker-Prager damage': the same with a "
         "Drucker-Prager damage surface (Cohesion, Friction angle) and linear "
         "softening (§5.1). 2D is plane strain.",
         nullptr},
        {"Young's modulus",
         "20.5e9",
         Patterns::Double().clone(),
         "Young's modulus E, Pa. Must be > 0.",
         &MaterialProperties::youngs_modulus},
        {"Poisson's ratio",
         "0.15",
         Patterns::Double().clone(),
         "Poisson's ratio nu, dimensionless. Must lie in (-1, 0.49995]: closer "
         "to 0.5 the displacement elements lock and the law is singular to "
         "round-off.",
         &MaterialProperties::poisson_ratio},
        {"Density",
         "2500",
         Patterns::Double().clone(),
         "Mass density in the initial configuration rho_0, kg/m^3 (Eq. 3). "
         "Must be > 0.",
         &MaterialProperties::density},
        {"Rayleigh a1",
         "0",
         Patterns::Double().clone(),
         "Mass-proportional Rayleigh damping coefficient a1, 1/s (damping "
         "force a1 M v). Must be >= 0.",
         &MaterialProperties::rayleigh_a1},
        {"Rayleigh a2",
         "0",
         Patterns::Double().clone(),
         "Stiffness-proportional Rayleigh damping coefficient a2, s (damping "
         "stress a2 C : sym grad v). Must be >= 0; §5.1 of the paper uses "
         "0.01-0.05.",
         &MaterialProperties::rayleigh_a2},
        {"Tensile strength",
         "2.8e6",
         Patterns::Double().clone(),
         "Simo-Ju damage: uniaxial tensile strength f_t, Pa; damage starts at "
         "the equivalent strain f_t / E. Must be > 0.",
         &MaterialProperties::tensile_strength},
        {"Fracture energy",
         "100",
         Patterns::Double().clone(),
         "Damage laws: fracture energy G_f, J/m^2, dissipated per unit crack "
         "area (crack band: an element of size l dissipates G_f / l per unit "
         "volume in uniaxial tension). Elements must be smaller than 2 E G_f / "
         "f_t^2. Must be > 0.",
         &MaterialProperties::fracture_energy},
        {"Softening length",
         "0",
         Patterns::Double().clone(),
         "Damage laws: the length L, m, over which the softening spreads "
         "G_f: an element of size l dissipates G_f / max(l, L) per unit "
         "volume. 0: the crack band (G_f / l): one element wide crack "
         "dissipates G_f per unit area on any mesh, but rock crushed under "
         "a tool (every element of a volume broken) dissipates G_f / l per "
         "unit volume, so the cutting force grows as the mesh is refined "
         "(doc/validation.md 9.6). L > 0: a material length (a fragment "
         "size): on elements finer than L a crushed volume dissipates G_f / "
         "L per unit volume whatever the mesh, and a crack one element wide "
         "G_f l / L per unit area (less than G_f). Must be >= 0 and below "
         "2 E G_f / f_t^2.",
         &MaterialProperties::softening_length},
        {"Equivalent strain",
         "tension only",
         Patterns::Selection("tension only|energy norm").clone(),
         "Simo-Ju damage: 'energy norm': eps_eq = sqrt(E : C : E / E_young); "
         "'tension only': only the tensile principal effective stresses count, "
         "eps_eq = sqrt(sum <S_i> E_i / E_young), so compression does not "
         "damage (the paper's use). Both equal the axial strain in uniaxial "
         "stress (in 2D plane strain eps_xx / sqrt(1 - nu^2)).",
         nullptr},
        {"Cohesion",
         "2e6",
         Patterns::Double().clone(),
         "Drucker-Prager damage: cohesion c, Pa (the cone matches Mohr-Coulomb "
         "in compression: f_c = 2 c cos phi / (1 - sin phi)). Must be > 0.",
         &MaterialProperties::cohesion},
        {"Friction angle",
         "30",
         Patterns::Double().clone(),
         "Drucker-Prager damage: friction angle phi, degrees, in [0, 90).",
         &MaterialProperties::friction_angle},
        {"Damage tangent",
         "consistent",
         Patterns::Selection("consistent|secant").clone(),
         "Damage laws: 'consistent': the exact dP/df (quadratic Newton "
         "convergence, non-symmetric for 'tension only' and Drucker-Prager, "
         "indefinite in softening: use the direct solver); 'secant': (1 - d) C "
         "only (symmetric positive definite, linear convergence while damage "
         "grows). With 'consistent', a step whose Newton fails is solved "
         "again at the same time step with 'secant' before the time step is "
         "cut (once per step; the run's log says so).",
         nullptr},
        {"Residual stiffness",
         "1e-6",
         Patterns::Double().clone(),
         "Damage laws: the stress is (1 - min(d, 1 - this)) C : E, so that a "
         "fully damaged element keeps this fraction of its stiffness: without "
         "it, a particle whose elements are all broken has no stiffness and a "
         "quasi-static step is singular. d itself (output, release) is not "
         "capped. In [0, 0.1).",
         &MaterialProperties::residual_stiffness},
        {"Crushed stiffness",
         "none",
         Patterns::Selection("none|bulk").clone(),
         "Damage laws: what a damaged element keeps of the sound rock. none: "
         "the stress is (1 - d) times the sound one, so a broken element "
         "keeps only Residual stiffness and a tool pressing on it can "
         "squeeze it flat (an element inverted: the step is retried). bulk: "
         "it also keeps the sound bulk modulus K = lambda + 2 mu / 3 against "
         "compression, S = (1 - d) S_bar + d K min(ln J, 0) C^-1 (energy "
         "d K (ln J)^2 / 2 for J < 1): crushed rock carries pressure like a "
         "compacted powder, resists no tension and no shear, and its volume "
         "cannot be pressed to zero. The same as none in tension and "
         "before damage.",
         nullptr},
        {"Damage viscosity",
         "0",
         Patterns::Double(0.).clone(),
         "Damage laws: a relaxation time eta, s (Duvaut-Lions viscous "
         "regularisation): the damage relaxes towards the law's d(kappa), "
         "dd/dt = (d(kappa) - d) / eta, by backward Euler over the time step "
         "(d = (d_t + r d(kappa)) / (1 + r), r = dt / eta), and the "
         "softening part of the consistent tangent is scaled by r / (1 + r). "
         "This smooths the kink where an element switches between growing "
         "and holding damage, on which Newton can stall (doc/validation.md "
         "9.7), at the price of a rate effect: damage lags the strain by "
         "about eta, and where a tool crushes rock the force is sensitive "
         "to that lag: on the chisel of doc/validation.md 9.6 (time step "
         "0.125 ms, an element crossed in 2.5 ms) eta = 0.1 ms raised the "
         "mean cutting force 5 times and eta = 0.01 ms still 1.85 times. "
         "Show any force converged as eta falls before reading it. 0: the "
         "rate-independent law.",
         &MaterialProperties::damage_viscosity},
        {"Release damage",
         "0.99",
         Patterns::Double().clone(),
         "Damage laws: a particle on the free surface all of whose elements "
         "reach this damage carries no load any more and is released from the "
         "domain (§4.3); its volume is counted as released. In (0, 1]; "
         "exponential softening only reaches d = 1 asymptotically.",
         &MaterialProperties::release_damage},
        // §4.1, Eq. (22): the material's own abrasive wear
        {"Wear coefficient",
         "0",
         Patterns::Double().clone(),
         "Archard abrasive wear coefficient k_abr of Eq. (22), -: the volume a "
         "surface particle of this material loses is k_abr |F_N| |v_t| dt / H "
         "(Wear and excavation). Typically 1e-5 to 1e-2 (§4.1); 0: the "
         "material does not wear. >= 0.",
         &MaterialProperties::wear_coefficient},
        {"Hardness",
         "0",
         Patterns::Double().clone(),
         "Penetration hardness H of Eq. (22) (Brinell or Vickers), Pa. Must be "
         "> 0 when Wear coefficient is > 0.",
         &MaterialProperties::hardness},
      };
      return entries;
    }

    [[noreturn]] void
      throw_bad_entry(const std::string &entry,
                      const double       value,
                      const std::string &reason)
    {
      std::ostringstream message;
      message << std::setprecision(12) << "Material: entry '" << entry
              << "' = " << value << ' ' << reason;
      throw std::invalid_argument(message.str());
    }

    /// The largest Poisson's ratio taken: lambda/mu = 2 nu/(1 - 2 nu) = 1e4.
    constexpr double max_poisson_ratio = 0.49995;
  } // namespace

  void
    materials_internal::throw_inverted(const std::string &law,
                                       const char        *what,
                                       const double       det)
  {
    std::ostringstream message;
    message << law << ": element inverted (" << what << " = " << det << ")";
    throw std::runtime_error(message.str());
  }

  std::vector<std::string>
    material_model_names()
  {
    // The registry is the same for every dim; ask the 3D one.
    std::vector<std::string> names;
    for (const auto &entry : material_registry<3>())
      names.push_back(entry.first);
    return names;
  }

  template <int dim>
  std::unique_ptr<Material<dim>>
    create_material(const MaterialProperties &properties)
  {
    for (const auto &entry : material_registry<dim>())
      if (entry.first == properties.model)
        return entry.second(properties);
    throw std::invalid_argument(
      "Material: unknown model '" + properties.model +
      "'; known models are: " + joined_model_names(", "));
  }

  void
    MaterialProperties::declare_parameters(ParameterHandler &prm)
  {
    declare_entries(prm, material_entries());
  }

  void
    MaterialProperties::parse_parameters(ParameterHandler &prm)
  {
    // Read everything into a copy first, so that a throw leaves *this as it
    // was. The comparisons are written so that NaN fails them too.
    MaterialProperties p = *this;
    p.model              = prm.get("Model");
    read_numbers(prm, material_entries(), p);

    const auto names = material_model_names();
    if (std::find(names.begin(), names.end(), p.model) == names.end())
      throw std::invalid_argument("Material: entry 'Model' = '" + p.model +
                                  "' is not a known model; known models "
                                  "are: " +
                                  joined_model_names(", "));
    if (!(p.youngs_modulus > 0.))
      throw_bad_entry("Young's modulus", p.youngs_modulus, "must be > 0 (Pa)");
    // nu -> 0.5 makes lambda infinite (incompressible), nu <= -1 makes the
    // bulk modulus non-positive: either way C is not positive definite.
    if (!(p.poisson_ratio > -1. && p.poisson_ratio < 0.5))
      throw_bad_entry("Poisson's ratio",
                      p.poisson_ratio,
                      "must lie in (-1, 0.5)");
    // lambda / mu = 2 nu / (1 - 2 nu) beyond 1e4: the displacement
    // elements lock and the stiffness is singular to round-off
    if (p.poisson_ratio > max_poisson_ratio)
      throw_bad_entry("Poisson's ratio",
                      p.poisson_ratio,
                      "is too close to 0.5: lambda/mu = 2 nu/(1 - 2 nu) "
                      "exceeds 1e4, where the displacement-only elements "
                      "lock and the stiffness matrix is singular to "
                      "round-off; nu must be <= 0.49995");
    if (!(p.density > 0.))
      throw_bad_entry("Density", p.density, "must be > 0 (kg/m^3)");
    if (!(p.rayleigh_a1 >= 0.))
      throw_bad_entry("Rayleigh a1", p.rayleigh_a1, "must be >= 0 (1/s)");
    if (!(p.rayleigh_a2 >= 0.))
      throw_bad_entry("Rayleigh a2", p.rayleigh_a2, "must be >= 0 (s)");
    if (!(p.tensile_strength > 0.))
      throw_bad_entry("Tensile strength",
                      p.tensile_strength,
                      "must be > 0 (Pa)");
    if (!(p.fracture_energy > 0.))
      throw_bad_entry("Fracture energy",
                      p.fracture_energy,
                      "must be > 0 (J/m^2)");
    if (!(p.softening_length >= 0.))
      throw_bad_entry("Softening length",
                      p.softening_length,
                      "must be >= 0 (m)");
    if (!(p.cohesion > 0.))
      throw_bad_entry("Cohesion", p.cohesion, "must be > 0 (Pa)");
    if (!(p.friction_angle >= 0. && p.friction_angle < 90.))
      throw_bad_entry("Friction angle",
                      p.friction_angle,
                      "must lie in [0, 90) degrees");
    if (!(p.residual_stiffness >= 0. && p.residual_stiffness < 0.1))
      throw_bad_entry("Residual stiffness",
                      p.residual_stiffness,
                      "must lie in [0, 0.1)");
    if (!(p.release_damage > 0. && p.release_damage <= 1.))
      throw_bad_entry("Release damage", p.release_damage, "must lie in (0, 1]");
    if (!(p.wear_coefficient >= 0.))
      throw_bad_entry("Wear coefficient",
                      p.wear_coefficient,
                      "must be >= 0 (-)");
    if (!(p.hardness >= 0.))
      throw_bad_entry("Hardness", p.hardness, "must be >= 0 (Pa)");
    if (p.wear_coefficient > 0. && !(p.hardness > 0.))
      throw_bad_entry("Hardness",
                      p.hardness,
                      "must be > 0 (Pa) when Wear coefficient is > 0");

    p.tension_only       = prm.get("Equivalent strain") == "tension only";
    p.consistent_tangent = prm.get("Damage tangent") == "consistent";
    p.crushed_bulk       = prm.get("Crushed stiffness") == "bulk";
    *this                = p;
  }

  template <int dim>
  SymmetricTensor<4, dim>
    Material<dim>::elasticity_tensor() const
  {
    // C = lambda I (x) I + 2 mu II (II the symmetric identity). In 2D this is
    // the plane-strain restriction of the 3D tensor: with eps_zz = 0 the
    // in-plane stresses are lambda tr(eps) delta_ij + 2 mu eps_ij.
    const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
    return props.lambda() * outer_product(I, I) +
           2. * props.mu() * identity_tensor<dim>();
  }

  template class Material<2>;
  template class Material<3>;
  template std::unique_ptr<Material<2>>
    create_material<2>(const MaterialProperties &);
  template std::unique_ptr<Material<3>>
    create_material<3>(const MaterialProperties &);
} // namespace pfem
