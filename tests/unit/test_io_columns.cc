// The description of the CSV's columns (io/columns.h): the table gives
// each column its unit in 2D and 3D, a column without a row is refused,
// and <base>.columns.json is JSON that a reader parses back to the
// CSV's columns in their order (read here with boost's JSON parser, which
// deal.II ships).
#include <pfem/io/columns.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pfem;

TEST(Columns, PlaceholdersMatchNumbersAndAxes)
{
  EXPECT_EQ(describe_column("reaction_12_y", 2).name, "reaction_12_y");
  EXPECT_FALSE(describe_column("reaction_12_y", 2).unit.empty());
  EXPECT_FALSE(describe_column("contact_force_3_z", 3).meaning.empty());
  EXPECT_FALSE(describe_column("tool_7_wear_volume", 3).unit.empty());
  EXPECT_EQ(describe_column("time", 2).unit, "s");
  EXPECT_EQ(describe_column("step", 3).unit, "1");
}

TEST(Columns, WearVolumeIsAnAreaPerMetreIn2D)
{
  EXPECT_EQ(describe_column("wear_volume_2", 2).unit, "m^2");
  EXPECT_EQ(describe_column("wear_volume_2", 3).unit, "m^3");
}

TEST(Columns, AColumnWithoutARowIsRefused)
{
  EXPECT_THROW(describe_column("no_such_column", 2), std::logic_error);
  // a placeholder needs a number
  EXPECT_THROW(describe_column("reaction__x", 2), std::logic_error);
}

TEST(Columns, AModuleDescribesItsOwnColumns)
{
  EXPECT_THROW(describe_column("extra_3_force", 3), std::logic_error);
  describe_columns("extra_<b>_force", "N", "N", "a column of another code");
  EXPECT_EQ(describe_column("extra_3_force", 3).unit, "N");
}

TEST(Columns, JsonReadsBackInTheCsvOrder)
{
  const std::vector<std::string> columns = {
    "step", "time", "reaction_1_x", "reaction_1_y", "total_energy"};
  std::istringstream          in(columns_json("run.csv", columns, 2, 0.5));
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(in, tree);
  EXPECT_EQ(tree.get<std::string>("csv"), "run.csv");
  EXPECT_EQ(tree.get<int>("dimension"), 2);
  EXPECT_DOUBLE_EQ(tree.get<double>("thickness"), 0.5);
  std::vector<std::string> names;
  for (const auto &c : tree.get_child("columns"))
    {
      names.push_back(c.second.get<std::string>("name"));
      EXPECT_FALSE(c.second.get<std::string>("unit").empty());
      EXPECT_FALSE(c.second.get<std::string>("meaning").empty());
    }
  EXPECT_EQ(names, columns);
}
