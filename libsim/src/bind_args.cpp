#include "bind_args.h"

#include <cmath>
#include <string>

#include "check_ranges.h"
#include "script_error.h"
#include "suggest.h"

namespace shardkit::sim::detail {

bool is_infinity_word(const Item& item) {
  return item.kind == ItemKind::Word && (item.word == "inf" || item.word == "infinity");
}

namespace {

const char* expected(ParamType type) {
  switch (type) {
    case ParamType::Number: return "a number";
    case ParamType::Vector: return "a vector (x, y, z)";
    case ParamType::Flag: return "a flag (true or false)";
    case ParamType::Domain: return "a domain";
  }
  return "?";
}

bool is_word(const Item& item, std::string_view word) { return item.kind == ItemKind::Word && item.word == word; }
bool is_flag_word(const Item& item) { return is_word(item, "true") || is_word(item, "false"); }
bool is_domain_item(const Item& item) {
  return item.kind == ItemKind::Call || (item.kind == ItemKind::Word && !is_flag_word(item) && !is_infinity_word(item));
}
bool is_bare_number(const Arg& arg) { return !arg.named() && arg.value.kind == ItemKind::Number; }

// The largest magnitude a script's number may have. Particles are float32 and the
// engine squares distances and multiplies by dt: beyond 1e18 a finite value can still
// overflow to inf on the way to the output, which would then be blamed on the output
// file. No sane scene is larger (1e18 m is about 100 light years).
constexpr double kMaxMagnitude = 1e18;

// Fails at `offset` when a finite value is too large to simulate.
void check_magnitude(std::size_t offset, const std::string& what, double value) {
  if (std::isfinite(value) && std::fabs(value) > kMaxMagnitude)
    fail_at(offset, what + " must be within -1e18 to 1e18, got " + number_text(value));
}
void check_magnitude(std::size_t offset, const std::string& what, Vec3 v) {
  for (int k = 0; k < 3; ++k) check_magnitude(offset, what, v[k]);
}

bool default_is_infinite(const ParamSpec& param) {
  const double* d = std::get_if<double>(&param.default_value);
  return param.has_default && d && std::isinf(*d);
}

std::string parameter_list(const std::vector<ParamSpec>& params) {
  std::string list;
  for (const ParamSpec& p : params) list += (list.empty() ? "" : ", ") + std::string(p.name);
  return list;
}

std::vector<std::string_view> parameter_names(const std::vector<ParamSpec>& params) {
  std::vector<std::string_view> names;
  for (const ParamSpec& p : params) names.push_back(p.name);
  return names;
}

std::vector<std::string_view> domain_names() {
  std::vector<std::string_view> names;
  for (const DomainInfo& d : domain_catalogue()) names.push_back(d.name);
  return names;
}

std::string prefix(std::string_view owner) { return std::string(owner) + ": "; }

}  // namespace

SourceLocation Binder::location(std::size_t offset) const {
  return {line_start_.file, line_start_.line, column_of(line_, offset)};
}

std::string Binder::describe(const Item& item) const {
  switch (item.kind) {
    case ItemKind::Number: return "the number " + shortened(text(item));
    case ItemKind::Vector: return "the vector " + shortened(text(item));
    case ItemKind::Word:
      if (is_flag_word(item)) return "the flag " + std::string(item.word);
      if (is_infinity_word(item)) return "the number " + std::string(item.word);
      return "the word " + quoted(item.word);
    case ItemKind::Call: return "the domain " + shortened(item.word) + "(...)";
  }
  return "?";
}

Value Binder::convert(std::string_view owner, const ParamSpec& param, const Item& item, bool named, bool pieces_ok,
                      bool point_ok) {
  auto type_error = [&](std::string hint = {}) {
    fail_at(item.begin, prefix(owner) + "parameter '" + param.name + "' expects " + expected(param.type) + ", got " +
                            describe(item) + hint);
  };
  switch (param.type) {
    case ParamType::Number: {
      double value = 0;
      if (item.kind == ItemKind::Number)
        value = item.number;
      else if (is_infinity_word(item))
        value = HUGE_VAL;
      else
        type_error();
      // inf only means "no limit", so only limits that default to none may be inf.
      if (!std::isfinite(value) && !default_is_infinite(param))
        fail_at(item.begin, prefix(owner) + param.name + " must be finite, got " + number_text(value));
      check_magnitude(item.begin, prefix(owner) + param.name, value);
      return value;
    }
    case ParamType::Vector:
      if (item.kind != ItemKind::Vector)
        type_error(named && item.kind == ItemKind::Number
                       ? "; a named vector needs parentheses: " + std::string(param.name) + "=(x, y, z)"
                       : "");
      if (!is_finite(item.vector)) fail_at(item.begin, prefix(owner) + param.name + " must be finite, got " + shortened(text(item)));
      check_magnitude(item.begin, prefix(owner) + param.name, item.vector);
      return item.vector;
    case ParamType::Flag:
      if (is_flag_word(item)) return item.word == "true";
      if (item.kind == ItemKind::Number && (item.number == 0 || item.number == 1)) return item.number == 1;
      type_error();
      break;
    case ParamType::Domain:
      if (point_ok && item.kind == ItemKind::Vector) {
        if (!is_finite(item.vector)) fail_at(item.begin, prefix(owner) + param.name + " must be finite");
        check_magnitude(item.begin, prefix(owner) + param.name, item.vector);
        DomainSpec point{DomainKind::Point, {item.vector}, {}, location(item.begin)};
        return std::vector<DomainSpec>{point};
      }
      if (!is_domain_item(item)) type_error();
      return std::vector<DomainSpec>{domain(item, pieces_ok)};
  }
  return 0.0;
}

Bound Binder::bind(std::string_view owner, const std::vector<ParamSpec>& params, const std::vector<Arg>& args,
                   std::size_t owner_offset, bool pieces_ok) {
  std::vector<std::optional<Value>> values(params.size());
  Bound bound;
  bound.offsets.assign(params.size(), owner_offset);
  std::size_t i = 0, p = 0;
  for (; i < args.size() && !args[i].named(); ++p) {
    const Item& item = args[i].value;
    if (p >= params.size())
      fail_at(item.begin, prefix(owner) + "too many arguments; its parameters are " +
                              (params.empty() ? std::string("none") : parameter_list(params)));
    bound.offsets[p] = item.begin;
    if (params[p].type == ParamType::Vector && item.kind == ItemKind::Number) {
      // A bare vector "x y z": three positional numbers in a row.
      if (i + 2 >= args.size() || !is_bare_number(args[i + 1]) || !is_bare_number(args[i + 2]))
        convert(owner, params[p], item, false, pieces_ok);  // reports the type error
      Vec3 v{item.number, args[i + 1].value.number, args[i + 2].value.number};
      if (!is_finite(v)) fail_at(item.begin, prefix(owner) + params[p].name + " must be finite");
      check_magnitude(item.begin, prefix(owner) + params[p].name, v);
      values[p] = v;
      i += 3;
    } else {
      values[p] = convert(owner, params[p], item, false, pieces_ok);
      i += 1;
    }
  }
  for (; i < args.size(); ++i) {
    const Arg& arg = args[i];
    if (!arg.named())
      fail_at(arg.value.begin, prefix(owner) + "a positional argument cannot follow named ones");
    std::size_t k = 0;
    while (k < params.size() && arg.name != params[k].name) ++k;
    if (k == params.size())
      fail_at(arg.name_offset, prefix(owner) + "unknown parameter " + quoted(arg.name) +
                                   did_you_mean(arg.name, parameter_names(params)));
    if (values[k])
      fail_at(arg.name_offset, prefix(owner) + "parameter '" + params[k].name + "' is given twice");
    bound.offsets[k] = arg.name_offset;
    values[k] = convert(owner, params[k], arg.value, true, pieces_ok);
  }
  for (std::size_t k = 0; k < params.size(); ++k) {
    if (!values[k] && !params[k].has_default)
      fail_at(owner_offset, prefix(owner) + "missing parameter '" + params[k].name + "'");
    bound.values.push_back(values[k] ? *values[k] : params[k].default_value);
  }
  return bound;
}

DomainSpec Binder::domain(const Item& item, bool pieces_ok) {
  const DomainInfo* info = find_domain(item.word);
  if (!info)
    fail_at(item.begin, "unknown domain " + quoted(item.word) + did_you_mean(item.word, domain_names()));
  if (info->kind == DomainKind::Union) return union_of(item, pieces_ok);
  if (info->kind == DomainKind::Pieces) {
    if (!pieces_ok) fail_at(item.begin, "Pieces is a place on the pieces' surfaces; it cannot be used here");
    if (!pieces_offset_) pieces_offset_ = item.begin;
  }
  Bound bound = bind(info->name, info->params, item.args, item.begin, false);
  check_domain(*info, bound);
  return DomainSpec{info->kind, std::move(bound.values), {}, location(item.begin)};
}

DomainSpec Binder::union_of(const Item& item, bool pieces_ok) {
  DomainSpec spec{DomainKind::Union, {}, {}, location(item.begin)};
  for (const Arg& arg : item.args) {
    if (arg.named()) fail_at(arg.name_offset, "Union: members are domains without names");
    if (!is_domain_item(arg.value))
      fail_at(arg.value.begin, "Union: members must be domains, got " + describe(arg.value));
    spec.members.push_back(domain(arg.value, pieces_ok));
  }
  if (spec.members.empty()) fail_at(item.begin, "Union: needs at least one domain");
  return spec;
}

}  // namespace shardkit::sim::detail
