// The seed's level files. Each level starts with a line `level` and ends with `end`;
// each line between is one enemy:
//
//     TYPE px, py, pz, vx, vy, vz, DELAY
//
// TYPE is interceptor, fighter or boss; p is where it appears and v its velocity (world
// units, units a second); DELAY is one of the seed's constants, the time units to wait
// after the previous enemy: first_level 125, start_level 600, longwave 800, wave 400,
// long 160, normal 100, short 50, none 0. A line `nextlevel` (the level's last line
// before `end`) asks for the next level to follow on. Commas are optional between the
// numbers; `#` starts a comment; blank lines are skipped.
#pragma once

#include <string>
#include <vector>

#include "shardkit/result.h"
#include "shardkit/vec.h"

namespace shardkit::shot {

enum class EnemyType { Interceptor, Fighter, Boss };

struct Enemy {
  EnemyType type = EnemyType::Fighter;
  Vec3 position, velocity;
  int delay = 0;  // time units after the previous enemy (the seed's constants)
  int line = 0;   // where it was written, for messages
};

struct Level {
  std::vector<Enemy> enemies;
  bool next_level = false;  // `nextlevel`: the next level follows on
};

// The seed's delay constants by name, and enemy types by name; false for others.
[[nodiscard]] bool delay_named(const std::string& name, int& units);
[[nodiscard]] bool enemy_type_named(const std::string& name, EnemyType& type);
[[nodiscard]] const char* enemy_type_name(EnemyType type);

// Input errors are one line, "NAME:LINE:COL: message", NAME as given.
[[nodiscard]] Result<std::vector<Level>> parse_levels(const std::string& text, const std::string& name);

}  // namespace shardkit::shot
