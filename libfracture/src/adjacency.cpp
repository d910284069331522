#include "adjacency.h"

#include <algorithm>
#include <cmath>

#include "cap_loops.h"

namespace shardkit::fracture::detail {
namespace {

struct CapTriangle {
  std::uint32_t group, part;
  bool along;  // faces along the group plane's normal
  std::array<Vec3, 3> corners;
};

double twice_area_2d(const Vec2& a, const Vec2& b, const Vec2& c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool holds(const std::array<Vec2, 3>& t, const Vec2& p) {
  const double d0 = twice_area_2d(t[0], t[1], p), d1 = twice_area_2d(t[1], t[2], p), d2 = twice_area_2d(t[2], t[0], p);
  return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
}

// A uniform grid over the opposite-facing triangles of one plane, for centroid lookups.
class TriangleGrid {
 public:
  explicit TriangleGrid(std::vector<std::pair<std::uint32_t, std::array<Vec2, 3>>> triangles)
      : triangles_(std::move(triangles)) {
    lo_ = hi_ = triangles_.empty() ? Vec2{} : triangles_[0].second[0];
    for (const auto& [part, t] : triangles_)
      for (const Vec2& p : t) lo_ = {std::min(lo_.x, p.x), std::min(lo_.y, p.y)}, hi_ = {std::max(hi_.x, p.x), std::max(hi_.y, p.y)};
    side_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(triangles_.size()))));
    cells_.resize(side_ * side_);
    for (std::uint32_t k = 0; k < triangles_.size(); ++k) {
      const auto& t = triangles_[k].second;
      const Vec2 a{std::min({t[0].x, t[1].x, t[2].x}), std::min({t[0].y, t[1].y, t[2].y})};
      const Vec2 b{std::max({t[0].x, t[1].x, t[2].x}), std::max({t[0].y, t[1].y, t[2].y})};
      for (std::size_t y = cell(a.y, lo_.y, hi_.y); y <= cell(b.y, lo_.y, hi_.y); ++y)
        for (std::size_t x = cell(a.x, lo_.x, hi_.x); x <= cell(b.x, lo_.x, hi_.x); ++x) cells_[y * side_ + x].push_back(k);
    }
  }

  // The part of the first triangle (in input order) holding p, other than `not_part`.
  std::int64_t part_at(const Vec2& p, std::uint32_t not_part) const {
    if (triangles_.empty() || p.x < lo_.x || p.y < lo_.y || p.x > hi_.x || p.y > hi_.y) return -1;
    for (std::uint32_t k : cells_[cell(p.y, lo_.y, hi_.y) * side_ + cell(p.x, lo_.x, hi_.x)])
      if (triangles_[k].first != not_part && holds(triangles_[k].second, p)) return triangles_[k].first;
    return -1;
  }

 private:
  std::size_t cell(double v, double lo, double hi) const {
    if (!(hi > lo)) return 0;
    const double f = (v - lo) / (hi - lo) * static_cast<double>(side_);
    return std::min(side_ - 1, static_cast<std::size_t>(std::max(0.0, f)));
  }
  std::vector<std::pair<std::uint32_t, std::array<Vec2, 3>>> triangles_;
  Vec2 lo_, hi_;
  std::size_t side_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace

std::vector<std::map<std::uint32_t, double>> shared_cap_areas(const std::vector<WorkMesh>& parts, std::uint32_t cap_base,
                                                              const CapGroups& groups, const std::vector<char>& include) {
  std::vector<CapTriangle> caps;
  for (std::uint32_t p = 0; p < parts.size(); ++p) {
    if (!include[p]) continue;
    const WorkMesh& m = parts[p];
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.materials[t] < cap_base) continue;
      const std::uint32_t g = groups.group_of_material[p][m.materials[t] - cap_base];
      const Plane& plane = groups.group_planes[g];
      std::array<Vec3, 3> c{m.positions[m.triangles[t][0]], m.positions[m.triangles[t][1]], m.positions[m.triangles[t][2]]};
      const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
      caps.push_back({g, p, dot(n, Vec3{plane.a, plane.b, plane.c}) > 0, c});
    }
  }
  std::stable_sort(caps.begin(), caps.end(), [](const CapTriangle& a, const CapTriangle& b) { return a.group < b.group; });
  std::vector<std::map<std::uint32_t, double>> shared(parts.size());
  for (std::size_t i = 0; i < caps.size();) {
    std::size_t j = i;
    while (j < caps.size() && caps[j].group == caps[i].group) ++j;
    const int axis = dominant_axis(groups.group_planes[caps[i].group]);
    auto flat = [&](const std::array<Vec3, 3>& c) {
      return std::array<Vec2, 3>{project_to_plane_axes(c[0], axis), project_to_plane_axes(c[1], axis), project_to_plane_axes(c[2], axis)};
    };
    std::vector<std::pair<std::uint32_t, std::array<Vec2, 3>>> against;
    for (std::size_t k = i; k < j; ++k)
      if (!caps[k].along) against.push_back({caps[k].part, flat(caps[k].corners)});
    const TriangleGrid grid(std::move(against));
    for (std::size_t k = i; k < j; ++k) {
      if (!caps[k].along) continue;
      const auto& c = caps[k].corners;
      const Vec3 centroid = (c[0] + c[1] + c[2]) * (1.0 / 3.0);
      const std::int64_t other = grid.part_at(project_to_plane_axes(centroid, axis), caps[k].part);
      if (other < 0) continue;
      const double area = 0.5 * length(cross(c[1] - c[0], c[2] - c[0]));
      shared[caps[k].part][static_cast<std::uint32_t>(other)] += area;
      shared[static_cast<std::uint32_t>(other)][caps[k].part] += area;
    }
    i = j;
  }
  return shared;
}

}  // namespace shardkit::fracture::detail
