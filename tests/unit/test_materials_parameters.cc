// The Material subsection (declare/parse, range checks) and the registry of
// laws (names, create_material, unknown names).
#include <pfem/materials/material.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

using namespace pfem;

namespace
{
  /// A handler with one declared "Material" subsection.
  struct MaterialInput
  {
    ParameterHandler prm;

    MaterialInput()
    {
      prm.enter_subsection("Material");
      MaterialProperties::declare_parameters(prm);
      prm.leave_subsection();
    }

    void
      set(const std::string &entry, const std::string &value)
    {
      prm.enter_subsection("Material");
      prm.set(entry, value);
      prm.leave_subsection();
    }

    MaterialProperties
      parse()
    {
      MaterialProperties props;
      prm.enter_subsection("Material");
      try
        {
          props.parse_parameters(prm);
        }
      catch (...)
        {
          prm.leave_subsection();
          throw;
        }
      prm.leave_subsection();
      return props;
    }
  };

  /// Setting entry = value must make parse() throw std::invalid_argument
  /// whose message names the entry.
  void
    expect_rejected(const std::string &entry, const std::string &value)
  {
    MaterialInput input;
    input.set(entry, value);
    try
      {
        input.parse();
        FAIL() << entry << " = " << value << " was accepted";
      }
    catch (const std::invalid_argument &e)
      {
        EXPECT_NE(std::string(e.what()).find(entry), std::string::npos)
          << e.what();
      }
  }
} // namespace

TEST(MaterialsParameters, DefaultsAreTheRockOfTable2)
{
  MaterialInput            input;
  const MaterialProperties props = input.parse();
  EXPECT_EQ(props.model, "linear elastic");
  EXPECT_EQ(props.youngs_modulus, 20.5e9);
  EXPECT_EQ(props.poisson_ratio, 0.15);
  EXPECT_EQ(props.density, 2500.);
  EXPECT_EQ(props.rayleigh_a1, 0.);
  EXPECT_EQ(props.rayleigh_a2, 0.);
}

TEST(MaterialsParameters, ParsesEveryEntry)
{
  MaterialInput input;
  input.set("Model", "Neo-Hookean");
  input.set("Young's modulus", "1.96e11");
  input.set("Poisson's ratio", "0.33");
  input.set("Density", "7850");
  input.set("Rayleigh a1", "0.5");
  input.set("Rayleigh a2", "0.01");
  const MaterialProperties props = input.parse();
  EXPECT_EQ(props.model, "Neo-Hookean");
  EXPECT_EQ(props.youngs_modulus, 1.96e11);
  EXPECT_EQ(props.poisson_ratio, 0.33);
  EXPECT_EQ(props.density, 7850.);
  EXPECT_EQ(props.rayleigh_a1, 0.5);
  EXPECT_EQ(props.rayleigh_a2, 0.01);
  // Negative Poisson's ratios are physical (auxetic materials).
  input.set("Poisson's ratio", "-0.5");
  EXPECT_EQ(input.parse().poisson_ratio, -0.5);
}

TEST(MaterialsParameters, RejectsUnphysicalValues)
{
  expect_rejected("Young's modulus", "0");
  expect_rejected("Young's modulus", "-1e9");
  expect_rejected("Poisson's ratio", "0.5");
  expect_rejected("Poisson's ratio", "0.7");
  expect_rejected("Poisson's ratio", "-1");
  expect_rejected("Density", "0");
  expect_rejected("Rayleigh a1", "-0.1");
  expect_rejected("Rayleigh a2", "-0.01");
}

TEST(MaterialsParameters, RejectsUnknownModelInInput)
{
  // The Selection pattern already refuses it when the input is read.
  MaterialInput input;
  EXPECT_THROW(input.set("Model", "Mohr-Coulomb"),
               ParameterHandler::ExcValueDoesNotMatchPattern);
}

TEST(MaterialsParameters, ParseLeavesPropertiesUntouchedOnError)
{
  MaterialInput input;
  input.set("Density", "-1");
  MaterialProperties props;
  props.youngs_modulus = 3e9;
  input.prm.enter_subsection("Material");
  EXPECT_THROW(props.parse_parameters(input.prm), std::invalid_argument);
  input.prm.leave_subsection();
  EXPECT_EQ(props.youngs_modulus, 3e9);
}

TEST(MaterialsRegistry, NamesAndFactory)
{
  const auto names = material_model_names();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "linear elastic");
  EXPECT_EQ(names[1], "Neo-Hookean");
  EXPECT_EQ(names[2], "Simo-Ju damage");
  EXPECT_EQ(names[3], "Drucker-Prager damage");
  for (const auto &name : names)
    {
      MaterialProperties props;
      props.model = name;
      EXPECT_EQ(create_material<2>(props)->name(), name);
      EXPECT_EQ(create_material<3>(props)->name(), name);
      EXPECT_EQ(create_material<3>(props)->properties().model, name);
    }
}

TEST(MaterialsRegistry, UnknownNameListsKnownOnes)
{
  MaterialProperties props;
  props.model = "linear-elastic";
  try
    {
      create_material<3>(props);
      FAIL() << "unknown model accepted";
    }
  catch (const std::invalid_argument &e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("linear-elastic"), std::string::npos) << message;
      for (const auto &name : material_model_names())
        EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  EXPECT_THROW(create_material<2>(props), std::invalid_argument);
}
