// lacam3's switches -> SearchConfig: --no-all is vanilla LaCAM exactly.
#include "lagat/search/search_flags.hpp"

#include <gtest/gtest.h>

#include "lagat/util/error.hpp"

namespace lagat {
namespace {

TEST(SearchFlags, NoAllIsVanillaLacam) {
  SearchFlags f;
  f.no_all = true;
  EXPECT_TRUE(to_search_config(f) == SearchConfig::vanilla());
  // What the hand-assembled --no-all used to leave on.
  const SearchConfig c = to_search_config(f);
  EXPECT_EQ(c.pibt_num, 1);
  EXPECT_FALSE(c.shortcut);
  EXPECT_FALSE(c.recursive_adaptive);
  EXPECT_FALSE(c.star);
}

TEST(SearchFlags, NoFlagsAreTheDefaults) {
  EXPECT_TRUE(to_search_config(SearchFlags{}) == SearchConfig{});
  EXPECT_FALSE(SearchConfig{} == SearchConfig::vanilla());
}

TEST(SearchFlags, OptionsGivenWithNoAllApplyOnTopOfVanilla) {
  SearchFlags f;
  f.no_all = true;
  f.values.pibt_num = 10;
  f.values.scatter_margin = 3;  // parsed default-like, but not given: vanilla's stays
  f.given = {"pibt_num"};
  SearchConfig expected = SearchConfig::vanilla();
  expected.pibt_num = 10;
  EXPECT_TRUE(to_search_config(f) == expected);
  f.given = {"no_such_field"};
  EXPECT_THROW(to_search_config(f), Error);
}

TEST(SearchFlags, EachSwitchTurnsOneThingOff) {
  SearchFlags f;
  f.values.refiner_group_size = 12;
  f.no_swap = f.no_scatter = true;
  SearchConfig expected;
  expected.refiner_group_size = 12;
  expected.swap = expected.scatter = false;
  EXPECT_TRUE(to_search_config(f) == expected);
  EXPECT_EQ(search_option_fields().count("pibt_num"), 1u);
  EXPECT_EQ(search_option_fields().count("star"), 0u);  // a switch, not an option
}

TEST(SearchFlags, DescribeNamesEveryFieldExactly) {
  const SearchConfig c;
  const std::string d = describe(c);
  for (const std::string& field : search_option_fields())
    EXPECT_NE(d.find(" " + field + "="), std::string::npos) << field;
  EXPECT_EQ(d.rfind("star=1 swap=1 ", 0), 0u) << d;
  EXPECT_NE(d.find(" crowded_density=0.6 "), std::string::npos) << d;  // shortest exact text
  SearchConfig other = c;
  other.recursive_rate += 1e-12;  // equality is exact
  EXPECT_NE(describe(other), d);
  EXPECT_FALSE(other == c);
  other = c;
  other.objective = Objective::kLoss;
  EXPECT_NE(describe(other).find(" objective=loss "), std::string::npos);
}

TEST(SearchFlags, DescribeChangesNamesOnlyTheFieldsThatDiffer) {
  const SearchConfig base;
  EXPECT_EQ(describe_changes(base, base), "");
  SearchConfig c = base;
  c.pibt_num = 1;
  c.swap = false;
  EXPECT_EQ(describe_changes(c, base), "swap=0 pibt_num=1");  // describe()'s order
  EXPECT_EQ(describe_changes(base, c), "swap=1 pibt_num=0");
}

}  // namespace
}  // namespace lagat
