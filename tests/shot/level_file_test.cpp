// The seed's level files (examples/shot/level_file.h).
#include <gtest/gtest.h>

#include "level_file.h"

namespace shardkit::shot {
namespace {

TEST(LevelFile, EveryKeywordAndDelayConstant) {
  const std::string text =
      "# the first two levels\n"
      "level\n"
      "  interceptor 0, 5, -40, 0, 0, 10, first_level\n"
      "  fighter -3.5 4 -40  0 0 12  start_level   # commas are optional\n"
      "  boss 0, 6, -60, 0, 0, 4, longwave\n"
      "  fighter 1, 1, 1, 1, 1, 1, wave\n"
      "  fighter 1, 1, 1, 1, 1, 1, long\n"
      "  fighter 1, 1, 1, 1, 1, 1, normal\n"
      "  fighter 1, 1, 1, 1, 1, 1, short\n"
      "  fighter 1, 1, 1, 1, 1, 1, none\n"
      "  nextlevel\n"
      "end\n"
      "\n"
      "level\r\n"
      "  boss 0, 0, 0, 0, 0, 0, none\r\n"
      "end";
  Result<std::vector<Level>> levels = parse_levels(text, "a.lvl");
  ASSERT_TRUE(levels.ok()) << levels.error().message;
  ASSERT_EQ(levels->size(), 2u);
  const Level& first = (*levels)[0];
  ASSERT_EQ(first.enemies.size(), 8u);
  EXPECT_TRUE(first.next_level);
  EXPECT_FALSE((*levels)[1].next_level);
  EXPECT_EQ(first.enemies[0].type, EnemyType::Interceptor);
  EXPECT_EQ(first.enemies[1].type, EnemyType::Fighter);
  EXPECT_EQ(first.enemies[2].type, EnemyType::Boss);
  EXPECT_EQ(first.enemies[1].position, (Vec3{-3.5, 4, -40}));
  EXPECT_EQ(first.enemies[1].velocity, (Vec3{0, 0, 12}));
  EXPECT_EQ(first.enemies[1].line, 4);
  const int delays[] = {125, 600, 800, 400, 160, 100, 50, 0};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(first.enemies[std::size_t(k)].delay, delays[k]) << k;
  EXPECT_STREQ(enemy_type_name(EnemyType::Boss), "boss");
}

TEST(LevelFile, BadLinesAreFileLineColumnErrors) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"level\n  cruiser 0, 0, 0, 0, 0, 0, none\nend\n",
       "a.lvl:2:3: unknown enemy 'cruiser' (interceptor, fighter or boss)"},
      {"level\n  fighter 0, 0, x, 0, 0, 0, none\nend\n", "a.lvl:2:17: expected a number, got 'x'"},
      {"level\n  fighter 0, 0, 0, 0, 0, 0, soon\nend\n",
       "a.lvl:2:29: unknown delay 'soon' (first_level, start_level, longwave, wave, long, normal, short or none)"},
      {"level\n  fighter 0, 0, 0\nend\n",
       "a.lvl:2:18: an enemy takes px, py, pz, vx, vy, vz and a delay (3 given)"},
      {"level\n  fighter 0, 0, 0, 0, 0, 0, none, 7\nend\n", "a.lvl:2:35: unexpected '7' after the delay"},
      {"fighter 0, 0, 0, 0, 0, 0, none\n", "a.lvl:1:1: 'fighter' outside a level (a level starts with `level`)"},
      {"level\nlevel\n", "a.lvl:2:1: `level` inside a level: close the one at line 1 with `end`"},
      {"level\n  boss 0, 0, 0, 0, 0, 0, none\n", "a.lvl:1:1: level is not closed: `end` missing"},
      {"end\n", "a.lvl:1:1: `end` outside a level"},
      {"level\nnextlevel\n  boss 0, 0, 0, 0, 0, 0, none\nend\n", "a.lvl:3:3: nothing may follow `nextlevel` but `end`"},
      {"level\nend now\n", "a.lvl:2:5: unexpected 'now' after end"},
      {"level\n  fighter 0, 0, 1e999, 0, 0, 0, none\nend\n", "a.lvl:2:17: expected a finite number, got '1e999'"},
  };
  for (const Case& c : cases) {
    Result<std::vector<Level>> levels = parse_levels(c.text, "a.lvl");
    ASSERT_FALSE(levels.ok()) << c.text;
    EXPECT_EQ(levels.error().kind, ErrorKind::Input);
    EXPECT_EQ(levels.error().message, c.message) << c.text;
  }
}

}  // namespace
}  // namespace shardkit::shot
