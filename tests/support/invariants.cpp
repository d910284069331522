#include "invariants.h"

#include <algorithm>
#include <map>

namespace shardkit::test {

::testing::AssertionResult IsClosedOriented(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return ::testing::AssertionFailure() << "repeated vertex";
    for (int c = 0; c < 3; ++c) ++directed[{t[c], t[(c + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1)
      return ::testing::AssertionFailure() << "edge " << edge.first << "->" << edge.second << " used " << count
                                           << " times, its reverse " << back << " times";
  }
  return ::testing::AssertionSuccess();
}

double signed_volume(const Mesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles)
    six_v += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  return six_v / 6;
}

double surface_area(const Mesh& mesh) {
  double a = 0;
  for (const auto& t : mesh.triangles)
    a += 0.5 * length(cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]));
  return a;
}

}  // namespace shardkit::test
