#include "sim/generation.h"

#include <gtest/gtest.h>

#include <set>

#include "sim/field_check.h"

namespace farlab {
namespace {

TEST(Generation, GoldenForest8Field) {
  // Pinned once: any change to the draw order, the generator or the range mapping shows here.
  const Scenario s = generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 7);
  EXPECT_EQ(s.name, "forest8-16-8-4-s7");
  EXPECT_EQ(s.fires, (std::vector<Cell>{{5, 4}, {5, 5}, {3, 5}, {7, 0}, {3, 6}, {7, 3}, {4, 0}, {7, 5}}));
  EXPECT_EQ(s.obstacles, (std::vector<Cell>{{0, 7}, {5, 2}, {7, 2}, {6, 3}}));
  EXPECT_EQ(s.pois, (std::vector<Cell>{{3, 2},
                                       {5, 0},
                                       {2, 7},
                                       {2, 5},
                                       {6, 6},
                                       {4, 5},
                                       {5, 1},
                                       {5, 6},
                                       {0, 6},
                                       {7, 6},
                                       {2, 6},
                                       {0, 2},
                                       {1, 3},
                                       {1, 4},
                                       {2, 3},
                                       {5, 7}}));
  EXPECT_EQ(s.base, (Cell{0, 0}));
}

TEST(Generation, SameSeedSameFieldOtherSeedOtherField) {
  const Preset& p = *find_preset("forest10");
  EXPECT_EQ(generate_preset_scenario(p, p.configurations[0], 3), generate_preset_scenario(p, p.configurations[0], 3));
  EXPECT_NE(generate_preset_scenario(p, p.configurations[0], 3).pois,
            generate_preset_scenario(p, p.configurations[0], 4).pois);
}

TEST(Generation, EveryPresetRowHasItsCountsOnDistinctCellsAllReachable) {
  for (const Preset& preset : presets())
    for (const Configuration& c : preset.configurations)
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        const Scenario s = generate_preset_scenario(preset, c, seed);
        SCOPED_TRACE(s.name);
        EXPECT_EQ(s.width, preset.side);
        EXPECT_EQ(s.height, preset.side);
        EXPECT_EQ(s.fires.size(), static_cast<std::size_t>(c.fires));
        EXPECT_EQ(s.obstacles.size(), static_cast<std::size_t>(c.obstacles));
        EXPECT_EQ(s.pois.size(), static_cast<std::size_t>(c.pois));
        EXPECT_FALSE(find_scenario_problem(s).has_value());  // distinct, inside, off the base
        for (const FieldIssue& issue : check_field(s)) EXPECT_NE(issue.kind, FieldIssueKind::UnreachablePoi);
      }
}

TEST(Generation, PresetTableMatchesSpec) {
  ASSERT_EQ(presets().size(), 3u);
  EXPECT_EQ(find_preset("forest12")->side, 12);
  EXPECT_EQ(*find_configuration(*find_preset("forest12"), 64), (Configuration{64, 32, 16}));
  EXPECT_EQ(*find_configuration(*find_preset("forest10"), 8), (Configuration{8, 4, 0}));
  EXPECT_EQ(*find_configuration(*find_preset("forest8"), 8), (Configuration{8, 4, 2}));
  EXPECT_FALSE(find_configuration(*find_preset("forest8"), 5).has_value());
  EXPECT_EQ(find_preset("forest9"), nullptr);
}

TEST(Generation, AnySizeAndBase) {
  GenerationRequest r;
  r.width = 7;
  r.height = 3;
  r.base = {6, 2};
  r.counts = {5, 3, 2};
  r.seed = 11;
  const Scenario s = generate_scenario(r);
  EXPECT_EQ(s.name, "random-7x3-5-3-2-s11");
  EXPECT_EQ(s.base, (Cell{6, 2}));
  EXPECT_FALSE(find_scenario_problem(s).has_value());
  EXPECT_EQ(s.pois.size(), 5u);
}

TEST(Generation, RejectsRequestsThatCannotBeMet) {
  GenerationRequest r;
  r.width = r.height = 3;
  r.counts = {5, 3, 1};  // 9 things in the 8 cells besides the base
  EXPECT_THROW(generate_scenario(r), std::invalid_argument);
  r.counts = {1, 0, 0};
  r.width = 65;
  EXPECT_THROW(generate_scenario(r), std::invalid_argument);
  r.width = 3;
  r.base = {3, 0};
  EXPECT_THROW(generate_scenario(r), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
