// The settings statements: the globals, the `group` line and `source`.
#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "check_ranges.h"
#include "script_parser.h"
#include "suggest.h"

namespace shardkit::sim::detail {
namespace {

// The `source` keys, in SourceState's order.
const std::vector<ParamSpec>& source_params() {
  static const std::vector<ParamSpec> params = {
      {"velocity", ParamType::Domain}, {"rot_velocity", ParamType::Domain}, {"up", ParamType::Domain},
      {"color", ParamType::Vector},    {"alpha", ParamType::Number},        {"size", ParamType::Number},
      {"age", ParamType::Number},      {"mass", ParamType::Number},
  };
  return params;
}

void set_source(SourceState& state, std::size_t key, const Value& value) {
  auto domain = [&] { return std::get<std::vector<DomainSpec>>(value).front(); };
  auto number = [&] { return std::get<double>(value); };
  switch (key) {
    case 0: state.velocity = domain(); break;
    case 1: state.rot_velocity = domain(); break;
    case 2: state.up = domain(); break;
    case 3: state.color = std::get<Vec3>(value); break;
    case 4: state.alpha = number(); break;
    case 5: state.size = number(); break;
    case 6: state.age = number(); break;
    default: state.mass = number(); break;
  }
}

SourceState default_source() {
  SourceState s;
  s.velocity = DomainSpec{DomainKind::Point, {Vec3{0, 0, 0}}, {}, {}};
  s.rot_velocity = DomainSpec{DomainKind::Point, {Vec3{0, 0, 0}}, {}, {}};
  s.up = DomainSpec{DomainKind::Point, {Vec3{0, 1, 0}}, {}, {}};
  return s;
}

// A number, or the word inf (infinity) as +inf, which a range check then refuses or
// takes; false for anything else.
bool number_or_infinity(const Item& item, double& value) {
  const bool infinite = is_infinity_word(item);
  if (item.kind != ItemKind::Number && !infinite) return false;
  value = infinite ? HUGE_VAL : item.number;
  return true;
}

bool all_digits(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

ScriptParser::Number ScriptParser::single_number(std::string_view keyword, const Token& key,
                                                 const std::vector<Arg>& args, std::size_t count, std::size_t index) {
  std::string what = std::string(keyword) + (count == 1 ? " takes one number" : " takes two numbers");
  if (args.size() <= index) fail_at(key.offset, what);
  const Arg& arg = args[index];
  if (arg.named()) fail_at(arg.name_offset, what + ", written without a name");
  double value = 0;
  if (!number_or_infinity(arg.value, value))
    fail_at(arg.value.begin, std::string(keyword) + " expects a number, got " + binder().describe(arg.value));
  if (args.size() > count) {
    const Arg& extra = args[count];
    fail_at(extra.named() ? extra.name_offset : extra.value.begin, what);
  }
  return {value, &arg.value};
}

std::uint64_t ScriptParser::whole_number(std::string_view what, const Item& item, std::uint64_t low,
                                         std::uint64_t high) {
  std::string_view text = lines_[line_].substr(item.begin, item.end - item.begin);
  std::uint64_t value = 0;
  bool ok = item.kind == ItemKind::Number && all_digits(text);
  if (ok) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    ok = ec == std::errc() && end == text.data() + text.size() && value >= low && value <= high;
  }
  if (!ok)
    fail_at(item.begin, std::string(what) + " must be a whole number from " + std::to_string(low) + " to " +
                            std::to_string(high) + ", got " + shortened(text));
  return value;
}

void ScriptParser::global(Global which, const std::vector<Token>& tokens) {
  const Token& key = tokens[0];
  std::string name(key.text);
  if (open_group_) fail_at(key.offset, "'" + name + "' is a script setting; put it outside groups");
  if (globals_[which])
    fail_at(key.offset, name + " is already set on line " + std::to_string(globals_[which]->line + 1));
  Global other = which == kFrames ? kDuration : kFrames;
  if ((which == kFrames || which == kDuration) && globals_[other])
    fail_at(key.offset, "frames and duration are both set (the other on line " +
                            std::to_string(globals_[other]->line + 1) + "); keep one");
  std::vector<Arg> args = parse_arguments(tokens, 1);
  if (which == kContacts) return contacts(key, args);
  Number number = single_number(name, key, args, 1, 0);
  const Item& item = *number.item;
  globals_[which] = Place{line_, item.begin};
  double x = number.value;
  switch (which) {
    case kFps:
    case kDuration:
      if (!(x > 0) || std::isinf(x)) fail_at(item.begin, name + " must be finite and > 0, got " + number_text(x));
      (which == kFps ? script_.fps : duration_) = x;
      break;
    case kFrames: script_.frames = static_cast<int>(whole_number(name, item, 1, kMaxFrames)); break;
    case kSubsteps: script_.substeps = static_cast<int>(whole_number(name, item, 1, kMaxSubsteps)); break;
    default: script_.seed = whole_number(name, item, 0, UINT64_MAX); break;
  }
}

// `contacts 0|1 [friction=F] [restitution=R] [sleep=0|1] [glue=S] [crush=C]`.
void ScriptParser::contacts(const Token& key, const std::vector<Arg>& args) {
  const char* usage = "contacts takes 0 or 1, then friction=, restitution=, sleep=, glue= or crush= settings";
  if (args.empty() || args[0].named()) fail_at(args.empty() ? key.offset : args[0].name_offset, usage);
  globals_[kContacts] = Place{line_, args[0].value.begin};
  script_.contacts = whole_number("contacts", args[0].value, 0, 1) == 1;
  const std::vector<std::string_view> names = {"friction", "restitution", "sleep", "glue", "crush"};
  std::array<bool, 5> seen{};
  ContactOptions& o = script_.contact;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const Arg& arg = args[i];
    if (!arg.named()) fail_at(arg.value.begin, usage);
    std::size_t k = 0;
    while (k < names.size() && arg.name != names[k]) ++k;
    if (k == names.size())
      fail_at(arg.name_offset, "contacts: unknown setting " + quoted(arg.name) + did_you_mean(arg.name, names));
    if (seen[k]) fail_at(arg.name_offset, "contacts: " + std::string(names[k]) + " is given twice");
    seen[k] = true;
    const std::string what = "contacts: " + std::string(names[k]);
    if (k == 2) {
      o.sleeping = whole_number(what, arg.value, 0, 1) == 1;
      continue;
    }
    double x = 0;
    if (!number_or_infinity(arg.value, x))
      fail_at(arg.value.begin, what + " expects a number, got " + binder().describe(arg.value));
    const bool unit = k == 1;  // restitution is a fraction of the approach speed kept
    if (!(x >= 0) || std::isinf(x) || (unit && x > 1))
      fail_at(arg.value.begin, what + (unit ? " must be from 0 to 1, got " : " must be finite and >= 0, got ") +
                                   number_text(x));
    (k == 0 ? o.friction : k == 1 ? o.restitution : k == 3 ? o.glue : o.crush) = x;
  }
}

// `scenery FILE`: the rest of the line names the file (in double quotes when it has
// spaces or '#'); its reading is the front-end's.
void ScriptParser::scenery(std::size_t keyword_end) {
  if (open_group_) fail_at(keyword_end - 7, "'scenery' is a script setting; put it outside groups");
  std::string_view line = lines_[line_];
  std::size_t i = keyword_end;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  const std::size_t begin = i;
  std::string path;
  std::size_t end = i;
  if (i < line.size() && line[i] == '"') {
    end = line.find('"', i + 1);
    if (end == std::string_view::npos) fail_at(i, "scenery: the file name's closing '\"' is missing");
    path = std::string(line.substr(i + 1, end - i - 1));
    ++end;
  } else {
    end = std::min(line.find('#', i), line.size());
    std::string_view name = line.substr(i, end - i);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
    path = std::string(name);
    end = i + name.size();
  }
  if (path.empty()) fail_at(begin, "scenery needs a file, e.g. 'scenery floor.glb'");
  std::size_t rest = end;
  while (rest < line.size() && (line[rest] == ' ' || line[rest] == '\t')) ++rest;
  if (rest < line.size() && line[rest] != '#') fail_at(rest, "scenery takes one file; put each on its own line");
  script_.scenery.push_back({path, location(begin)});
  if (!scenery_line_) scenery_line_ = Place{line_, keyword_end - 7};
}

void ScriptParser::frames_from_duration() {
  // Rounded to the nearest frame, halves up, so 3 s at 30 fps is 90 frames however
  // 3.0 * 30 rounds.
  double frames = std::floor(duration_ * script_.fps + 0.5);
  const Place& at = *globals_[kDuration];
  std::string what = "duration " + number_text(duration_) + " at " + number_text(script_.fps) + " fps gives ";
  if (frames < 1) throw ScriptError{at.line, at.offset, what + "0 frames; at least 1 is needed"};
  if (frames > kMaxFrames)
    throw ScriptError{at.line, at.offset, what + "more than " + std::to_string(kMaxFrames) + " frames"};
  script_.frames = static_cast<int>(frames);
}

void ScriptParser::open_group(const std::vector<Token>& tokens) {
  const Token& key = tokens[0];
  if (open_group_)
    fail_at(key.offset, "groups do not nest; close group '" + group().name + "' of line " +
                            std::to_string(open_group_->line + 1) + " with 'end' first");
  std::vector<Arg> args = parse_arguments(tokens, 1);
  if (args.empty() || args[0].named())
    fail_at(args.empty() ? key.offset : args[0].name_offset, "group needs a name, e.g. 'group smoke capacity=1000'");
  const Item& name = args[0].value;
  if (name.kind != ItemKind::Word)
    fail_at(name.begin, "a group name is a word ([A-Za-z_][A-Za-z0-9_]*), got " + binder().describe(name));
  auto [seen, fresh] = group_lines_.emplace(std::string(name.word), static_cast<int>(line_ + 1));
  if (!fresh)
    fail_at(name.begin, "group '" + seen->first + "' is already defined on line " + std::to_string(seen->second));
  GroupSpec g;
  g.name = std::string(name.word);
  g.pieces = g.name == "pieces";
  g.capacity = g.pieces ? 0 : kDefaultCapacity;
  g.source = default_source();
  g.at = location(key.offset);
  bool capacity_set = false;
  for (std::size_t i = 1; i < args.size(); ++i) group_setting(g, args[i], capacity_set);
  script_.groups.push_back(std::move(g));
  open_group_ = Place{line_, key.offset};
  source_lines_.fill(0);
}

void ScriptParser::group_setting(GroupSpec& g, const Arg& arg, bool& capacity_set) {
  if (!arg.named())
    fail_at(arg.value.begin, "group: only capacity=N may follow the name, got " + binder().describe(arg.value));
  if (arg.name != "capacity")
    fail_at(arg.name_offset, "group: unknown setting " + quoted(arg.name) + did_you_mean(arg.name, {"capacity"}));
  if (g.pieces)
    fail_at(arg.name_offset, "group pieces takes no capacity: it holds one particle per part");
  if (capacity_set) fail_at(arg.name_offset, "group: capacity is given twice");
  capacity_set = true;
  g.capacity = static_cast<std::size_t>(whole_number("capacity", arg.value, 1, kMaxCapacity));
}

std::size_t ScriptParser::named_setting(std::string_view owner, const Arg& arg, const std::vector<ParamSpec>& params,
                                        const std::string& unnamed) {
  if (!arg.named()) fail_at(arg.value.begin, unnamed);
  std::size_t k = 0;
  while (k < params.size() && arg.name != params[k].name) ++k;
  if (k < params.size()) return k;
  std::vector<std::string_view> names;
  for (const ParamSpec& p : params) names.push_back(p.name);
  fail_at(arg.name_offset, std::string(owner) + ": unknown setting " + quoted(arg.name) + did_you_mean(arg.name, names));
}

// `camera NAME key=value...` (script.h, CameraSpec).
void ScriptParser::camera(const std::vector<Token>& tokens) {
  const Token& key = tokens[0];
  if (open_group_) fail_at(key.offset, "'camera' is a script setting; put it outside groups");
  std::vector<Arg> args = parse_arguments(tokens, 1);
  if (args.empty() || args[0].named() || args[0].value.kind != ItemKind::Word)
    fail_at(args.empty() ? key.offset : args[0].named() ? args[0].name_offset : args[0].value.begin,
            "camera needs a name, e.g. 'camera shot eye=(0, 2, 10) target=(0, 0, 0)'");
  CameraSpec c;
  c.name = std::string(args[0].value.word);
  c.at = location(key.offset);
  for (const CameraSpec& other : script_.cameras)
    if (other.name == c.name)
      fail_at(args[0].value.begin, "camera '" + c.name + "' is already defined on line " + std::to_string(other.at.line));
  static const std::vector<ParamSpec> params = {
      {"eye", ParamType::Vector},    {"target", ParamType::Vector}, {"up", ParamType::Vector},
      {"fov", ParamType::Number},    {"near", ParamType::Number},   {"far", ParamType::Number},
      {"velocity", ParamType::Vector}};
  std::array<bool, 7> seen{};
  Binder b = binder();
  for (std::size_t i = 1; i < args.size(); ++i) {
    const Arg& arg = args[i];
    const std::size_t k = named_setting("camera", arg, params,
                                        "camera takes name=value settings after its name (eye, target, up, fov, "
                                        "near, far, velocity)");
    if (seen[k]) fail_at(arg.name_offset, "camera: " + std::string(params[k].name) + " is given twice");
    seen[k] = true;
    const Value value = b.convert("camera", params[k], arg.value, true, false);
    const std::string what = "camera: " + std::string(params[k].name);
    if (const Vec3* v = std::get_if<Vec3>(&value)) {
      if (!is_finite(*v)) fail_at(arg.value.begin, what + " must be finite");
      (k == 0 ? c.eye : k == 1 ? c.target : k == 2 ? c.up : c.velocity) = *v;
      continue;
    }
    const double x = std::get<double>(value);
    if (k == 3 && !(x > 0 && x < 180)) fail_at(arg.value.begin, what + " must be between 0 and 180 degrees, got " + number_text(x));
    if (k != 3 && (!(x > 0) || std::isinf(x))) fail_at(arg.value.begin, what + " must be finite and > 0, got " + number_text(x));
    (k == 3 ? c.fov_degrees : k == 4 ? c.znear : c.zfar) = x;
  }
  if (!seen[0] || !seen[1]) fail_at(key.offset, "camera '" + c.name + "' needs eye= and target=");
  if (length(c.target - c.eye) == 0) fail_at(key.offset, "camera '" + c.name + "': eye and target are the same point");
  if (length(cross(c.target - c.eye, c.up)) < 1e-12 * length(c.target - c.eye) * length(c.up))
    fail_at(key.offset, "camera '" + c.name + "': up is parallel to the view direction (or 0)");
  if (!(c.zfar > c.znear)) fail_at(key.offset, "camera '" + c.name + "': far must be beyond near");
  script_.cameras.push_back(std::move(c));
}

void ScriptParser::source(const std::vector<Token>& tokens) {
  const Token& key = tokens[0];
  if (!open_group_) fail_at(key.offset, "'source' goes inside a group");
  if (open_block_) fail_at(key.offset, "'source' sets the whole group; put it outside the timed block");
  if (group().pieces)
    fail_at(key.offset, "source is not allowed in group pieces: pieces start from their parts");
  std::vector<Arg> args = parse_arguments(tokens, 1);
  if (args.empty()) fail_at(key.offset, "source needs settings, e.g. 'source velocity=(0, 1, 0) size=0.1'");
  const std::vector<ParamSpec>& params = source_params();
  Binder b = binder();
  for (const Arg& arg : args) {
    const std::size_t k = named_setting("source", arg, params,
                                        "source takes name=value settings only (velocity, rot_velocity, up, color, "
                                        "alpha, size, age, mass)");
    if (source_lines_[k])
      fail_at(arg.name_offset, "source: " + std::string(params[k].name) + " is already set on line " +
                                   std::to_string(source_lines_[k]));
    source_lines_[k] = line_ + 1;
    Value value = b.convert("source", params[k], arg.value, true, false, true);
    check_source_setting(params[k], value, arg.value.begin);
    set_source(group().source, k, value);
  }
}

}  // namespace shardkit::sim::detail
