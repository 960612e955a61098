#pragma once

// Headless OpenGL: an EGL context on Mesa's surfaceless platform (no X server, no DISPLAY) with a
// multisampled framebuffer object, and the course rendered through it to an image.

#include "slalom/ui/render/camera.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <QImage>

#include <memory>
#include <string>

namespace slalom::ui {

// Multisampling of `slalom render`'s images.
inline constexpr int kScreenshotSamples = 4;

class OffscreenContext {
 public:
  // Creates an OpenGL 3.3 core context, makes it current on this thread and binds a framebuffer of `size`
  // with `samples` samples per pixel (1: no multisampling). Throws std::runtime_error naming the EGL or GL
  // step that failed.
  OffscreenContext(const ViewSize& size, int samples);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  ViewSize size() const;
  int samples() const;
  std::string gl_renderer() const;  // GL_RENDERER and GL_VERSION, e.g. for benchmark records
  // Makes the context current and binds its framebuffer (for drawing after another context was current).
  void make_current();
  // Waits for drawing to finish (for timing) without reading pixels back.
  void finish();
  // Resolves the multisampled framebuffer and reads it back, top row first.
  QImage read_image();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The view the CLI renders: the course framed from `preset`, with the overlays, as an image.
QImage render_image(const RenderScene& scene, const Overlays& overlays, ViewPreset preset, const ViewSize& size);
// The same from a given camera (slalom render --mode inspector frames the inspected cell).
QImage render_image(const RenderScene& scene, const Overlays& overlays, const Camera& camera, const ViewSize& size);

}  // namespace slalom::ui
