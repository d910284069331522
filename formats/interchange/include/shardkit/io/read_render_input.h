// Reads what `render` draws from a file that `fracture` or `simulate` wrote (GLB or
// .gltf), optionally with cameras and KHR_lights_punctual lights added by hand or by
// another tool.
//
// - Parts and scenery: exactly as read_parts.h reads them (no channel may target a
//   scenery node). The scene may have more root nodes than
//   the parts root, as long as each extra root's subtree holds cameras or lights and no
//   meshes (a camera rig); exactly one other root must remain: the parts root.
// - Track, from the animation named "simulate" (docs/simulate.md, "Output layout"):
//   fps is SHARDKIT_particles.fps when the file has that extension, else 1 / the
//   smallest first-key gap t1 - t0 over all channels, snapped to a whole number when
//   within 1e-6 of one. A file without particles whose every channel dropped frame 1
//   is ambiguous: it reads back at a lower rate with the same motion. Each key lands
//   on frame round(t * fps) (an error if it is not within 1e-3 frames of one); frames
//   = the particle groups' frame count when present, else the last key's frame + 1.
//   Every channel is resampled at every frame with glTF's LINEAR rule (lerp for
//   translation, shortest-arc slerp for rotation), holding the first / last key
//   outside the keyed range, so every PieceTrack has `frames` entries; a piece with
//   only one channel gets its rest value for the other. Pieces come in the order of
//   their first channel. Rotations come back as written: unit length and sign-aligned.
//   No animation and no particles: frames 0, fps 30.
// - Particles, from SHARDKIT_particles: one ParticleSnapshot per frame per group, as
//   written (floats widened to double; 64-bit ids from VEC2 id accessors).
// - Cameras: every node with a perspective camera, in node order, with its world
//   transform (position, rotation with scale removed); orthographic cameras are an
//   error. Lights: every node with KHR_lights_punctual, in node order; direction is the
//   node's world -z.
//
// Errors are one line, "PATH: message", ErrorKind::Input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/render_input.h"
#include "shardkit/result.h"

namespace shardkit::io {

// path "-" reads standard input.
Result<RenderInput> read_render_input(const std::string& path);

Result<RenderInput> read_render_input_bytes(const std::vector<std::uint8_t>& bytes,
                                            const std::string& display_name,
                                            const std::string& base_dir = ".");

}  // namespace shardkit::io
