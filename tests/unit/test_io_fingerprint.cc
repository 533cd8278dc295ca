// fingerprint_difference (io/run_files.h): the first differing entry of two
// runs' inputs, and an entry that one side lacks (another pfem version
// added or removed it) counted as the same when the other side holds its
// default, and as a difference otherwise.
#include <pfem/io/run_files.h>

#include <gtest/gtest.h>

using namespace pfem;

TEST(Fingerprint, FirstDifferingEntry)
{
  const std::string a = "Body 1/Spacing = 0.1\nGravity = 0, 0\n";
  const std::string b = "Body 1/Spacing = 0.05\nGravity = 0, 0\n";
  EXPECT_EQ(fingerprint_difference(a, a), "");
  EXPECT_EQ(fingerprint_difference(a, b),
            "entry 'Body 1/Spacing' is '0.1' there and '0.05' in this input");
}

TEST(Fingerprint, AnEntryOneSideLacksIsTheSameAtItsDefault)
{
  const std::string older    = "Gravity = 0, 0\n";
  const std::string newer    = "Gravity = 0, 0\nPlane model = plane strain\n";
  const std::string changed  = "Gravity = 0, 0\nPlane model = plane stress\n";
  const std::string defaults = "Gravity = 0, 0\nPlane model = plane strain\n";
  // without the defaults every missing entry is a difference
  EXPECT_EQ(fingerprint_difference(older, newer),
            "entry 'Plane model' is 'plane strain' in this input and not "
            "there");
  EXPECT_EQ(fingerprint_difference(older, newer, defaults), "");
  EXPECT_EQ(fingerprint_difference(newer, older, defaults), "");
  EXPECT_EQ(fingerprint_difference(older, changed, defaults),
            "entry 'Plane model' is 'plane stress' in this input and not "
            "there");
  EXPECT_EQ(fingerprint_difference(changed, older, defaults),
            "entry 'Plane model' is 'plane stress' there and not in this "
            "input");
}
