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
//   motion the Vector AOV (FrameImage::motion): per pixel the screen motion, in
//          pixels, of the surface point seen, from the previous frame of the baked
//          animation and to the next one (the same point at the first and last
//          frames: the track holds there), projected with the frame's camera, or
//          with the previous and next frames' cameras when render_into is given
//          them (a moving camera). Where a particle sprite is at least half opaque, the nearest such
//          particle's motion (Blender's alpha threshold of 0.5).
// With MSAA, id is the one covering most of the pixel's samples (ties to the sample
// nearest the centre), and depth and normal come from that sample, so the three
// describe the same surface and are never averaged.
// Particles only touch rgba and motion.
//
// With motion_blur > 0 the beauty (rgba) is the mean of motion_samples renders at
// times spread evenly over the open shutter, centred on the frame (sample i at
// frame + shutter * ((i + 0.5) / samples - 0.5), clamped to the track), the poses
// interpolated as glTF LINEAR does, seen by the frame's camera (a moving camera's
// own blur is not rendered); every other AOV is the frame's own.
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

// How the parts are lit. Deferred: a G-buffer of every sample, then lighting once a
// pixel over the tiles parts cover (what MSAA needs: see shaders.cpp). Forward, at
// one sample only: each fragment lit as it is drawn, straight into the frame, which
// skips the G-buffer and its resolve. Automatic: forward at one sample when the
// scene has fewer triangles than 5% of the image's pixels (there it measured faster,
// docs/performance.md), otherwise deferred. The two agree to rounding: forward lights
// with the interpolated world point and full-precision base colour and normal, where
// the deferred path rebuilds them from the G-buffer's depth, 8-bit sqrt colour and
// 16-bit octahedral normal.
enum class Shading { Automatic, Deferred, Forward };

struct RenderSettings {
  int width = 1280, height = 720;
  int samples = 4;  // MSAA samples per pixel; 1 = none
  std::array<double, 4> background{0, 0, 0, 0};  // straight (not premultiplied) linear RGBA
  Device device = Device::Software;
  bool color = true, depth = true, normal = true, position = true, id = true;  // which AOVs to read back
  bool vectors = false;     // the motion AOV: an extra target and shader work, so off unless asked
  double motion_blur = 0;   // the open shutter, in frames (0..1); 0 = no motion blur
  int motion_samples = 8;   // sub-frame renders averaged into the beauty
  Shading shading = Shading::Automatic;  // Forward with samples > 1 is deferred
  // The shadow map is drawn from each part simplified within this error, in shadow-map
  // texels (shadow_casters.h: the surface moves by up to about 2.6 times it); 0 draws
  // every triangle. A quarter texel changes a few pixels on shadow edges and cuts the
  // benchmark torus's shadow pass to a third (docs/render.md, docs/performance.md).
  double shadow_tolerance_texels = 0.25;
  unsigned threads = 0;  // for load's simplification (0 = every core); llvmpipe's own: LP_NUM_THREADS
  // An 8-byte G-buffer texel where the scene allows (no textured material), else 16;
  // false always takes 16 (the same pictures, to the bit: tests compare the two).
  bool compact_gbuffer = true;
};

// Where a moving camera was at the previous frame and will be at the next, for the
// motion AOV (the parts' motion is then measured with those cameras' projections).
struct CameraMotion {
  Camera previous, next;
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
  Status render_into(int frame, const Camera& camera, FrameImage& image, const CameraMotion* motion = nullptr);

  const std::vector<std::string>& warnings() const;   // from load
  const std::string& device_description() const;      // GL_RENDERER, GL_VERSION
  int samples() const;                                // what GL gave (llvmpipe rounds up)
  Shading shading() const;                            // Deferred or Forward: what Automatic picked for the loaded scene

  struct State;

 private:
  explicit Renderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace shardkit::render
