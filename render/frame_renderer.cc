#include "render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/base/error.h"
#include "render/bitmap_font.h"
#include "render/lighting.h"
#include "render/shaders.h"

namespace slidelab::render {

namespace {


GLuint Compile(const GlApi& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return shader;
}

GLuint Link(const GlApi& gl, const char* vertex, const char* fragment, std::initializer_list<const char*> attributes) {
  const GLuint program = gl.CreateProgram();
  const GLuint vs = Compile(gl, GL_VERTEX_SHADER, vertex), fs = Compile(gl, GL_FRAGMENT_SHADER, fragment);
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  GLuint location = 0;
  for (const char* name : attributes) gl.BindAttribLocation(program, location++, name);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader program does not link: ") + log);
  }
  return program;
}

void Attribute(const GlApi& gl, GLuint index, GLint components, GLsizei stride, std::size_t offset) {
  gl.EnableVertexAttribArray(index);
  gl.VertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

}  // namespace

FrameRenderer::FrameRenderer(const GlContext& context, int width, int height, int samples)
    : gl_(LoadGlApi(context)), width_(width), height_(height), samples_(samples) {
  GLint max_samples = 1, max_size = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (samples < 1 || samples > max_samples) {
    throw InputError("multisampling of " + std::to_string(samples) + " samples a pixel is not available (this context, " +
                     context.description() + ", allows 1.." + std::to_string(max_samples) + ")");
  }
  if (width < 16 || height < 16 || width > max_size || height > max_size) {
    throw InputError("frame size " + std::to_string(width) + "x" + std::to_string(height) + " must be 16.." +
                     std::to_string(max_size) + " pixels each way");
  }
  CreateTargets();
  CreatePrograms();
  CreateFontTexture();
  CheckGlError(gl_, "creating the frame renderer");
}

FrameRenderer::~FrameRenderer() {
  gl_.DeleteTextures(1, &font_texture_);
  gl_.DeleteBuffers(1, &scene_vbo_);
  gl_.DeleteBuffers(1, &overlay_vbo_);
  gl_.DeleteVertexArrays(1, &scene_vao_);
  gl_.DeleteVertexArrays(1, &overlay_vao_);
  gl_.DeleteProgram(scene_program_);
  gl_.DeleteProgram(overlay_program_);
  const GLuint renderbuffers[] = {draw_color_, draw_depth_, resolve_color_};
  gl_.DeleteRenderbuffers(3, renderbuffers);
  const GLuint framebuffers[] = {draw_fbo_, resolve_fbo_};
  gl_.DeleteFramebuffers(2, framebuffers);
}

void FrameRenderer::CreateTargets() {
  // Resolve target: the single-sampled colour the frame is read from.
  gl_.GenFramebuffers(1, &resolve_fbo_);
  gl_.GenRenderbuffers(1, &resolve_color_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
  if (samples_ > 1) {
    gl_.GenFramebuffers(1, &draw_fbo_);
    gl_.GenRenderbuffers(1, &draw_color_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, draw_color_);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color_);
  } else {
    draw_fbo_ = resolve_fbo_;  // draw straight into the read-back target
  }
  gl_.GenRenderbuffers(1, &draw_depth_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, draw_depth_);
  if (samples_ > 1) {
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_, height_);
  } else {
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  }
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth_);
  for (GLuint fbo : {resolve_fbo_, draw_fbo_}) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("off-screen framebuffer incomplete (status " + std::to_string(status) + ")");
    }
  }
  if (samples_ == 1) draw_fbo_ = resolve_fbo_;
}

void FrameRenderer::CreatePrograms() {
  scene_program_ = Link(gl_, shaders::kSceneVertex, shaders::kSceneFragment, {"position", "normal", "color"});
  scene_view_projection_ = gl_.GetUniformLocation(scene_program_, "view_projection");
  scene_eye_ = gl_.GetUniformLocation(scene_program_, "eye");
  gl_.UseProgram(scene_program_);
  const auto& key = Lighting::kKeyDirection;
  const auto& fill = Lighting::kFillDirection;
  gl_.Uniform3f(gl_.GetUniformLocation(scene_program_, "key_direction"), key[0], key[1], key[2]);
  gl_.Uniform3f(gl_.GetUniformLocation(scene_program_, "fill_direction"), fill[0], fill[1], fill[2]);
  gl_.Uniform4f(gl_.GetUniformLocation(scene_program_, "light_weights"), Lighting::kAmbient, Lighting::kKey,
                Lighting::kFill, Lighting::kSpecular);
  gl_.Uniform1f(gl_.GetUniformLocation(scene_program_, "shininess"), Lighting::kShininess);
  overlay_program_ = Link(gl_, shaders::kOverlayVertex, shaders::kOverlayFragment, {"pixel", "uv", "color"});
  overlay_size_ = gl_.GetUniformLocation(overlay_program_, "viewport_size");
  overlay_font_ = gl_.GetUniformLocation(overlay_program_, "font");

  gl_.GenVertexArrays(1, &scene_vao_);
  gl_.BindVertexArray(scene_vao_);
  gl_.GenBuffers(1, &scene_vbo_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, scene_vbo_);
  Attribute(gl_, 0, 3, sizeof(Vertex), offsetof(Vertex, position));
  Attribute(gl_, 1, 3, sizeof(Vertex), offsetof(Vertex, normal));
  Attribute(gl_, 2, 3, sizeof(Vertex), offsetof(Vertex, color));

  gl_.GenVertexArrays(1, &overlay_vao_);
  gl_.BindVertexArray(overlay_vao_);
  gl_.GenBuffers(1, &overlay_vbo_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  Attribute(gl_, 0, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, x));
  Attribute(gl_, 1, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, u));
  Attribute(gl_, 2, 4, sizeof(OverlayVertex), offsetof(OverlayVertex, color));
  gl_.BindVertexArray(0);
}

void FrameRenderer::CreateFontTexture() {
  const FontAtlas& font = BuiltinFont();
  gl_.GenTextures(1, &font_texture_);
  gl_.BindTexture(GL_TEXTURE_2D, font_texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.width, font.height, 0, GL_RED, GL_UNSIGNED_BYTE, font.coverage.data());
  // Nearest: each font pixel becomes a crisp block of scale x scale pixels.
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

namespace {

// The pixels (GL convention: origin at the frame's bottom left) a tile's scene covers: the bounds
// of its projected vertices, widened by 2 pixels for the anti-aliased edges and clipped to the
// tile. The whole tile when a vertex lies behind the camera.
PixelRect SceneRect(const TileDrawList& tile, int frame_height) {
  const PixelRect& v = tile.viewport;
  const PixelRect whole{v.x, frame_height - v.y - v.height, v.width, v.height};
  if (tile.scene.empty()) return {whole.x, whole.y, 0, 0};
  const Eigen::Matrix4f m = tile.camera.view_projection.cast<float>();
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const Vertex& vertex : tile.scene) {
    const Eigen::Vector4f clip = m * Eigen::Vector4f(vertex.position[0], vertex.position[1], vertex.position[2], 1.0f);
    if (!(clip.w() > 1e-6f)) return whole;
    const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  const auto clamp = [](float p, int lo, int hi) { return std::clamp(static_cast<int>(std::floor(p)), lo, hi); };
  const int left = clamp(whole.x + (x0 + 1) / 2 * whole.width - 2, whole.x, whole.x + whole.width);
  const int right = clamp(whole.x + (x1 + 1) / 2 * whole.width + 3, whole.x, whole.x + whole.width);
  const int bottom = clamp(whole.y + (y0 + 1) / 2 * whole.height - 2, whole.y, whole.y + whole.height);
  const int top = clamp(whole.y + (y1 + 1) / 2 * whole.height + 3, whole.y, whole.y + whole.height);
  return {left, bottom, right - left, top - bottom};
}

}  // namespace

void FrameRenderer::Draw(const std::vector<TileDrawList>& tiles) {
  // The whole frame starts as the level ground, the clear colour (lit as the shader would light
  // it): it covers most of the frame, and shading it would be most of the frame's cost on a
  // software rasterizer. It is cleared single-sampled; only the pixels each tile's scene covers go
  // through the multisampled target (its clear and resolve cost per pixel, four samples each), and
  // the overlays, flat and anti-aliased by their own shader, are drawn single-sampled after the
  // resolve.
  const auto ground = Lighting::LitColor(Palette::kGround, {0.0f, 0.0f, 1.0f});
  gl_.ClearColor(ground[0], ground[1], ground[2], 1.0f);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl_.Viewport(0, 0, width_, height_);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Clear(samples_ > 1 ? GL_COLOR_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // All tiles' triangles in one buffer upload, then one draw call per tile.
  std::vector<Vertex> scene;
  std::vector<OverlayVertex> overlay;
  std::vector<PixelRect> scene_rects;
  for (const auto& tile : tiles) {
    scene.insert(scene.end(), tile.scene.begin(), tile.scene.end());
    overlay.insert(overlay.end(), tile.overlay.vertices().begin(), tile.overlay.vertices().end());
    // Single-sampled, the bounds would save nothing: the scene goes straight to the frame.
    const PixelRect& v = tile.viewport;
    scene_rects.push_back(samples_ > 1 ? SceneRect(tile, height_) : PixelRect{v.x, height_ - v.y - v.height, v.width, v.height});
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.Disable(GL_BLEND);
  gl_.UseProgram(scene_program_);
  gl_.BindVertexArray(scene_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, scene_vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, scene.size() * sizeof(Vertex), scene.data(), GL_STREAM_DRAW);
  gl_.Enable(GL_SCISSOR_TEST);
  GLint first = 0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const TileDrawList& tile = tiles[i];
    const PixelRect& r = tile.viewport;
    const PixelRect& s = scene_rects[i];
    const auto count = static_cast<GLsizei>(tile.scene.size());
    if (s.width > 0 && s.height > 0) {
      gl_.Viewport(r.x, height_ - r.y - r.height, r.width, r.height);
      gl_.Scissor(s.x, s.y, s.width, s.height);
      if (samples_ > 1) gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      const Eigen::Matrix4f view_projection = tile.camera.view_projection.cast<float>();
      gl_.UniformMatrix4fv(scene_view_projection_, 1, GL_FALSE, view_projection.data());
      gl_.Uniform3f(scene_eye_, float(tile.camera.eye.x()), float(tile.camera.eye.y()), float(tile.camera.eye.z()));
      gl_.DrawArrays(GL_TRIANGLES, first, count);
    }
    first += count;
  }
  gl_.Disable(GL_SCISSOR_TEST);
  if (samples_ > 1) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    for (const PixelRect& s : scene_rects) {
      if (s.width <= 0 || s.height <= 0) continue;
      gl_.BlitFramebuffer(s.x, s.y, s.x + s.width, s.y + s.height, s.x, s.y, s.x + s.width, s.y + s.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }

  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.UseProgram(overlay_program_);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, font_texture_);
  gl_.Uniform1i(overlay_font_, 0);
  gl_.BindVertexArray(overlay_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, overlay.size() * sizeof(OverlayVertex), overlay.data(), GL_STREAM_DRAW);
  gl_.Enable(GL_SCISSOR_TEST);
  first = 0;
  for (const auto& tile : tiles) {
    const PixelRect& r = tile.viewport;
    gl_.Viewport(r.x, height_ - r.y - r.height, r.width, r.height);
    gl_.Scissor(r.x, height_ - r.y - r.height, r.width, r.height);
    gl_.Uniform2f(overlay_size_, float(r.width), float(r.height));
    const auto count = static_cast<GLsizei>(tile.overlay.vertices().size());
    gl_.DrawArrays(GL_TRIANGLES, first, count);
    first += count;
  }
  gl_.BindVertexArray(0);
  gl_.Disable(GL_SCISSOR_TEST);
  CheckGlError(gl_, "drawing a frame");
}

void FrameRenderer::ReadBack(Image* image) {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  readback_.resize(row * height_);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, readback_.data());
  CheckGlError(gl_, "reading a frame back");
  image->width = width_;
  image->height = height_;
  image->rgb.resize(row * height_);
  // GL rows run bottom to top; images run top to bottom.
  for (int y = 0; y < height_; ++y) std::memcpy(image->rgb.data() + y * row, readback_.data() + (height_ - 1 - y) * row, row);
}

void FrameRenderer::ReadBackRgba(std::vector<std::uint8_t>* rgba) {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  rgba->resize(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba->data());
  CheckGlError(gl_, "reading a frame back");
}

}  // namespace slidelab::render
