#define GL_GLEXT_PROTOTYPES 1
#include "render/gl_pipeline.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace granbox::render {
namespace {

// Flat triangles. The transform flips y so that GL row 0 holds the image's top row.
constexpr const char* flat_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 colour;
uniform vec4 to_clip;  // scale.xy, offset.xy
out vec4 vertex_colour;
void main() {
  vertex_colour = colour;
  gl_Position = vec4(position * to_clip.xy + to_clip.zw, 0.0, 1.0);
})";

constexpr const char* flat_fragment_shader = R"(#version 330 core
in vec4 vertex_colour;
out vec4 colour;
void main() { colour = vertex_colour; })";

// A capsule (disk when a == b) inside a box 1 px larger than the shape, covered by one
// triangle; the fragment shader turns the distance to the segment into coverage, which
// anti-aliases every edge. Disks have shaders of their own without the segment terms: for
// a == b those add exact zeros (u = (1, 0), v = (-0, 1), 0.5 (a + a) = a, h = 0), so the
// positions, distances and pixels are the capsule program's, bit for bit, at less work per
// fragment. The two share their inputs, outputs and the coverage-to-colour step.
constexpr const char* instance_vertex_head = R"(#version 330 core
layout(location = 0) in vec2 corner;   // triangle corner in box units
layout(location = 1) in vec4 ends;     // a.xy, b.xy (a disk: its centre twice)
layout(location = 2) in vec2 shape;    // radius, outline width in px
layout(location = 3) in vec4 fill;
layout(location = 4) in vec4 edge;
uniform vec4 to_clip;
uniform float px_per_unit;
out vec2 point;
flat out vec2 outline;
flat out vec4 fill_colour;
flat out vec4 edge_colour;
void pass_on(vec2 p) {
  point = p;
  outline = shape;
  fill_colour = fill;
  edge_colour = edge;
  gl_Position = vec4(p * to_clip.xy + to_clip.zw, 0.0, 1.0);
}
)";

constexpr const char* capsule_vertex_main = R"(flat out vec4 segment;
void main() {
  vec2 a = ends.xy, b = ends.zw;
  float len = length(b - a);
  vec2 u = len > 0.0 ? (b - a) / len : vec2(1.0, 0.0);
  vec2 v = vec2(-u.y, u.x);
  float pad = shape.x + 1.0 / px_per_unit;
  segment = ends;
  pass_on(0.5 * (a + b) + u * corner.x * (0.5 * len + pad) + v * corner.y * pad);
})";

constexpr const char* disk_vertex_main = R"(flat out vec2 centre;
void main() {
  float pad = shape.x + 1.0 / px_per_unit;
  centre = ends.xy;
  pass_on(ends.xy + corner * pad);
})";

constexpr const char* instance_fragment_head = R"(#version 330 core
in vec2 point;
flat in vec2 outline;
flat in vec4 fill_colour;
flat in vec4 edge_colour;
uniform float px_per_unit;
out vec4 colour;
// distance_px: from the shape's edge in px, < 0 inside.
void shade(float distance_px) {
  float coverage = clamp(0.5 - distance_px, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float interior = clamp(0.5 - (distance_px + outline.y), 0.0, 1.0);
  vec4 c = mix(edge_colour, fill_colour, interior);
  colour = vec4(c.rgb, c.a * coverage);
}
)";

constexpr const char* capsule_fragment_main = R"(flat in vec4 segment;
void main() {
  vec2 a = segment.xy, ab = segment.zw - segment.xy;
  float len2 = dot(ab, ab);
  float h = len2 > 0.0 ? clamp(dot(point - a, ab) / len2, 0.0, 1.0) : 0.0;
  shade((length(point - a - h * ab) - outline.x) * px_per_unit);
})";

constexpr const char* disk_fragment_main = R"(flat in vec2 centre;
void main() { shade((length(point - centre) - outline.x) * px_per_unit); })";

// One shader from its source in parts (a shared head, then its own part).
GLuint compile(GLenum type, std::initializer_list<const char*> parts) {
  const GLuint shader = glCreateShader(type);
  const std::vector<const char*> sources(parts);
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

GLuint link(std::initializer_list<const char*> vertex_parts,
            std::initializer_list<const char*> fragment_parts) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_parts);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_parts);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("renderer: shader program does not link: ") + log);
  }
  return program;
}

void float_attribute(GLuint index, int count, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, count, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(index, instanced ? 1 : 0);
}

void colour_attribute(GLuint index, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(index, instanced ? 1 : 0);
}

void set_transform(GLuint program, const ClipTransform& t) {
  glUniform4f(glGetUniformLocation(program, "to_clip"), t.scale_x, t.scale_y, t.offset_x,
              t.offset_y);
}

}  // namespace

GlPipeline::GlPipeline() {
  flat_program_ = link({flat_vertex_shader}, {flat_fragment_shader});
  capsule_program_ = link({instance_vertex_head, capsule_vertex_main},
                          {instance_fragment_head, capsule_fragment_main});
  disk_program_ =
      link({instance_vertex_head, disk_vertex_main}, {instance_fragment_head, disk_fragment_main});

  // One triangle enclosing the capsule's box [-1, 1] x [-1, 1] (twice its area): llvmpipe's
  // cost here is per triangle, not per pixel, so this beats a two-triangle quad by ~30%
  // (bench/RESULTS.md, "renderer").
  const float corners[] = {-2, -1, 2, -1, 0, 3};
  glGenBuffers(1, &corner_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, corner_buffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &colour_target_);
}

GlPipeline::~GlPipeline() {
  glDeleteRenderbuffers(1, &colour_target_);
  glDeleteFramebuffers(1, &framebuffer_);
  for (const auto* slots : {&flat_slots_, &capsule_slots_})
    for (const Slot& slot : *slots) {
      glDeleteBuffers(1, &slot.buffer);
      glDeleteVertexArrays(1, &slot.vao);
    }
  glDeleteBuffers(1, &corner_buffer_);
  glDeleteProgram(flat_program_);
  glDeleteProgram(capsule_program_);
  glDeleteProgram(disk_program_);
}

GlPipeline::Slot& GlPipeline::next_slot(std::vector<Slot>& slots, std::size_t& used, bool capsule) {
  if (used == slots.size()) {
    Slot slot;
    glGenVertexArrays(1, &slot.vao);
    glGenBuffers(1, &slot.buffer);
    glBindVertexArray(slot.vao);
    if (capsule) {
      glBindBuffer(GL_ARRAY_BUFFER, corner_buffer_);
      float_attribute(0, 2, 2 * sizeof(float), 0, false);
      glBindBuffer(GL_ARRAY_BUFFER, slot.buffer);
      float_attribute(1, 4, sizeof(Capsule), offsetof(Capsule, ax), true);
      float_attribute(2, 2, sizeof(Capsule), offsetof(Capsule, radius), true);
      colour_attribute(3, sizeof(Capsule), offsetof(Capsule, fill), true);
      colour_attribute(4, sizeof(Capsule), offsetof(Capsule, edge), true);
    } else {
      glBindBuffer(GL_ARRAY_BUFFER, slot.buffer);
      float_attribute(0, 2, sizeof(FlatVertex), offsetof(FlatVertex, x), false);
      colour_attribute(1, sizeof(FlatVertex), offsetof(FlatVertex, colour), false);
    }
    glBindVertexArray(0);
    slots.push_back(slot);
  }
  return slots[used++];
}

void GlPipeline::resize_target(int width, int height) {
  glBindRenderbuffer(GL_RENDERBUFFER, colour_target_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_target_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: cannot create a " + std::to_string(width) + "x" +
                             std::to_string(height) + " px colour target");
  width_ = width;
  height_ = height;
}

void GlPipeline::begin(int width, int height, Rgba clear) {
  if (width != width_ || height != height_) resize_target(width, height);
  flat_used_ = capsule_used_ = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void GlPipeline::draw_triangles(const std::vector<FlatVertex>& vertices,
                                const ClipTransform& transform) {
  if (vertices.empty()) return;
  glUseProgram(flat_program_);
  set_transform(flat_program_, transform);
  const Slot& slot = next_slot(flat_slots_, flat_used_, false);
  glBindVertexArray(slot.vao);
  glBindBuffer(GL_ARRAY_BUFFER, slot.buffer);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(FlatVertex), vertices.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

void GlPipeline::draw_capsules(const std::vector<Capsule>& capsules, const ClipTransform& transform,
                               float px_per_m) {
  draw_instances(capsule_program_, capsules, transform, px_per_m);
}

void GlPipeline::draw_disks(const std::vector<Capsule>& disks, const ClipTransform& transform,
                            float px_per_m) {
  draw_instances(disk_program_, disks, transform, px_per_m);
}

void GlPipeline::draw_instances(unsigned program, const std::vector<Capsule>& capsules,
                                const ClipTransform& transform, float px_per_m) {
  if (capsules.empty()) return;
  glUseProgram(program);
  set_transform(program, transform);
  glUniform1f(glGetUniformLocation(program, "px_per_unit"), px_per_m);
  const Slot& slot = next_slot(capsule_slots_, capsule_used_, true);
  glBindVertexArray(slot.vao);
  glBindBuffer(GL_ARRAY_BUFFER, slot.buffer);
  glBufferData(GL_ARRAY_BUFFER, capsules.size() * sizeof(Capsule), capsules.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, static_cast<GLsizei>(capsules.size()));
}

void GlPipeline::finish() { glFinish(); }

void GlPipeline::read(Image& image) {
  if (image.width != width_ || image.height != height_) image = Image(width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("renderer: glReadPixels failed");
}

}  // namespace granbox::render
