#pragma once
// A headless OpenGL context for MuJoCo's renderer, from one of two backends, loaded at run time
// (dlopen) so that neither is needed to build or to simulate:
//
// | backend | library        | what renders                                                    |
// |---------|----------------|-----------------------------------------------------------------|
// | egl     | libEGL.so.1    | a GPU's EGL device, or Mesa's software device or surfaceless    |
// |         |                | platform on the CPU (llvmpipe); no window, no X server          |
// | osmesa  | libOSMesa.so.8 | Mesa's OSMesa on the CPU (llvmpipe); removed from Mesa in 25.1  |
//
// The backend is chosen as MuJoCo's Python package does with MUJOCO_GL: the one asked for (the
// `--gl` option), else $WPG_GL, else EGL where it works and OSMesa otherwise. MuJoCo binds its GL
// functions once per process, to the first backend used; a process renders with one backend.

#include <memory>
#include <optional>
#include <string>

namespace wpg::sim {

enum class GlBackend { kEgl, kOsmesa };

/// "egl" or "osmesa".
const char* glBackendName(GlBackend backend);

/// Parses "egl" or "osmesa"; InputError naming `where` (e.g. "--gl" or "WPG_GL") otherwise.
GlBackend parseGlBackend(const std::string& text, const std::string& where);

/// The backend to use and why it was chosen ("--gl", "WPG_GL", "default: EGL works here", ...).
struct GlChoice {
  GlBackend backend = GlBackend::kEgl;
  std::string reason;
};

/// `asked` if given, else $WPG_GL if set, else the backend this process already renders with, else
/// EGL if a context can be made, else OSMesa.
GlChoice chooseGlBackend(const std::optional<GlBackend>& asked);

/// A current, headless GL context (RAII). MuJoCo draws into its own off-screen framebuffer; the
/// context's default framebuffer (OSMesa's window buffer, none for EGL) is never read.
class GlContext {
 public:
  /// Throws InputError when the backend's library is missing (naming the Debian package that
  /// brings it) or the process already renders with the other backend, and IoError when it cannot
  /// make a context. `probe`: only to see whether the
  /// backend works, not for MuJoCo to render with (its library is kept out of the process's
  /// global symbols).
  GlContext(GlBackend backend, int width, int height, bool probe = false);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on the calling thread.
  void makeCurrent();
  GlBackend backend() const { return backend_; }

 private:
  struct Impl;
  GlBackend backend_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wpg::sim
