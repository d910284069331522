// Command-line pieces every tool shares: typed value parsers with one-line errors
// that name the option, and a cursor over argv that understands `--opt value` and
// `--opt=value`.
#pragma once

#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::cli {

Result<double> parse_number(const std::string& text, const std::string& what);
Result<double> parse_positive(const std::string& text, const std::string& what);
Result<double> parse_non_negative(const std::string& text, const std::string& what);
// count comma-separated numbers, e.g. "1,0,0,-0.5".
Result<std::vector<double>> parse_list(const std::string& text, std::size_t count, const std::string& what);
Result<std::array<double, 3>> parse_colour(const std::string& text, const std::string& what);
Result<std::string> parse_name(const std::string& text, const std::string& what);

template <class T>
Result<T> parse_unsigned(const std::string& text, const std::string& what) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return input_error(what + ": '" + text + "' is not a non-negative integer");
  return value;
}

// Moves a parsed value into its setting, or passes the parse error on.
template <class T>
Status store(Result<T> parsed, T& target) {
  if (!parsed) return parsed.error();
  target = std::move(*parsed);
  return {};
}

// Walks the arguments; `--name=value` is split into the option and its value.
class ArgumentCursor {
 public:
  ArgumentCursor(const std::vector<std::string>& args, std::string tool) : args_(args), tool_(std::move(tool)) {}

  bool next();                         // false at the end
  const std::string& option() const { return option_; }
  Result<std::string> value();         // the option's value (inline or the next argument)
  // Reads the value and hands it to parse_and_store (a Status(const std::string&)).
  template <class F>
  Status take(F&& parse_and_store) {
    Result<std::string> v = value();
    return v ? parse_and_store(*v) : Status(v.error());
  }
  Status take_text(std::string& target) {
    return take([&](const std::string& v) { return store(Result<std::string>(v), target); });
  }
  // Appends the current option and the value it took to `options`, as `--opt value`
  // whichever way it was written, so both spellings record the same bytes.
  void record_into(std::vector<std::string>& options) const;

 private:
  const std::vector<std::string>& args_;
  std::string tool_;
  std::size_t i_ = 0;
  std::string option_, inline_value_;
  bool has_inline_ = false;
  std::optional<std::string> taken_;  // the value the current option took, if any
};

// What `TOOL --version` prints: the version, the build flags that shape the bits of
// the output, and `determinism`, what the tool promises about them.
std::string version_text(const std::string& tool, const std::string& determinism);

// A name a glTF writer accepts: .glb or .gltf (any case), or "-" for standard output.
bool is_gltf_path(const std::string& path);

// A file's name without its folders ("-" stays "-"): what provenance records.
std::string file_name_only(const std::string& path);
// An input as messages name it: the path as given, standard input as <stdin>.
std::string display_name(const std::string& path);

}  // namespace shardkit::cli
