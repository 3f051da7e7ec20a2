#include "wpg/sim/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "wpg/error.h"

namespace wpg::sim {
namespace {

struct Library {
  const char* file;     // the SONAME dlopen looks for
  const char* package;  // the Debian 12 package that brings it
};
constexpr Library kEglLibrary = {"libEGL.so.1", "libegl1 and libegl-mesa0 (tools/setup installs them)"};
constexpr Library kOsmesaLibrary = {"libOSMesa.so.8", "libosmesa6 (tools/setup installs it)"};

/// The backend's library. `global`: its symbols visible to the whole process, where MuJoCo's GL
/// loader looks for eglGetProcAddress first, then OSMesaGetProcAddress; a probe loads it locally, so
/// that an EGL that failed does not capture the loader. InputError naming the backend and the
/// package when it is missing.
void* load(GlBackend backend, bool global) {
  const Library& library = backend == GlBackend::kEgl ? kEglLibrary : kOsmesaLibrary;
  void* handle = dlopen(library.file, RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
  if (!handle) {
    const char* why = dlerror();
    throw InputError(std::string("GL backend ") + glBackendName(backend) + ": cannot load " + library.file + " (" +
                     (why ? why : "not found") + "); install Debian's " + library.package +
                     ", or choose the other backend with --gl or WPG_GL");
  }
  return handle;
}

/// MuJoCo binds its GL functions once per process, to the backend of the first context it renders
/// in: the process's one piece of GL state, mirrored here so that a second backend is a clear
/// error instead of calls into the wrong library. -1: none yet.
std::atomic<int> processBackend{-1};

void claimProcessBackend(GlBackend backend) {
  int none = -1;
  const int wanted = static_cast<int>(backend);
  if (processBackend.compare_exchange_strong(none, wanted) || none == wanted) return;
  throw InputError(std::string("GL backend ") + glBackendName(backend) + ": this process already renders with " +
                   glBackendName(static_cast<GlBackend>(none)) +
                   " (MuJoCo binds its GL functions once per process; render with one backend a process)");
}

template <typename Function>
Function symbol(void* library, const char* name, GlBackend backend) {
  void* address = dlsym(library, name);
  if (!address) throw IoError(std::string("GL backend ") + glBackendName(backend) + ": the library has no " + name);
  return reinterpret_cast<Function>(address);
}

}  // namespace

const char* glBackendName(GlBackend backend) { return backend == GlBackend::kEgl ? "egl" : "osmesa"; }

GlBackend parseGlBackend(const std::string& text, const std::string& where) {
  if (text == "egl") return GlBackend::kEgl;
  if (text == "osmesa") return GlBackend::kOsmesa;
  throw InputError(where + ": unknown GL backend '" + text + "' (expected egl or osmesa)");
}

// --- EGL: a display without a window system, a desktop-GL context, no surface ----------------

struct Egl {
  decltype(&eglGetProcAddress) getProcAddress;
  decltype(&eglInitialize) initialize;
  decltype(&eglChooseConfig) chooseConfig;
  decltype(&eglBindAPI) bindApi;
  decltype(&eglCreateContext) createContext;
  decltype(&eglDestroyContext) destroyContext;
  decltype(&eglMakeCurrent) makeCurrent;
  decltype(&eglGetError) getError;

  explicit Egl(void* library)
      : getProcAddress(symbol<decltype(getProcAddress)>(library, "eglGetProcAddress", GlBackend::kEgl)),
        initialize(symbol<decltype(initialize)>(library, "eglInitialize", GlBackend::kEgl)),
        chooseConfig(symbol<decltype(chooseConfig)>(library, "eglChooseConfig", GlBackend::kEgl)),
        bindApi(symbol<decltype(bindApi)>(library, "eglBindAPI", GlBackend::kEgl)),
        createContext(symbol<decltype(createContext)>(library, "eglCreateContext", GlBackend::kEgl)),
        destroyContext(symbol<decltype(destroyContext)>(library, "eglDestroyContext", GlBackend::kEgl)),
        makeCurrent(symbol<decltype(makeCurrent)>(library, "eglMakeCurrent", GlBackend::kEgl)),
        getError(symbol<decltype(getError)>(library, "eglGetError", GlBackend::kEgl)) {}

  /// The first EGL device (a GPU's, or Mesa's software one), else Mesa's surfaceless platform.
  EGLDisplay display() const {
    auto platformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(getProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(getProcAddress("eglQueryDevicesEXT"));
    if (!platformDisplay) return EGL_NO_DISPLAY;
    EGLDeviceEXT device = nullptr;
    EGLint devices = 0;
    if (queryDevices && queryDevices(1, &device, &devices) && devices > 0) {
      EGLDisplay d = platformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      EGLint major = 0, minor = 0;
      if (d != EGL_NO_DISPLAY && initialize(d, &major, &minor)) return d;
    }
    EGLDisplay d = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    return d != EGL_NO_DISPLAY && initialize(d, &major, &minor) ? d : EGL_NO_DISPLAY;
  }
};

struct GlContext::Impl {
  void* library = nullptr;
  // EGL
  std::unique_ptr<Egl> egl;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext eglContext = EGL_NO_CONTEXT;
  // OSMesa
  OSMesaContext osmesa = nullptr;
  decltype(&OSMesaMakeCurrent) osmesaMakeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) osmesaDestroy = nullptr;
  std::vector<unsigned char> windowBuffer;  // OSMesa's default framebuffer
  int width = 0, height = 0;

  void makeEgl();
  void makeOsmesa();
  ~Impl() {
    if (egl && eglContext != EGL_NO_CONTEXT) {
      egl->makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl->destroyContext(display, eglContext);
    }
    if (osmesa) osmesaDestroy(osmesa);
    // The library stays loaded and the EGL display initialised (no eglTerminate, which unloads
    // Mesa's driver): MuJoCo keeps the GL function pointers it took at its first context for the
    // whole process.
  }
};

void GlContext::Impl::makeEgl() {
  egl = std::make_unique<Egl>(library);
  display = egl->display();
  if (display == EGL_NO_DISPLAY) throw IoError("GL backend egl: no EGL device and no surfaceless display");
  const EGLint attributes[] = {EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!egl->chooseConfig(display, attributes, &config, 1, &configs) || configs < 1) {
    throw IoError("GL backend egl: no RGBA8 config with a 24-bit depth and 8-bit stencil buffer");
  }
  if (!egl->bindApi(EGL_OPENGL_API)) throw IoError("GL backend egl: desktop OpenGL is not available");
  eglContext = egl->createContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (eglContext == EGL_NO_CONTEXT) {
    throw IoError("GL backend egl: cannot create a context (EGL error " + std::to_string(egl->getError()) + ")");
  }
}

void GlContext::Impl::makeOsmesa() {
  auto create = symbol<decltype(&OSMesaCreateContextExt)>(library, "OSMesaCreateContextExt", GlBackend::kOsmesa);
  osmesaMakeCurrent = symbol<decltype(osmesaMakeCurrent)>(library, "OSMesaMakeCurrent", GlBackend::kOsmesa);
  osmesaDestroy = symbol<decltype(osmesaDestroy)>(library, "OSMesaDestroyContext", GlBackend::kOsmesa);
  osmesa = create(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!osmesa) throw IoError("GL backend osmesa: cannot create an off-screen GL context");
  windowBuffer.resize(static_cast<std::size_t>(width) * height * 4);
}

GlContext::GlContext(GlBackend backend, int width, int height, bool probe)
    : backend_(backend), impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  if (!probe) claimProcessBackend(backend);
  impl_->library = load(backend, !probe);
  if (backend == GlBackend::kEgl) {
    impl_->makeEgl();
  } else {
    impl_->makeOsmesa();
  }
  makeCurrent();
}

GlContext::~GlContext() = default;

void GlContext::makeCurrent() {
  Impl& g = *impl_;
  const bool current =
      backend_ == GlBackend::kEgl
          ? g.egl->makeCurrent(g.display, EGL_NO_SURFACE, EGL_NO_SURFACE, g.eglContext) == EGL_TRUE
          : g.osmesaMakeCurrent(g.osmesa, g.windowBuffer.data(), GL_UNSIGNED_BYTE, g.width, g.height) == GL_TRUE;
  if (!current)
    throw IoError(std::string("GL backend ") + glBackendName(backend_) + ": cannot make the context current");
}

GlChoice chooseGlBackend(const std::optional<GlBackend>& asked) {
  if (asked) return {*asked, "--gl"};
  if (const char* env = std::getenv("WPG_GL"); env && *env) return {parseGlBackend(env, "WPG_GL"), "WPG_GL"};
  if (const int used = processBackend.load(); used >= 0) {
    return {static_cast<GlBackend>(used), "default: the backend this process already renders with"};
  }
  try {
    GlContext probe(GlBackend::kEgl, 16, 16, true);
    return {GlBackend::kEgl, "default: EGL works here"};
  } catch (const Error& e) {
    return {GlBackend::kOsmesa, std::string("default: EGL does not work here (") + e.what() + ")"};
  }
}

}  // namespace wpg::sim
