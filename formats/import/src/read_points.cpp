#include "shardkit/io/read_points.h"

#include <charconv>
#include <cstring>

#include "readers.h"
#include "shardkit/guard.h"
#include "shardkit/value_range.h"

namespace shardkit::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

class PointText {
 public:
  PointText(const std::vector<std::uint8_t>& bytes, const std::string& name)
      : text_(reinterpret_cast<const char*>(bytes.data())), size_(bytes.size()), name_(name) {}

  Result<std::vector<Vec3>> read() {
    std::vector<Vec3> points;
    for (std::size_t line_start = 0, line = 1; line_start < size_; ++line) {
      const char* nl = static_cast<const char*>(std::memchr(text_ + line_start, '\n', size_ - line_start));
      const std::size_t line_end = nl ? static_cast<std::size_t>(nl - text_) : size_;
      Result<bool> got = read_line(line, line_start, line_end, points);
      if (!got) return got.error();
      line_start = line_end + 1;
    }
    if (points.empty()) return input_error(name_ + ": no seed points (want lines of \"x y z\")");
    return points;
  }

 private:
  Error at(std::size_t line, std::size_t column, const std::string& what) const {
    return input_error(name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  }

  Result<bool> read_line(std::size_t line, std::size_t begin, std::size_t end, std::vector<Vec3>& points) {
    double v[3];
    int count = 0;
    std::size_t i = begin;
    while (true) {
      while (i < end && is_space(text_[i])) ++i;
      if (i == end || text_[i] == '#') break;
      if (count == 3) return at(line, i - begin + 1, "more than three numbers on a line");
      const auto [ptr, ec] = std::from_chars(text_ + i, text_ + end, v[count]);
      if (ec == std::errc::result_out_of_range) return at(line, i - begin + 1, "a number beyond the double range");
      if (ec != std::errc() || (ptr < text_ + end && !is_space(*ptr) && *ptr != '#'))
        return at(line, i - begin + 1, "expected a number");
      i = static_cast<std::size_t>(ptr - text_);
      ++count;
    }
    if (count == 0) return false;
    if (count < 3) return at(line, i - begin + 1, "expected three numbers (x y z)");
    const Vec3 p{v[0], v[1], v[2]};
    if (const char* problem = position_problem(p)) return at(line, 1, std::string("the point ") + problem);
    points.push_back(p);
    return true;
  }

  const char* text_;
  std::size_t size_;
  const std::string& name_;
};

bool is_ply(const std::vector<std::uint8_t>& bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "ply", 3) == 0 && (bytes[3] == '\n' || bytes[3] == '\r');
}

Result<std::vector<Vec3>> read_points(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  if (!is_ply(bytes)) return PointText(bytes, name).read();
  Result<Model> cloud = detail::read_ply({bytes, name, ""});
  if (!cloud) return cloud.error();
  if (cloud->mesh.positions.empty()) return input_error(name + ": no seed points (the PLY has no vertices)");
  // read_model checks the vertices triangles use; here every vertex is a seed.
  for (std::size_t v = 0; v < cloud->mesh.positions.size(); ++v)
    if (const char* problem = position_problem(cloud->mesh.positions[v]))
      return input_error(name + ": vertex " + std::to_string(v) + " " + problem);
  return std::move(cloud->mesh.positions);
}

}  // namespace

Result<std::vector<Vec3>> read_seed_points(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  return guard(name, "reading the seed points", [&] { return read_points(bytes, name); });
}

}  // namespace shardkit::io
