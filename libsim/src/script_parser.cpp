#include "script_parser.h"

#include <cmath>
#include <string>

#include "check_ranges.h"
#include "suggest.h"

namespace shardkit::sim::detail {
namespace {

constexpr std::string_view kGlobalNames[] = {"fps", "duration", "frames", "substeps", "seed", "contacts"};

std::vector<std::string_view> action_names() {
  std::vector<std::string_view> names;
  for (const ActionInfo& a : action_catalogue()) names.push_back(a.name);
  return names;
}

}  // namespace

Script ScriptParser::parse() {
  script_.at.file = file_;
  for (line_ = 0; line_ < lines_.size(); ++line_) {
    try {
      // `scenery FILE` is read before the lexer: a file name is no token.
      const std::string_view line = lines_[line_];
      const std::size_t first = line.find_first_not_of(" \t");
      if (first != std::string_view::npos && line.substr(first, 7) == "scenery" &&
          (first + 7 == line.size() || line[first + 7] == ' ' || line[first + 7] == '\t')) {
        scenery(first + 7);
        continue;
      }
      std::vector<Token> tokens = tokenize_line(lines_[line_]);
      if (!tokens.empty()) statement(tokens);
    } catch (const LineError& e) {
      throw ScriptError{line_, e.offset, e.message};
    }
  }
  finish();
  return std::move(script_);
}

SourceLocation ScriptParser::location(std::size_t offset) const {
  return {file_, static_cast<int>(line_ + 1), column_of(lines_[line_], offset)};
}

void ScriptParser::statement(const std::vector<Token>& tokens) {
  const Token& first = tokens[0];
  if (first.kind != TokenKind::Word)
    fail_at(first.offset, "a line starts with an action or a keyword, got " + quoted(first.text));
  std::string_view word = first.text;
  for (int g = 0; g < kGlobalCount; ++g)
    if (word == kGlobalNames[g]) return global(static_cast<Global>(g), tokens);
  if (word == "group") return open_group(tokens);
  if (word == "camera") return camera(tokens);
  if (word == "end") return close(tokens);
  if (word == "source") return source(tokens);
  if (word == "at" || word == "during") return timed_block(tokens);
  if (const ActionInfo* info = find_action(word)) return action(*info, tokens);
  unknown_word(first);
}

void ScriptParser::unknown_word(const Token& word) {
  if (find_domain(word.text))
    fail_at(word.offset, quoted(word.text) + " is a domain, not an action; domains are arguments of actions");
  // Offer what may be written here: actions anywhere (their placement is reported
  // once the name is right), and the keywords of this level.
  std::vector<std::string_view> candidates = action_names();
  if (open_block_) {
    candidates.push_back("end");
  } else if (open_group_) {
    for (std::string_view k : {"source", "at", "during", "end"}) candidates.push_back(k);
  } else {
    for (std::string_view k : kGlobalNames) candidates.push_back(k);
    candidates.push_back("group");
    candidates.push_back("scenery");
    candidates.push_back("camera");
  }
  std::string_view best = nearest_name(word.text, candidates);
  bool looks_like_action = (word.text[0] >= 'A' && word.text[0] <= 'Z') || find_action(best) != nullptr;
  std::string message = std::string(looks_like_action ? "unknown action " : "unknown keyword ") + quoted(word.text);
  if (!best.empty()) message += "; did you mean '" + std::string(best) + "'?";
  fail_at(word.offset, message);
}

void ScriptParser::close(const std::vector<Token>& tokens) {
  if (!open_group_) fail_at(tokens[0].offset, "'end' without an open group or block");
  if (tokens.size() > 1) fail_at(tokens[1].offset, "unexpected " + quoted(tokens[1].text) + " after 'end'");
  if (open_block_)
    open_block_.reset();
  else
    open_group_.reset();
}

void ScriptParser::timed_block(const std::vector<Token>& tokens) {
  const Token& key = tokens[0];
  std::string keyword(key.text);
  if (!open_group_) fail_at(key.offset, "'" + keyword + "' blocks go inside a group");
  if (open_block_)
    fail_at(key.offset, "timed blocks do not nest; close the '" + std::string(block_keyword_) + "' block of line " +
                            std::to_string(open_block_->line + 1) + " with 'end' first");
  std::vector<Arg> args = parse_arguments(tokens, 1);
  TimedBlock block;
  block.at = location(key.offset);
  if (keyword == "at") {
    Number t = single_number("at", key, args, 1, 0);
    if (!(t.value >= 0) || std::isinf(t.value))
      fail_at(t.item->begin, "at: the time must be finite and >= 0, got " + number_text(t.value));
    block.start = block.end = t.value;
    block.once = true;
  } else {
    Number t0 = single_number("during", key, args, 2, 0);
    Number t1 = single_number("during", key, args, 2, 1);
    if (!(t0.value >= 0) || std::isinf(t0.value))
      fail_at(t0.item->begin, "during: the start time must be finite and >= 0, got " + number_text(t0.value));
    if (!(t1.value > t0.value))  // an open end is written "inf"
      fail_at(t1.item->begin, "during: the end time must be > the start time (" + number_text(t0.value) +
                                  "), got " + number_text(t1.value));
    block.start = t0.value;
    block.end = t1.value;
  }
  group().steps.push_back(std::move(block));
  open_block_ = Place{line_, key.offset};
  block_keyword_ = key.text;
}

void ScriptParser::action(const ActionInfo& info, const std::vector<Token>& tokens) {
  const Token& name = tokens[0];
  if (!open_group_)
    fail_at(name.offset, "action '" + std::string(info.name) + "' is outside a group; actions go between 'group NAME' and 'end'");
  if (group().pieces && (info.kind == ActionKind::Source || info.kind == ActionKind::Vertex))
    fail_at(name.offset, std::string(info.name) + ": the pieces group cannot make new particles");
  Binder b = binder();
  Bound bound = b.bind(info.name, info.params, parse_arguments(tokens, 1), name.offset, true);
  check_action(info, bound);
  if (b.pieces_offset() && !pieces_domain_) pieces_domain_ = Place{line_, *b.pieces_offset()};
  ActionCall call{info.kind, std::move(bound.values), location(name.offset)};
  if (open_block_)
    block().actions.push_back(std::move(call));
  else
    group().steps.push_back(std::move(call));
}

void ScriptParser::finish() {
  if (open_block_)
    throw ScriptError{open_block_->line, open_block_->offset,
                      "the '" + std::string(block_keyword_) + "' block has no 'end'"};
  if (open_group_)
    throw ScriptError{open_group_->line, open_group_->offset, "group '" + group().name + "' has no 'end'"};
  if (!globals_[kFrames] && !globals_[kDuration])
    throw ScriptError{0, 0, "the script sets neither 'frames' nor 'duration'; add e.g. 'duration 3'"};
  if (globals_[kDuration]) frames_from_duration();
  if (script_.groups.empty())
    throw ScriptError{0, 0, "the script has no group; add 'group NAME' ... 'end'"};
  if (scenery_line_ && !script_.contacts)
    throw ScriptError{scenery_line_->line, scenery_line_->offset,
                      "scenery is what pieces land on through contacts; add 'contacts 1'"};
  if (pieces_domain_) {
    bool has_pieces = false;
    for (const GroupSpec& g : script_.groups) has_pieces = has_pieces || g.pieces;
    if (!has_pieces)
      throw ScriptError{pieces_domain_->line, pieces_domain_->offset, "Pieces needs a 'group pieces' in the script"};
  }
}

}  // namespace shardkit::sim::detail
