// Writes a PartsScene as glTF 2.0: GLB, or .gltf with an embedded buffer when the
// output name ends in .gltf. The layout is the contract in docs/fracture.md. Each
// scene.scenery entry k becomes node parts + 1 + k, a child of the root after the
// parts: no transform, its mesh as a part's is written, its materials and images
// appended after the parts' (and the scenery's before it), and node extras
// {"scenery": true, "materials": [file indices], "images": [file indices]}.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/io/output_set.h"
#include "shardkit/model.h"
#include "shardkit/progress.h"
#include "shardkit/result.h"

namespace shardkit::io {

enum class GltfContainer { Glb, Gltf };

// Serialises to memory; byte-identical output for identical scenes. `progress` hears
// of each part as it is encoded (a many-part file takes seconds).
Result<std::vector<std::uint8_t>> encode_parts_scene(const PartsScene& scene, GltfContainer container,
                                                     const Progress& progress = {});

// Writes whole or not at all (temp file + rename). "-" writes GLB to standard output.
Status write_parts_scene(const PartsScene& scene, const std::string& path, const Progress& progress = {});
// The same as one file of a set: nothing reaches `path` before outputs.commit().
Status write_parts_scene(const PartsScene& scene, const std::string& path, OutputSet& outputs,
                         const Progress& progress = {});

}  // namespace shardkit::io
