// Parameters of a material, the small-strain elasticity tensor, and the one
// place where the constitutive laws are registered by name.
#include <pfem/materials/damage.h>
#include <pfem/materials/linear_elastic.h>
#include <pfem/materials/material.h>
#include <pfem/materials/neo_hookean.h>

#include <deal.II/base/patterns.h>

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
    template <int dim>
    const std::vector<std::pair<std::string, MaterialFactory<dim>>> &
      material_registry()
    {
      static const std::vector<std::pair<std::string, MaterialFactory<dim>>>
        registry = {
          {LinearElastic<dim>::model_name,
           [](const MaterialProperties &p) {
             return std::make_unique<LinearElastic<dim>>(p);
           }},
          {NeoHookean<dim>::model_name,
           [](const MaterialProperties &p) {
             return std::make_unique<NeoHookean<dim>>(p);
           }},
          {SimoJuDamage<dim>::model_name,
           [](const MaterialProperties &p) {
             return std::make_unique<SimoJuDamage<dim>>(p);
           }},
          {DruckerPragerDamage<dim>::model_name,
           [](const MaterialProperties &p) {
             return std::make_unique<DruckerPragerDamage<dim>>(p);
           }},
        };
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
    // Defaults are the rock of the paper's Table 2 (undamped), so that a
    // body without a Material subsection is physical. The numeric entries
    // take any double: parse_parameters() checks the physical ranges and
    // names the entry, which is clearer than a pattern mismatch.
    prm.declare_entry("Model",
                      material_model_names().front(),
                      Patterns::Selection(joined_model_names("|")),
                      "Constitutive law of the body. 'linear elastic': "
                      "incremental St. Venant-Kirchhoff relative to the "
                      "configuration at t (objective linear elasticity); "
                      "'Neo-Hookean': compressible hyperelasticity of the "
                      "total deformation gradient; 'Simo-Ju damage': "
                      "isotropic damage sigma = (1 - d) C : E (Eq. 5) driven "
                      "by the strain-energy norm, exponential softening "
                      "regularised by Fracture energy and the element size "
                      "(crack band); 'Drucker-Prager damage': the same with "
                      "a Drucker-Prager damage surface (Cohesion, Friction "
                      "angle) and linear softening (§5.1). 2D is plane "
                      "strain.");
    prm.declare_entry("Young's modulus",
                      "20.5e9",
                      Patterns::Double(),
                      "Young's modulus E, Pa. Must be > 0.");
    prm.declare_entry("Poisson's ratio",
                      "0.15",
                      Patterns::Double(),
                      "Poisson's ratio nu, dimensionless. Must lie in "
                      "(-1, 0.49995]: closer to 0.5 the displacement "
                      "elements lock and the law is singular to "
                      "round-off.");
    prm.declare_entry("Density",
                      "2500",
                      Patterns::Double(),
                      "Mass density in the initial configuration rho_0, "
                      "kg/m^3 (Eq. 3). Must be > 0.");
    prm.declare_entry("Rayleigh a1",
                      "0",
                      Patterns::Double(),
                      "Mass-proportional Rayleigh damping coefficient a1, "
                      "1/s (damping force a1 M v). Must be >= 0.");
    prm.declare_entry("Rayleigh a2",
                      "0",
                      Patterns::Double(),
                      "Stiffness-proportional Rayleigh damping coefficient "
                      "a2, s (damping stress a2 C : sym grad v). Must be "
                      ">= 0; §5.1 of the paper uses 0.01-0.05.");
    prm.declare_entry("Tensile strength",
                      "2.8e6",
                      Patterns::Double(),
                      "Simo-Ju damage: uniaxial tensile strength f_t, Pa; "
                      "damage starts at the equivalent strain f_t / E. "
                      "Must be > 0.");
    prm.declare_entry("Fracture energy",
                      "100",
                      Patterns::Double(),
                      "Damage laws: fracture energy G_f, J/m^2, dissipated "
                      "per unit crack area (crack band: an element of size "
                      "l dissipates G_f / l per unit volume in uniaxial "
                      "tension). Elements must be smaller than 2 E G_f / "
                      "f_t^2. Must be > 0.");
    prm.declare_entry("Equivalent strain",
                      "tension only",
                      Patterns::Selection("tension only|energy norm"),
                      "Simo-Ju damage: 'energy norm': eps_eq = sqrt(E : C : "
                      "E / E_young); 'tension only': only the tensile "
                      "principal effective stresses count, eps_eq = "
                      "sqrt(sum <S_i> E_i / E_young), so compression does "
                      "not damage (the paper's use). Both equal the axial "
                      "strain in uniaxial stress (in 2D plane strain "
                      "eps_xx / sqrt(1 - nu^2)).");
    prm.declare_entry("Cohesion",
                      "2e6",
                      Patterns::Double(),
                      "Drucker-Prager damage: cohesion c, Pa (the cone "
                      "matches Mohr-Coulomb in compression: f_c = 2 c cos "
                      "phi / (1 - sin phi)). Must be > 0.");
    prm.declare_entry("Friction angle",
                      "30",
                      Patterns::Double(),
                      "Drucker-Prager damage: friction angle phi, degrees, "
                      "in [0, 90).");
    prm.declare_entry("Damage tangent",
                      "consistent",
                      Patterns::Selection("consistent|secant"),
                      "Damage laws: 'consistent': the exact dP/df "
                      "(quadratic Newton convergence, non-symmetric for "
                      "'tension only' and Drucker-Prager, indefinite in "
                      "softening: use the direct solver); 'secant': (1 - "
                      "d) C only (symmetric positive definite, linear "
                      "convergence while damage grows).");
    prm.declare_entry("Residual stiffness",
                      "1e-6",
                      Patterns::Double(),
                      "Damage laws: the stress is (1 - min(d, 1 - this)) C "
                      ": E, so that a fully damaged element keeps this "
                      "fraction of its stiffness: without it, a particle "
                      "whose elements are all broken has no stiffness and "
                      "a quasi-static step is singular. d itself (output, "
                      "release) is not capped. In [0, 0.1).");
    prm.declare_entry("Release damage",
                      "0.99",
                      Patterns::Double(),
                      "Damage laws: a particle on the free surface all of "
                      "whose elements reach this damage carries no load any "
                      "more and is released from the domain (§4.3); its "
                      "volume is counted as released. In (0, 1]; exponential "
                      "softening only reaches d = 1 asymptotically.");
    // §4.1, Eq. (22): the material's own abrasive wear
    prm.declare_entry("Wear coefficient",
                      "0",
                      Patterns::Double(),
                      "Archard abrasive wear coefficient k_abr of Eq. (22), "
                      "-: the volume a surface particle of this material "
                      "loses is k_abr |F_N| |v_t| dt / H (Wear and "
                      "excavation). Typically 1e-5 to 1e-2 (§4.1); 0: the "
                      "material does not wear. >= 0.");
    prm.declare_entry("Hardness",
                      "0",
                      Patterns::Double(),
                      "Penetration hardness H of Eq. (22) (Brinell or "
                      "Vickers), Pa. Must be > 0 when Wear coefficient is "
                      "> 0.");
  }

  void
    MaterialProperties::parse_parameters(ParameterHandler &prm)
  {
    // Read everything into locals first, so that a throw leaves *this as it
    // was. The comparisons are written so that NaN fails them too.
    const std::string new_model = prm.get("Model");
    const double      E         = prm.get_double("Young's modulus");
    const double      nu        = prm.get_double("Poisson's ratio");
    const double      rho       = prm.get_double("Density");
    const double      a1        = prm.get_double("Rayleigh a1");
    const double      a2        = prm.get_double("Rayleigh a2");
    const double      ft        = prm.get_double("Tensile strength");
    const double      Gf        = prm.get_double("Fracture energy");
    const double      c         = prm.get_double("Cohesion");
    const double      phi       = prm.get_double("Friction angle");
    const double      d_release = prm.get_double("Release damage");
    const double      residual  = prm.get_double("Residual stiffness");
    const double      k_wear    = prm.get_double("Wear coefficient");
    const double      H         = prm.get_double("Hardness");

    const auto names = material_model_names();
    if (std::find(names.begin(), names.end(), new_model) == names.end())
      throw std::invalid_argument("Material: entry 'Model' = '" + new_model +
                                  "' is not a known model; known models "
                                  "are: " +
                                  joined_model_names(", "));
    if (!(E > 0.))
      throw_bad_entry("Young's modulus", E, "must be > 0 (Pa)");
    // nu -> 0.5 makes lambda infinite (incompressible), nu <= -1 makes the
    // bulk modulus non-positive: either way C is not positive definite.
    if (!(nu > -1. && nu < 0.5))
      throw_bad_entry("Poisson's ratio", nu, "must lie in (-1, 0.5)");
    // lambda / mu = 2 nu / (1 - 2 nu) beyond 1e4: the displacement
    // elements lock and the stiffness is singular to round-off
    if (nu > max_poisson_ratio)
      throw_bad_entry("Poisson's ratio",
                      nu,
                      "is too close to 0.5: lambda/mu = 2 nu/(1 - 2 nu) "
                      "exceeds 1e4, where the displacement-only elements "
                      "lock and the stiffness matrix is singular to "
                      "round-off; nu must be <= 0.49995");
    if (!(rho > 0.))
      throw_bad_entry("Density", rho, "must be > 0 (kg/m^3)");
    if (!(a1 >= 0.))
      throw_bad_entry("Rayleigh a1", a1, "must be >= 0 (1/s)");
    if (!(a2 >= 0.))
      throw_bad_entry("Rayleigh a2", a2, "must be >= 0 (s)");
    if (!(ft > 0.))
      throw_bad_entry("Tensile strength", ft, "must be > 0 (Pa)");
    if (!(Gf > 0.))
      throw_bad_entry("Fracture energy", Gf, "must be > 0 (J/m^2)");
    if (!(c > 0.))
      throw_bad_entry("Cohesion", c, "must be > 0 (Pa)");
    if (!(phi >= 0. && phi < 90.))
      throw_bad_entry("Friction angle", phi, "must lie in [0, 90) degrees");
    if (!(residual >= 0. && residual < 0.1))
      throw_bad_entry("Residual stiffness", residual, "must lie in [0, 0.1)");
    if (!(d_release > 0. && d_release <= 1.))
      throw_bad_entry("Release damage", d_release, "must lie in (0, 1]");
    if (!(k_wear >= 0.))
      throw_bad_entry("Wear coefficient", k_wear, "must be >= 0 (-)");
    if (!(H >= 0.))
      throw_bad_entry("Hardness", H, "must be >= 0 (Pa)");
    if (k_wear > 0. && !(H > 0.))
      throw_bad_entry("Hardness",
                      H,
                      "must be > 0 (Pa) when Wear coefficient is > 0");

    model              = new_model;
    youngs_modulus     = E;
    poisson_ratio      = nu;
    density            = rho;
    rayleigh_a1        = a1;
    rayleigh_a2        = a2;
    tensile_strength   = ft;
    fracture_energy    = Gf;
    cohesion           = c;
    friction_angle     = phi;
    release_damage     = d_release;
    residual_stiffness = residual;
    wear_coefficient   = k_wear;
    hardness           = H;
    tension_only       = prm.get("Equivalent strain") == "tension only";
    consistent_tangent = prm.get("Damage tangent") == "consistent";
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
