#include "report.h"

#include <nlohmann/json.hpp>

#include "shardkit/build_info.h"

namespace shardkit::cli {

namespace {

nlohmann::ordered_json neighbours_json(const Part& p) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Part::Neighbour& n : p.neighbours) list.push_back({{"part", n.part}, {"area", n.area}});
  return list;
}

}  // namespace

nlohmann::ordered_json fracture_report(const FractureCommand& cmd, const fracture::FractureOutput& out) {
  using json = nlohmann::ordered_json;
  const fracture::InputDiagnostics& in = out.input;
  json report;
  report["tool"] = "fracture";
  report["version"] = kVersion;
  report["input"] = cmd.input;
  report["output"] = cmd.common.output;
  report["part_count"] = out.scene.parts.size();
  report["input_volume"] = in.volume;
  report["part_volume_sum"] = out.part_volume_sum;
  report["volume_error"] = out.volume_error;
  report["mesh"] = {
      {"triangles", in.input_triangles},
      {"closed", in.closed},
      {"open_boundary_edges", in.open_boundary_edges},
      {"non_manifold_edges", in.non_manifold_edges},
      {"welded_vertices", in.welded_vertices},
      {"unreferenced_vertices", in.unreferenced_vertices},
      {"degenerate_triangles", in.degenerate_triangles},
      {"reoriented_shells", in.reoriented_shells},
      {"area", in.area},
  };
  report["input_bbox"] = {{"min", {in.bbox_min.x, in.bbox_min.y, in.bbox_min.z}},
                          {"max", {in.bbox_max.x, in.bbox_max.y, in.bbox_max.z}}};
  report["input_centre_of_mass"] =
      in.has_centre_of_mass ? json{in.centre_of_mass.x, in.centre_of_mass.y, in.centre_of_mass.z} : json(nullptr);
  report["open_cut_chains"] = out.open_cut_chains;
  report["seeds"] = {{"used", out.seeds}, {"outside_mesh", out.seeds_outside}, {"duplicates_dropped", out.duplicate_seeds}};
  json planes = json::array();
  for (const fracture::Plane& p : out.planes_used) planes.push_back({p.a, p.b, p.c, p.d});
  report["planes"] = planes;
  json parts = json::array();
  for (const Part& p : out.scene.parts) {
    parts.push_back({
        {"name", p.name},
        {"volume", p.volume},
        {"area", p.area},
        {"mass", p.mass},
        {"closed", p.closed},
        {"cap_count", p.cap_count},
        {"triangles", p.mesh.triangles.size()},
        {"centre_of_mass", {p.centre_of_mass.x, p.centre_of_mass.y, p.centre_of_mass.z}},
        {"neighbours", neighbours_json(p)},
    });
  }
  report["parts"] = parts;
  report["warnings"] = out.warnings;
  return report;
}

std::string finish_report(nlohmann::ordered_json report, const std::vector<std::pair<std::string, double>>& timings) {
  nlohmann::ordered_json t = nlohmann::ordered_json::object();
  for (const auto& [phase, ms] : timings) t[phase] = ms;
  report["timings"] = std::move(t);
  return report.dump(2) + "\n";
}

}  // namespace shardkit::cli
