#include "level_file.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace shardkit::shot {
namespace {

constexpr std::pair<const char*, int> kDelays[] = {{"first_level", 125}, {"start_level", 600}, {"longwave", 800},
                                                   {"wave", 400},        {"long", 160},        {"normal", 100},
                                                   {"short", 50},        {"none", 0}};
constexpr std::pair<const char*, EnemyType> kTypes[] = {
    {"interceptor", EnemyType::Interceptor}, {"fighter", EnemyType::Fighter}, {"boss", EnemyType::Boss}};

// A word of a line and the column (1-based) it starts at.
struct Word {
  std::string text;
  int column = 0;
};

// Words split at blanks and commas, up to a `#`.
std::vector<Word> words_of(const std::string& line) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < line.size() && line[i] != '#') {
    const char c = line[i];
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      ++i;
      continue;
    }
    Word w{"", int(i) + 1};
    while (i < line.size() && line[i] != '#' && line[i] != ',' && !std::isspace(static_cast<unsigned char>(line[i])))
      w.text += line[i++];
    out.push_back(std::move(w));
  }
  return out;
}

class Parser {
 public:
  explicit Parser(std::string name) : name_(std::move(name)) {}

  Result<std::vector<Level>> run(const std::string& text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_;
      if (Status s = take(words_of(line), int(line.size()) + 1); !s) return s.error();
      start = end + 1;
    }
    if (in_level_) return fail(level_line_, 1, "level is not closed: `end` missing");
    return std::move(levels_);
  }

 private:
  Error fail(int line, int column, const std::string& message) const {
    return input_error(name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message);
  }

  Status take(const std::vector<Word>& w, int end_column) {
    if (w.empty()) return {};
    const std::string& first = w[0].text;
    if (first == "level" || first == "end" || first == "nextlevel") {
      if (w.size() > 1) return fail(line_, w[1].column, "unexpected '" + w[1].text + "' after " + first);
      return keyword(first, w[0].column);
    }
    if (!in_level_) return fail(line_, w[0].column, "'" + first + "' outside a level (a level starts with `level`)");
    if (next_level_seen_) return fail(line_, w[0].column, "nothing may follow `nextlevel` but `end`");
    return enemy(w, end_column);
  }

  Status keyword(const std::string& word, int column) {
    if (word == "level") {
      if (in_level_) return fail(line_, column, "`level` inside a level: close the one at line " + std::to_string(level_line_) + " with `end`");
      in_level_ = true, next_level_seen_ = false, level_line_ = line_;
      levels_.emplace_back();
    } else if (!in_level_) {
      return fail(line_, column, "`" + word + "` outside a level");
    } else if (word == "end") {
      in_level_ = false;
    } else {
      if (next_level_seen_) return fail(line_, column, "`nextlevel` twice in one level");
      next_level_seen_ = true;
      levels_.back().next_level = true;
    }
    return {};
  }

  Status number(const Word& w, double& out) const {
    const char* begin = w.text.c_str();
    char* end = nullptr;
    out = std::strtod(begin, &end);
    if (end == begin || *end != '\0') return fail(line_, w.column, "expected a number, got '" + w.text + "'");
    if (!std::isfinite(out)) return fail(line_, w.column, "expected a finite number, got '" + w.text + "'");
    return {};
  }

  Status enemy(const std::vector<Word>& w, int end_column) {
    Enemy e;
    e.line = line_;
    if (!enemy_type_named(w[0].text, e.type))
      return fail(line_, w[0].column, "unknown enemy '" + w[0].text + "' (interceptor, fighter or boss)");
    if (w.size() < 8) {
      const int column = w.size() > 1 ? w.back().column + int(w.back().text.size()) : end_column;
      return fail(line_, column, "an enemy takes px, py, pz, vx, vy, vz and a delay (" + std::to_string(w.size() - 1) +
                                     " given)");
    }
    if (w.size() > 8) return fail(line_, w[8].column, "unexpected '" + w[8].text + "' after the delay");
    double v[6];
    for (int k = 0; k < 6; ++k)
      if (Status s = number(w[std::size_t(k) + 1], v[k]); !s) return s;
    e.position = {v[0], v[1], v[2]};
    e.velocity = {v[3], v[4], v[5]};
    if (!delay_named(w[7].text, e.delay))
      return fail(line_, w[7].column, "unknown delay '" + w[7].text +
                                          "' (first_level, start_level, longwave, wave, long, normal, short or none)");
    levels_.back().enemies.push_back(e);
    return {};
  }

  std::string name_;
  std::vector<Level> levels_;
  int line_ = 0, level_line_ = 0;
  bool in_level_ = false, next_level_seen_ = false;
};

}  // namespace

bool delay_named(const std::string& name, int& units) {
  for (const auto& [n, u] : kDelays)
    if (name == n) return units = u, true;
  return false;
}

bool enemy_type_named(const std::string& name, EnemyType& type) {
  for (const auto& [n, t] : kTypes)
    if (name == n) return type = t, true;
  return false;
}

const char* enemy_type_name(EnemyType type) {
  for (const auto& [n, t] : kTypes)
    if (t == type) return n;
  return "?";
}

Result<std::vector<Level>> parse_levels(const std::string& text, const std::string& name) {
  return Parser(name).run(text);
}

}  // namespace shardkit::shot
