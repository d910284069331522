#include "arguments.h"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "shardkit/build_info.h"
#include "shardkit/text.h"

namespace shardkit::cli {

Result<double> parse_number(const std::string& text, const std::string& what) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    return input_error(what + ": '" + text + "' is not a finite number");
  return value;
}

Result<double> parse_positive(const std::string& text, const std::string& what) {
  Result<double> v = parse_number(text, what);
  if (v && !(*v > 0)) return input_error(what + ": must be greater than 0, got " + text);
  return v;
}

Result<double> parse_non_negative(const std::string& text, const std::string& what) {
  Result<double> v = parse_number(text, what);
  if (v && !(*v >= 0)) return input_error(what + ": must be 0 or more, got " + text);
  return v;
}

Result<std::vector<double>> parse_list(const std::string& text, std::size_t count, const std::string& what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    Result<double> v = parse_number(item, what);
    if (!v) return v.error();
    values.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count)
    return input_error(what + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  return values;
}

Result<std::array<double, 3>> parse_colour(const std::string& text, const std::string& what) {
  Result<std::vector<double>> c = parse_list(text, 3, what);
  if (!c) return c.error();
  for (double x : *c)
    if (x < 0 || x > 1) return input_error(what + ": components must be in 0..1, got " + text);
  return std::array<double, 3>{(*c)[0], (*c)[1], (*c)[2]};
}

Result<std::string> parse_name(const std::string& text, const std::string& what) {
  if (text.empty()) return input_error(what + ": the name is empty");
  return text;
}

bool ArgumentCursor::next() {
  if (i_ >= args_.size()) return false;
  option_ = args_[i_++];
  has_inline_ = false;
  taken_.reset();
  if (option_.rfind("--", 0) == 0 && option_.find('=') != std::string::npos) {
    inline_value_ = option_.substr(option_.find('=') + 1);
    option_ = option_.substr(0, option_.find('='));
    has_inline_ = true;
  }
  return true;
}

Result<std::string> ArgumentCursor::value() {
  if (has_inline_) return *(taken_ = inline_value_);
  if (i_ >= args_.size()) return input_error(option_ + " needs a value (see " + tool_ + " --help)");
  return *(taken_ = args_[i_++]);
}

void ArgumentCursor::record_into(std::vector<std::string>& options) const {
  options.push_back(option_);
  if (taken_) options.push_back(*taken_);
}

bool is_gltf_path(const std::string& path) {
  return path == "-" || ends_with_ignoring_case(path, ".glb") || ends_with_ignoring_case(path, ".gltf");
}

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string file_name_only(const std::string& path) {
  if (path == "-") return path;
  return std::filesystem::path(path).filename().string();
}

std::string version_text(const std::string& tool, const std::string& determinism) {
  return tool + " (shardkit) " + kVersion + "\nbuild: " + kBuildType + ", " + kCompiler + ", " + kDeterminismFlags +
         ", " + determinism + "\n";
}

}  // namespace shardkit::cli
