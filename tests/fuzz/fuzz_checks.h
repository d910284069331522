// Invariants of what a reader gives back on success: the promises the libraries after
// it rely on (indices in range, arrays of matching lengths, values within
// shardkit/value_range.h). A target calls them on every successful read.
#pragma once

#include "shardkit/image.h"
#include "shardkit/model.h"
#include "shardkit/render_input.h"

namespace shardkit::fuzz {

void check_model(const Model& model);
void check_parts_scene(const PartsScene& scene);
void check_render_input(const RenderInput& input);
void check_frame_image(const FrameImage& image);

}  // namespace shardkit::fuzz
