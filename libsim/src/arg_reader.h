// Reading an ActionCall's or DomainSpec's arguments by their catalogue names. The
// catalogue (catalogue.cpp) is the one table of names, order and defaults; the
// engine never counts positions, so reordering that table cannot silently feed a
// value to the wrong parameter. A name the entry lacks, a type that differs from
// it, an argument count that differs, or an argument nobody read means the engine
// and the catalogue disagree: an internal error, reported by finish().
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "catalogue.h"
#include "shardkit/result.h"

namespace shardkit::sim::detail {

class ArgReader {
 public:
  // owner: the action's or domain's name, for messages. Both vectors must outlive the reader.
  ArgReader(const char* owner, const std::vector<ParamSpec>& params, const std::vector<Value>& args);
  explicit ArgReader(const ActionCall& call);
  explicit ArgReader(const DomainSpec& spec);

  // Each returns a zero value after a problem; finish() reports the first one.
  [[nodiscard]] double number(std::string_view name);
  [[nodiscard]] Vec3 vector(std::string_view name);
  [[nodiscard]] bool flag(std::string_view name);
  [[nodiscard]] const DomainSpec& domain(std::string_view name);

  // Internal error: the first problem, else a parameter never read. Ok otherwise.
  [[nodiscard]] Status finish() const;

 private:
  const Value* find(std::string_view name, ParamType type);
  void problem(std::string message);

  const char* owner_;
  SourceLocation at_;  // of the call or domain, for the message
  const std::vector<ParamSpec>& params_;
  const std::vector<Value>& args_;
  std::vector<bool> read_;
  std::string problem_;
};

}  // namespace shardkit::sim::detail
