// render's GL renderer: draws a RenderInput's parts (with their animation), its
// scenery (static, in world space) and particles into a FrameImage through an
// off-screen OpenGL 4.5 core context.
//
// AOVs of one FrameImage (row 0 at the top):
//   rgba   linear, premultiplied; the background colour where nothing is drawn.
//          With MSAA, the mean of the samples' shading (see shaders.cpp).
//   depth  Z: depth along the viewing axis (camera-space z) in world units, +inf
//          for background.
//   normal world-space unit normals of the shading surface, 0 for background.
//   position  P: the world point at depth Z on the ray through the pixel's centre
//          (the surface seen), 0 for background.
//   id     part index + 1 (the part's node index in shardkit files), 0 for background;
//          scenery k gets parts + 1 + k (its node index too: scenery nodes follow
//          the parts').
// With MSAA, id is the one covering most of the pixel's samples (ties to the sample
// nearest the centre), and depth and normal come from that sample, so the three
// describe the same surface and are never averaged.
// Particles only touch rgba.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "shardkit/image.h"
#include "shardkit/render/camera.h"
#include "shardkit/render/gl_context.h"
#include "shardkit/render_input.h"
#include "shardkit/result.h"

namespace shardkit::render {

struct RenderSettings {
  int width = 1280, height = 720;
  int samples = 4;  // MSAA samples per pixel; 1 = none
  std::array<double, 4> background{0, 0, 0, 0};  // straight (not premultiplied) linear RGBA
  Device device = Device::Software;
  bool color = true, depth = true, normal = true, position = true, id = true;  // which AOVs to read back
};

// One GL context; not thread safe: use one Renderer per thread (each call makes
// its context current on the calling thread).
class Renderer {
 public:
  // Internal error, one line naming what to install, when EGL or GL cannot start;
  // Input error for settings GL cannot honour (size, samples).
  static Result<std::unique_ptr<Renderer>> create(const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the parts and the scenery once; textures[i] is input.scene.images[i]
  // decoded, followed by each scenery's images in turn (missing ones draw
  // untextured, with a warning). Replaces what an earlier load uploaded.
  Status load(const RenderInput& input, const std::vector<DecodedImage>& textures);
  // frame: 0 .. track.frames - 1, or 0 for a static file; anything else is an Input error.
  Result<FrameImage> render(int frame, const Camera& camera);
  // The same into `image`, reusing its vectors' memory: what a loop over frames
  // should call. On an error `image` is left unspecified.
  Status render_into(int frame, const Camera& camera, FrameImage& image);

  const std::vector<std::string>& warnings() const;   // from load
  const std::string& device_description() const;      // GL_RENDERER, GL_VERSION
  int samples() const;                                // what GL gave (llvmpipe rounds up)

  struct State;

 private:
  explicit Renderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace shardkit::render
