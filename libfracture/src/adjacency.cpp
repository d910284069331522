#include "adjacency.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

// A bounding-box hierarchy over the opposite-facing caps of one plane, for centroid
// lookups: split at the median of the longer axis, down to a few triangles a leaf. A
// uniform grid failed where many planes cross near one point (40 planes through
// nefertiti put 1,300 caps of 660 parts in one cell of the finest grid its size allowed).
class TriangleTree {
 public:
  using Flat = std::array<Vec2, 3>;

  explicit TriangleTree(std::vector<std::pair<std::uint32_t, Flat>> triangles) : triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    order_.resize(triangles_.size());
    for (std::uint32_t k = 0; k < order_.size(); ++k) order_[k] = k;
    nodes_.resize(1);
    build(0, 0, order_.size());
  }

  // The part of the first triangle (in tree order) holding p, other than `not_part`.
  std::int64_t part_at(const Vec2& p, std::uint32_t not_part) const {
    if (nodes_.empty()) return -1;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (p.x < n.lo.x || p.y < n.lo.y || p.x > n.hi.x || p.y > n.hi.y) continue;
      if (n.left == 0) {
        for (std::size_t k = n.begin; k < n.end; ++k) {
          const auto& [part, t] = triangles_[order_[k]];
          if (part != not_part && holds(t, p)) return part;
        }
        continue;
      }
      stack.push_back(n.left + 1);
      stack.push_back(n.left);
    }
    return -1;
  }

 private:
  struct Node {
    Vec2 lo, hi;
    std::size_t begin, end;
    std::uint32_t left = 0;  // children at left and left + 1; 0 for a leaf
  };
  static constexpr std::size_t kLeaf = 8;

  Vec2 centre(std::uint32_t k) const {
    const Flat& t = triangles_[k].second;
    return (t[0] + t[1] + t[2]) * (1.0 / 3.0);
  }

  // Fills node `at` for order_[begin, end); its children go side by side at the end.
  void build(std::uint32_t at, std::size_t begin, std::size_t end) {
    Node n{triangles_[order_[begin]].second[0], triangles_[order_[begin]].second[0], begin, end};
    for (std::size_t k = begin; k < end; ++k)
      for (const Vec2& p : triangles_[order_[k]].second) {
        n.lo = {std::min(n.lo.x, p.x), std::min(n.lo.y, p.y)};
        n.hi = {std::max(n.hi.x, p.x), std::max(n.hi.y, p.y)};
      }
    if (end - begin <= kLeaf) {
      nodes_[at] = n;
      return;
    }
    const bool along_x = n.hi.x - n.lo.x >= n.hi.y - n.lo.y;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
      const Vec2 ca = centre(a), cb = centre(b);
      return along_x ? std::tie(ca.x, a) < std::tie(cb.x, b) : std::tie(ca.y, a) < std::tie(cb.y, b);
    });
    n.left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[at] = n;
    build(n.left, begin, mid);
    build(n.left + 1, mid, end);
  }

  std::vector<std::pair<std::uint32_t, Flat>> triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace

std::vector<std::map<std::uint32_t, double>> shared_cap_areas(const std::vector<WorkMesh>& parts, std::uint32_t cap_base,
                                                              const CapGroups& groups, const std::vector<char>& include,
                                                              const Parallel& parallel) {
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
  // Each plane's matches in its own slot (in cap order), summed in plane order after.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (std::size_t i = 0; i < caps.size();) {
    std::size_t j = i;
    while (j < caps.size() && caps[j].group == caps[i].group) ++j;
    ranges.push_back({i, j});
    i = j;
  }
  struct Match {
    std::uint32_t part, other;
    double area;
  };
  std::vector<std::vector<Match>> matches(ranges.size());
  parallel.for_each(ranges.size(), [&](std::size_t r) {
    const auto [i, j] = ranges[r];
    const int axis = dominant_axis(groups.group_planes[caps[i].group]);
    auto flat = [&](const std::array<Vec3, 3>& c) {
      return std::array<Vec2, 3>{project_to_plane_axes(c[0], axis), project_to_plane_axes(c[1], axis), project_to_plane_axes(c[2], axis)};
    };
    std::vector<std::pair<std::uint32_t, std::array<Vec2, 3>>> against;
    for (std::size_t k = i; k < j; ++k)
      if (!caps[k].along) against.push_back({caps[k].part, flat(caps[k].corners)});
    const TriangleTree tree(std::move(against));
    for (std::size_t k = i; k < j; ++k) {
      if (!caps[k].along) continue;
      const auto& c = caps[k].corners;
      const Vec3 centroid = (c[0] + c[1] + c[2]) * (1.0 / 3.0);
      const std::int64_t other = tree.part_at(project_to_plane_axes(centroid, axis), caps[k].part);
      if (other >= 0) matches[r].push_back({caps[k].part, static_cast<std::uint32_t>(other), 0.5 * length(cross(c[1] - c[0], c[2] - c[0]))});
    }
  });
  std::vector<std::map<std::uint32_t, double>> shared(parts.size());
  for (const auto& plane : matches)
    for (const Match& m : plane) {
      shared[m.part][m.other] += m.area;
      shared[m.other][m.part] += m.area;
    }
  return shared;
}

}  // namespace shardkit::fracture::detail
