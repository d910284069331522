#include "arg_reader.h"

namespace shardkit::sim::detail {
namespace {

bool has_type(const Value& v, ParamType type) {
  switch (type) {
    case ParamType::Number: return std::holds_alternative<double>(v);
    case ParamType::Vector: return std::holds_alternative<Vec3>(v);
    case ParamType::Flag: return std::holds_alternative<bool>(v);
    case ParamType::Domain: {
      const auto* d = std::get_if<std::vector<DomainSpec>>(&v);
      return d && !d->empty();
    }
  }
  return false;
}

const DomainSpec& no_domain() {
  static const DomainSpec none{DomainKind::Point, {Vec3{}}, {}, {}};
  return none;
}

}  // namespace

ArgReader::ArgReader(const char* owner, const std::vector<ParamSpec>& params, const std::vector<Value>& args)
    : owner_(owner), params_(params), args_(args), read_(params.size(), false) {
  // A longer list would leave values unread; a shorter one lacks some.
  if (args.size() != params.size())
    problem(std::to_string(args.size()) + " arguments for its " + std::to_string(params.size()) + " parameters");
}

ArgReader::ArgReader(const ActionCall& call)
    : ArgReader(action_info(call.kind).name, action_info(call.kind).params, call.args) {
  at_ = call.at;
}

ArgReader::ArgReader(const DomainSpec& spec)
    : ArgReader(domain_info(spec.kind).name, domain_info(spec.kind).params, spec.args) {
  at_ = spec.at;
}

void ArgReader::problem(std::string message) {
  if (problem_.empty()) problem_ = std::move(message);
}

const Value* ArgReader::find(std::string_view name, ParamType type) {
  std::size_t i = 0;
  while (i < params_.size() && name != params_[i].name) ++i;
  if (i == params_.size()) {
    problem("the engine reads '" + std::string(name) + "', which the catalogue does not list");
    return nullptr;
  }
  if (params_[i].type != type) {
    problem("the engine reads '" + std::string(name) + "' as another type than the catalogue's");
    return nullptr;
  }
  if (read_[i]) problem("the engine reads '" + std::string(name) + "' twice");
  read_[i] = true;
  if (i >= args_.size() || !has_type(args_[i], type)) {
    problem("argument '" + std::string(name) + "' is missing or of the wrong type");
    return nullptr;
  }
  return &args_[i];
}

double ArgReader::number(std::string_view name) {
  const Value* v = find(name, ParamType::Number);
  return v ? std::get<double>(*v) : 0.0;
}

Vec3 ArgReader::vector(std::string_view name) {
  const Value* v = find(name, ParamType::Vector);
  return v ? std::get<Vec3>(*v) : Vec3{};
}

bool ArgReader::flag(std::string_view name) {
  const Value* v = find(name, ParamType::Flag);
  return v ? std::get<bool>(*v) : false;
}

const DomainSpec& ArgReader::domain(std::string_view name) {
  const Value* v = find(name, ParamType::Domain);
  return v ? std::get<std::vector<DomainSpec>>(*v).front() : no_domain();
}

Status ArgReader::finish() const {
  std::string what = problem_;
  for (std::size_t i = 0; what.empty() && i < params_.size(); ++i)
    if (!read_[i]) what = "the engine never reads parameter '" + std::string(params_[i].name) + "'";
  if (what.empty()) return {};
  return internal_error(
      located(at_, std::string(owner_) + ": " + what + " (the engine and libsim/src/catalogue.cpp disagree)"));
}

}  // namespace shardkit::sim::detail
