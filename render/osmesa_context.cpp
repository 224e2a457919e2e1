#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "render/gl_context.h"

namespace granbox::render {
namespace {

const char* gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "?";
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_)
      throw std::runtime_error(
          "renderer: OSMesa could not create an OpenGL 3.3 core context. Install Mesa's "
          "off-screen library (Debian: libosmesa6; Mesa >= 25.1 no longer ships OSMesa), or run "
          "without frames (turn [output] frames off).");
    make_current();
    description_ = std::string("OSMesa: ") + gl_string(GL_RENDERER) + ", " + gl_string(GL_VERSION);
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    // OSMesa needs a colour buffer to be current; all drawing goes to the renderer's FBO.
    if (!OSMesaMakeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, 4, 4))
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  }
  std::string description() const override { return description_; }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> dummy_ = std::vector<unsigned char>(4 * 4 * 4);
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace granbox::render
