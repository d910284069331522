#include "shardkit/render/gl_context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string_view>
#include <vector>

namespace shardkit::render {
namespace {

constexpr const char* kInstallHint = "install libegl-mesa0 libgl1-mesa-dri";

Error egl_error(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return internal_error("OpenGL: " + what + " failed (EGL error " + code + "); " + kInstallHint);
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    if (starts && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// glvnd's libEGL exports only core EGL, so the device extension is looked up.
struct DeviceApi {
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_string = nullptr;
  bool ok() const { return query_devices != nullptr && query_string != nullptr; }
};

DeviceApi device_api() {
  DeviceApi api;
  if (!has_extension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_EXT_device_enumeration"))
    return api;
  api.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  api.query_string =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  return api;
}

std::vector<EGLDeviceEXT> list_devices(const DeviceApi& api) {
  EGLint count = 0;
  if (!api.ok() || !api.query_devices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!api.query_devices(count, devices.data(), &count)) return {};
  devices.resize(static_cast<std::size_t>(count));
  return devices;
}

// Mesa marks its software rasteriser's device with EGL_MESA_device_software.
EGLDeviceEXT pick_device(const DeviceApi& api, bool want_software) {
  for (EGLDeviceEXT device : list_devices(api)) {
    const bool software = has_extension(api.query_string(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
    if (software == want_software) return device;
  }
  return EGL_NO_DEVICE_EXT;
}

EGLDisplay open_display(Device device) {
  const DeviceApi api = device_api();
  const bool want_software = device == Device::Software;
  if (EGLDeviceEXT picked = pick_device(api, want_software); picked != EGL_NO_DEVICE_EXT) {
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, picked, nullptr);
    if (display != EGL_NO_DISPLAY) return display;
  }
  // Without device enumeration Mesa's surfaceless platform is the software path
  // on a machine without a GPU (the measured Debian 12 setup).
  if (!want_software) return EGL_NO_DISPLAY;
  return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

Result<EGLContext> create_context(EGLDisplay display) {
  // Surfaceless: no config is needed when EGL_KHR_no_config_context is present.
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
    return internal_error(std::string("OpenGL: EGL display lacks EGL_KHR_surfaceless_context; ") + kInstallHint);
  EGLConfig config = nullptr;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, attributes, &config, 1, &count) || count < 1)
      return egl_error("eglChooseConfig");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) return egl_error("eglBindAPI(OpenGL)");
  // 4.5 core is what Mesa 22's llvmpipe offers (4.6 fails there).
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) return egl_error("eglCreateContext(OpenGL 4.5 core)");
  return context;
}

// eglTerminate lets Mesa unload its DRI driver (and the LLVM it brought). Memory that
// the driver's statics still point to would then read as leaked to LeakSanitizer,
// which scans only mapped modules, so the driver is kept mapped until the process
// ends, as it would be without eglTerminate.
int pin_dri_driver(dl_phdr_info* info, std::size_t, void*) {
  const std::string name = info->dlpi_name != nullptr ? info->dlpi_name : "";
  constexpr std::string_view kSuffix = "_dri.so";
  if (name.size() > kSuffix.size() && name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
    dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
  return 0;
}

// EGL displays are per process and not reference counted (a second eglInitialize is a
// no-op, one eglTerminate ends every context on it), so the contexts alive on each
// display are counted here: the first initialises it, the last one's end terminates
// it. Terminating joins llvmpipe's rasteriser and compute threads; a process that
// exits with them parked leaves LeakSanitizer's exit-time scan racing them (it crashed
// that way in CI, "Tracer caught signal 11", in render and in the render tests).
// Creating and destroying hold the lock, so no context is made on a display that
// another thread is terminating.
struct LiveContexts {
  std::mutex mutex;
  std::vector<std::pair<EGLDisplay, int>> count;

  int& of(EGLDisplay display) {
    for (auto& [d, n] : count)
      if (d == display) return n;
    return count.emplace_back(display, 0).second;
  }
};

LiveContexts& live_contexts() {
  static LiveContexts live;
  return live;
}

void end_display(EGLDisplay display) {
  dl_iterate_phdr(pin_dri_driver, nullptr);
  eglTerminate(display);
}

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? text : "?";
}

}  // namespace

Result<std::unique_ptr<GlContext>> GlContext::create(Device device) {
  EGLDisplay display = open_display(device);
  if (display == EGL_NO_DISPLAY) {
    if (device == Device::Gpu)
      return internal_error("OpenGL: no hardware EGL device found (--device gpu needs a GPU driver with EGL)");
    return egl_error("eglGetPlatformDisplay(surfaceless)");
  }
  LiveContexts& live = live_contexts();
  std::lock_guard lock(live.mutex);
  int& count = live.of(display);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return egl_error("eglInitialize");
  Result<EGLContext> context = create_context(display);
  if (!context) {
    if (count == 0) end_display(display);
    return context.error();
  }
  ++count;
  std::unique_ptr<GlContext> result(new GlContext());
  result->display_ = display;
  result->context_ = *context;
  if (Status current = result->make_current(); !current) return current.error();
  result->description_ = gl_string(GL_RENDERER) + ", " + gl_string(GL_VERSION);
  return result;
}

GlContext::~GlContext() {
  if (context_ == nullptr) return;
  LiveContexts& live = live_contexts();
  std::lock_guard lock(live.mutex);
  if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  if (--live.of(display_) == 0) {
    end_display(display_);
    eglReleaseThread();  // the thread's EGL state, for a thread that ends with the process
  }
}

Status GlContext::make_current() {
  if (eglGetCurrentContext() == context_) return {};
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return egl_error("eglMakeCurrent");
  return {};
}

}  // namespace shardkit::render
