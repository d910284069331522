// The parts reader on a file that is already parsed, for readers that take more from
// the same file (read_render_input.cpp) and so parse it only once.
#pragma once

#include <optional>

#include "gltf_load.h"
#include "shardkit/model.h"

namespace shardkit::io::detail {

// root: the parts root node when the caller has picked it among the scene's roots
// (render input sets camera and light rigs aside); else the scene must have one root.
// Messages as read_parts.h describes, without the file name.
bool read_parts_document(const GltfDocument& doc, std::optional<int> root, PartsScene& scene,
                         Failure& failure);

// Whether the node is a scenery node (extras.scenery is true).
bool is_scenery_node(const GltfDocument& doc, int node);

}  // namespace shardkit::io::detail
