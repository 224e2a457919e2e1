#pragma once
// The one seam between the renderer and the platform's way of getting an OpenGL 3.3 core
// context without a window. OSMesa is the only backend today; Mesa removed OSMesa in 25.1, so
// a surfaceless EGL backend (EGL_MESA_platform_surfaceless + EGL_KHR_surfaceless_context) can be
// added as a second implementation. The renderer draws into its own framebuffer object and
// never uses the context's default framebuffer, so a backend needs no surface.
#include <memory>
#include <string>

namespace granbox::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread.
  virtual void make_current() = 0;
  // "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6" or similar.
  virtual std::string description() const = 0;
};

// An OSMesa OpenGL 3.3 core context; throws std::runtime_error saying what to do on failure.
std::unique_ptr<GlContext> make_osmesa_context();

}  // namespace granbox::render
