// Preparing glTF JSON for tinygltf compiled without Draco: a Draco primitive's
// `indices` accessor has no bufferView, which tinygltf rejects, and the indices come
// from the Draco faces anyway, so they are removed before parsing.
#pragma once

#include <cstdint>
#include <vector>

namespace shardkit::io::detail {

// Rewrites `bytes` (glTF JSON, or GLB when `binary`) into `out` when some primitive
// uses KHR_draco_mesh_compression; returns false (and leaves `out` alone) when there
// is nothing to change or the input is too broken to touch: tinygltf then reports it.
bool drop_draco_indices(const std::vector<std::uint8_t>& bytes, bool binary,
                        std::vector<std::uint8_t>& out);

}  // namespace shardkit::io::detail
