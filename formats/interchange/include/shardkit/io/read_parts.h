// Reads a parts GLB / .gltf back into a PartsScene: the files `fracture` writes (the
// contract in docs/fracture.md, "Output contract") and the files `simulate` writes
// (the same parts plus an animation, which is ignored here).
//
// What comes back: extras values exactly (doubles as printed); positions as the
// float32 values written, widened to double; corner normals and UVs per triangle
// corner; triangle_material from each primitive's material. A part's positions are
// welded on equal float values, so vertices that primitives of different materials
// share become one vertex again. Triangles come back grouped by material in ascending
// order (the writer's primitive order), each group in its written order.
//
// Scenery nodes (children of the root after the parts, extras.scenery true; see
// write_gltf.h) come back into PartsScene::scenery, in node order, with the
// materials and images their extras list renumbered from 0, and are left out of
// the parts, their materials and images. A scenery node must have no transform,
// and what the scenery lists must be the file's last materials and images.
//
// A glTF file without Shardkit's node extras is not guessed at: the error names the
// first thing that is missing. Errors are one line, "PATH: message", ErrorKind::Input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io {

// path "-" reads standard input (GLB or .gltf text, told apart by the GLB magic).
Result<PartsScene> read_parts_scene(const std::string& path);

// From memory. display_name starts messages; base_dir resolves external buffers/images.
Result<PartsScene> read_parts_scene_bytes(const std::vector<std::uint8_t>& bytes,
                                          const std::string& display_name,
                                          const std::string& base_dir = ".");

}  // namespace shardkit::io
