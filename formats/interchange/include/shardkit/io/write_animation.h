// Writes a PartsScene with a simulation's Track: the parts exactly as write_gltf.h
// writes them, plus one glTF animation named "simulate" that moves the part nodes and
// the particle groups in the SHARDKIT_particles extension. The layout is in
// docs/simulate.md, "Output layout".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/io/write_gltf.h"
#include "shardkit/model.h"
#include "shardkit/result.h"
#include "shardkit/track.h"

namespace shardkit::io {

struct AnimationOptions {
  // A key is dropped when LINEAR interpolation between the kept keys around it gives
  // its value back within this tolerance: a distance in world units for translation,
  // an angle in radians for rotation. The first and last keys always stay, so a piece
  // at rest costs two keys. 0 (or less) keeps every frame.
  double key_tolerance = 0;
};

// Serialises to memory; byte-identical output for identical inputs. Errors: a track
// piece that names no part (or a part name used twice), a zero quaternion, a value
// that does not fit a float, inconsistent track arrays (all internal errors).
Result<std::vector<std::uint8_t>> encode_animated_scene(const PartsScene& scene, const Track& track,
                                                        const AnimationOptions& options,
                                                        GltfContainer container);

// Writes whole or not at all; .gltf (any case) gives the text container, anything
// else GLB; "-" writes GLB to standard output.
Status write_animated_scene(const PartsScene& scene, const Track& track,
                            const AnimationOptions& options, const std::string& path);
// The same as one file of a set: nothing reaches `path` before outputs.commit().
Status write_animated_scene(const PartsScene& scene, const Track& track, const AnimationOptions& options,
                            const std::string& path, OutputSet& outputs);

}  // namespace shardkit::io
