// simulate: a thin front-end. Parse arguments, read the parts and the script, run,
// write; errors map to exit codes through cli/common/tool.h (0 ok, 1 internal, 2 usage or input).
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "progress_bar.h"
#include "settings.h"
#include "shardkit/build_info.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/content_hash.h"
#include "shardkit/io/output_paths.h"
#include "shardkit/io/output_set.h"
#include "shardkit/io/read_file.h"
#include "shardkit/io/read_model.h"
#include "shardkit/io/read_parts.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_track.h"
#include "shardkit/sim/script.h"
#include "shardkit/sim/simulate.h"
#include "shardkit/part_tree.h"
#include "tool.h"

namespace {

using namespace shardkit;

// A file read whole, with what its provenance records.
struct InputFile {
  std::vector<std::uint8_t> bytes;
  std::string name;  // for messages: the path as given, "<stdin>" for "-"
  InputRecord record;
};

Result<InputFile> read_input(const std::string& path, const char* role) {
  Result<std::vector<std::uint8_t>> bytes = io::read_file_bytes(path);
  if (!bytes) return bytes.error();
  InputFile in{std::move(*bytes), cli::display_name(path), {role, cli::file_name_only(path), ""}};
  in.record.hash = io::content_hash(in.bytes);
  return in;
}

std::string stem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find('.'));
}

// The parts file, or an empty scene named after the script for a particles-only run.
Result<PartsScene> read_parts(const cli::SimulateCommand& cmd, Provenance& made) {
  if (cmd.parts.empty()) {
    PartsScene empty;
    empty.root_name = stem(cmd.script);
    return empty;
  }
  Result<InputFile> in = read_input(cmd.parts, "parts");
  if (!in) return in.error();
  made.inputs.push_back(in->record);
  Result<PartsScene> scene = io::read_parts_scene_bytes(in->bytes, in->name, io::input_location(cmd.parts).base_dir);
  if (!scene) return scene.error();
  return leaf_parts(std::move(*scene));  // a fracture hierarchy moves as its leaves
}

// The script's `scenery` files, read as meshes (any format fracture reads) relative to
// the script's folder, into the scene's scenery; errors point at their line.
Status load_scenery(const sim::Script& script, const cli::SimulateCommand& cmd, PartsScene& scene) {
  const std::string base = io::input_location(cmd.script).base_dir;
  for (const sim::SceneryFile& file : script.scenery) {
    const std::string path = (std::filesystem::path(base) / file.path).string();  // an absolute path stays
    Result<InputFile> in = read_input(path, "scenery");
    if (!in) return Error{in.error().kind, sim::located(file.at, "scenery: " + in.error().message)};
    Result<Model> model = io::read_model_bytes(in->bytes, cli::display_name(file.path),
                                               io::input_location(path).base_dir, io::format_from_extension(path));
    if (!model) return Error{model.error().kind, sim::located(file.at, "scenery: " + model.error().message)};
    scene.provenance.inputs.push_back(in->record);
    Scenery s;
    s.name = "scenery_" + std::to_string(scene.scenery.size()) + "_" + model->name;
    s.mesh = std::move(model->mesh);
    s.materials = std::move(model->materials);
    s.images = std::move(model->images);
    scene.scenery.push_back(std::move(s));
  }
  return {};
}

// The GLB and the tracks are one set: all are replaced, or none.
Status write_outputs(const cli::SimulateCommand& cmd, const PartsScene& parts, const Track& track) {
  io::AnimationOptions animation;
  animation.key_tolerance = cmd.key_tolerance;
  io::OutputSet outputs;
  if (Status s = io::write_animated_scene(parts, track, animation, cmd.common.output, outputs); !s) return s;
  if (!cmd.track.empty())
    if (Status s = io::write_piece_track(track, cmd.track, outputs); !s) return s;
  if (!cmd.particle_track.empty())
    if (Status s = io::write_particle_track(track, cmd.particle_track, outputs); !s) return s;
  return outputs.commit();
}

void print_summary(const cli::SimulateCommand& cmd, const Track& track, const std::string& script_name) {
  std::size_t particles = 0;
  for (const ParticleTrack& g : track.groups)
    if (!g.frames.empty()) particles += g.frames.back().id.size();
  std::fprintf(stderr, "simulate: %s: %d frames at %g fps, %zu pieces, %zu particle groups (%zu live at the end) -> %s\n",
               script_name.c_str(), track.frames, track.fps, track.pieces.size(), track.groups.size(), particles,
               cmd.common.output.c_str());
}

int run(const cli::SimulateCommand& cmd) {
  const std::vector<io::NamedPath> outputs{
      {"-o", cmd.common.output}, {"--track", cmd.track}, {"--particle-track", cmd.particle_track}};
  if (Status s = io::check_outputs(outputs, {{"PARTS", cmd.parts}, {"SCRIPT", cmd.script}}); !s)
    return cli::fail(s.error());
  if (Status s = cli::check_binary_stdout(cmd.common.output, "a binary GLB"); !s) return cli::fail(s.error());
  Provenance made{kVersion, cmd.recorded, {}};
  Result<PartsScene> parts = read_parts(cmd, made);
  if (!parts) return cli::fail(parts.error());
  Result<InputFile> script_file = read_input(cmd.script, "script");
  if (!script_file) return cli::fail(script_file.error());
  made.inputs.push_back(script_file->record);
  const std::string_view text(reinterpret_cast<const char*>(script_file->bytes.data()), script_file->bytes.size());
  Result<sim::Script> script = sim::parse_script(text, script_file->name);
  if (!script) return cli::fail(script.error());
  parts->provenance = std::move(made);

  cli::ProgressBar bar("simulate", !cmd.common.quiet());
  bar.stage("stepping");
  sim::SimulateSettings settings;
  settings.seed = cmd.common.seed;
  settings.threads = cmd.common.threads;
  settings.on_progress = [&](int done, int total) { bar.update(double(done) / total); };
  if (Status s = load_scenery(*script, cmd, *parts); !s) return cli::fail(s.error());
  Result<sim::Simulated> done = sim::simulate_scene(*script, cmd.parts.empty() ? nullptr : &*parts, settings);
  // Errors of the script, found by the parser or by the run, are "FILE:LINE:COL: message"
  // (sim::located()), printed alike after the tool's name.
  if (!done) return cli::fail(done.error());
  // What the pieces collided with is drawn beside them: the scenery loaded, then the
  // Bounce domains as meshes.
  for (Scenery& s : done->colliders) parts->scenery.push_back(std::move(s));
  bar.stage("writing");
  if (Status s = write_outputs(cmd, *parts, done->track); !s) return cli::fail(s.error());
  bar.finish();
  if (cmd.common.verbose()) print_summary(cmd, done->track, script_file->name);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return shardkit::cli::run_tool<shardkit::cli::SimulateCommand>(
      {"simulate", shardkit::cli::parse_simulate_command, shardkit::cli::simulate_usage,
       shardkit::cli::simulate_version, run},
      argc, argv);
}
