// An off-screen OpenGL 4.5 core context through EGL, with no window system: render
// draws into framebuffer objects only, so no EGL surface is ever created.
#pragma once

#include <memory>
#include <string>

#include "shardkit/result.h"

namespace shardkit::render {

enum class Device {
  Software,  // Mesa llvmpipe: deterministic, runs everywhere
  Gpu,       // a hardware EGL device (EGL_EXT_device_enumeration); an error when none
};

class GlContext {
 public:
  // Internal error (one line, naming the packages to install) when EGL or the
  // context cannot start.
  static Result<std::unique_ptr<GlContext>> create(Device device);
  // The last context of a display terminates it (gl_context.cpp says why).
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context to the calling thread; cheap when it already is.
  Status make_current();
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }

 private:
  GlContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
};


}  // namespace shardkit::render
