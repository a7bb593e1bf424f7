#pragma once
// Draws frames off-screen into framebuffer objects (multisampled when asked, resolved by a blit) and
// reads them back as RGB images. Each tile of a frame has its own viewport, camera, scene triangles
// and 2D overlay. Needs the GL context current on the calling thread.

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/scene_mesh.h"

namespace slidelab::render {

struct TileDrawList {
  PixelRect viewport;          // in the frame, pixels from its top-left corner
  Camera camera;
  std::vector<Vertex> scene;   // world-space triangles, lit
  Overlay overlay;             // tile pixels, drawn over the scene
};

class FrameRenderer {
 public:
  // `samples` per pixel: 1 for none, else 2..GL_MAX_SAMPLES (throws InputError beyond it).
  FrameRenderer(const GlContext& context, int width, int height, int samples);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  void Draw(const std::vector<TileDrawList>& tiles);
  // The frame last drawn, top row first.
  void ReadBack(Image* image);
  // The same as OpenGL holds it, RGBA and the bottom row first (PixelLayout::kRgbaBottomUp): read
  // without conversion or flip, for the video encoder to convert on its own thread.
  void ReadBackRgba(std::vector<std::uint8_t>* rgba);
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void CreateTargets();
  void CreatePrograms();
  void CreateFontTexture();
  GlApi gl_;
  int width_, height_, samples_;
  GLuint draw_fbo_ = 0, resolve_fbo_ = 0;
  GLuint draw_color_ = 0, draw_depth_ = 0, resolve_color_ = 0;
  GLuint scene_program_ = 0, overlay_program_ = 0;
  GLuint scene_vao_ = 0, scene_vbo_ = 0, overlay_vao_ = 0, overlay_vbo_ = 0, font_texture_ = 0;
  GLint scene_view_projection_ = -1, scene_eye_ = -1, overlay_size_ = -1, overlay_font_ = -1;
  std::vector<std::uint8_t> readback_;
};

}  // namespace slidelab::render
