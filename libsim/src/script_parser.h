// The statement level of the script language: globals, groups, `source`, timed
// blocks and actions, one line at a time, with the block structure kept on the side.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bind_args.h"
#include "script_error.h"
#include "script_lexer.h"
#include "shardkit/sim/script.h"

namespace shardkit::sim::detail {

constexpr std::size_t kDefaultCapacity = 100000;
constexpr std::size_t kMaxCapacity = 10000000;
constexpr int kMaxFrames = 1000000;
constexpr int kMaxSubsteps = 1000;

class ScriptParser {
 public:
  ScriptParser(const std::vector<std::string_view>& lines, const std::string& file) : lines_(lines), file_(file) {}

  // Throws ScriptError at the first error.
  Script parse();

 private:
  // Where something was written: a line index and a byte offset in it.
  struct Place {
    std::size_t line = 0, offset = 0;
  };
  enum Global { kFps, kDuration, kFrames, kSubsteps, kSeed, kContacts, kGlobalCount };
  static constexpr std::size_t kSourceKeys = 8;

  void statement(const std::vector<Token>& tokens);
  void global(Global which, const std::vector<Token>& tokens);
  void contacts(const Token& key, const std::vector<Arg>& args);
  void scenery(std::size_t keyword_end);
  void camera(const std::vector<Token>& tokens);
  // Which of `params` a name=value argument sets; fails with `unnamed` on a bare value,
  // and with a did-you-mean on an unknown name.
  std::size_t named_setting(std::string_view owner, const Arg& arg, const std::vector<ParamSpec>& params,
                            const std::string& unnamed);
  void open_group(const std::vector<Token>& tokens);
  void group_setting(GroupSpec& group, const Arg& arg, bool& capacity_set);
  void close(const std::vector<Token>& tokens);
  void source(const std::vector<Token>& tokens);
  void timed_block(const std::vector<Token>& tokens);
  void action(const ActionInfo& info, const std::vector<Token>& tokens);
  void unknown_word(const Token& word);
  void finish();
  void frames_from_duration();

  // The index-th of `count` plain numbers after a keyword ("inf" included).
  struct Number {
    double value = 0;
    const Item* item = nullptr;
  };
  Number single_number(std::string_view keyword, const Token& key, const std::vector<Arg>& args, std::size_t count,
                       std::size_t index);
  std::uint64_t whole_number(std::string_view what, const Item& item, std::uint64_t low, std::uint64_t high);
  SourceLocation location(std::size_t offset) const;
  Binder binder() const { return Binder(lines_[line_], SourceLocation{file_, static_cast<int>(line_ + 1), 0}); }
  GroupSpec& group() { return script_.groups.back(); }
  TimedBlock& block() { return std::get<TimedBlock>(group().steps.back()); }

  const std::vector<std::string_view>& lines_;
  const std::string& file_;  // for every SourceLocation
  std::size_t line_ = 0;  // the line being parsed
  Script script_;
  std::array<std::optional<Place>, kGlobalCount> globals_;
  double duration_ = 0;
  std::optional<Place> open_group_, open_block_;  // where the open `group` / `at` / `during` is
  std::string_view block_keyword_;
  std::array<std::size_t, kSourceKeys> source_lines_{};  // 1-based line of each `source` key set; 0 = unset
  std::optional<Place> scenery_line_;                     // the first `scenery`
  std::optional<Place> pieces_domain_;                    // the first Pieces(...) written
  std::unordered_map<std::string, int> group_lines_;      // name -> 1-based line, so many groups stay fast
};

}  // namespace shardkit::sim::detail
