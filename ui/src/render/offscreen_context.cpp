#include "slalom/ui/render/offscreen_context.hpp"

#include "slalom/ui/render/renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <cstdio>
#include <cassert>
#include <stdexcept>
#include <string>

namespace slalom::ui {

namespace {


[[noreturn]] void fail(const std::string& step) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  throw std::runtime_error("offscreen OpenGL: " + step + " failed (EGL error " + code + ")");
}

}  // namespace

struct OffscreenContext::Impl {
  ViewSize size;
  int samples = 0;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint multisampled_fbo = 0, colour_ms = 0, depth_ms = 0;  // drawn into
  GLuint resolved_fbo = 0, colour = 0;                       // read back from
};

OffscreenContext::OffscreenContext(const ViewSize& size, int samples) : impl_(std::make_unique<Impl>()) {
  assert(samples >= 1);
  Impl& c = *impl_;
  c.size = size;
  c.samples = samples;
  const GLsizei storage_samples = samples > 1 ? samples : 0;  // 0: a plain single-sample buffer
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) fail("eglGetPlatformDisplayEXT lookup");
  c.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (c.display == EGL_NO_DISPLAY) fail("the Mesa surfaceless display");
  EGLint major = 0, minor = 0;
  if (eglInitialize(c.display, &major, &minor) != EGL_TRUE) fail("eglInitialize");
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) fail("eglBindAPI(OpenGL)");
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // Configless (EGL_KHR_no_config_context): there is no window surface to match.
  c.context = eglCreateContext(c.display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (c.context == EGL_NO_CONTEXT) fail("creating an OpenGL 3.3 core context");
  if (eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, c.context) != EGL_TRUE) fail("eglMakeCurrent");

  glGenRenderbuffers(1, &c.colour_ms);
  glBindRenderbuffer(GL_RENDERBUFFER, c.colour_ms);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_RGBA8, size.width_px, size.height_px);
  glGenRenderbuffers(1, &c.depth_ms);
  glBindRenderbuffer(GL_RENDERBUFFER, c.depth_ms);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_DEPTH_COMPONENT24, size.width_px, size.height_px);
  glGenFramebuffers(1, &c.multisampled_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, c.multisampled_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c.colour_ms);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, c.depth_ms);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("the multisampled framebuffer");

  glGenRenderbuffers(1, &c.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, c.colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width_px, size.height_px);
  glGenFramebuffers(1, &c.resolved_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, c.resolved_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c.colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("the resolve framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, c.multisampled_fbo);
}

OffscreenContext::~OffscreenContext() {
  Impl& c = *impl_;
  make_current();
  glDeleteFramebuffers(1, &c.multisampled_fbo);
  glDeleteFramebuffers(1, &c.resolved_fbo);
  for (GLuint rb : {c.colour_ms, c.depth_ms, c.colour}) glDeleteRenderbuffers(1, &rb);
  eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(c.display, c.context);
  // No eglTerminate: the display is one per process and shared by every OffscreenContext alive.
}

ViewSize OffscreenContext::size() const { return impl_->size; }

int OffscreenContext::samples() const { return impl_->samples; }

std::string OffscreenContext::gl_renderer() const {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", OpenGL " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

void OffscreenContext::make_current() {
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->multisampled_fbo);
}

void OffscreenContext::finish() { glFinish(); }

QImage OffscreenContext::read_image() {
  const Impl& c = *impl_;
  const GLint w = c.size.width_px, h = c.size.height_px;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, c.multisampled_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, c.resolved_fbo);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, c.resolved_fbo);
  QImage image(w, h, QImage::Format_RGBA8888);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  glBindFramebuffer(GL_FRAMEBUFFER, c.multisampled_fbo);
  // GL rows start at the bottom.
  return image.mirrored(false, true).convertToFormat(QImage::Format_RGB32);
}

QImage render_image(const RenderScene& scene, const Overlays& overlays, ViewPreset preset, const ViewSize& size) {
  return render_image(scene, overlays, fit_camera(course_extent(scene.course), preset, size.aspect()), size);
}

QImage render_image(const RenderScene& scene, const Overlays& overlays, const Camera& camera, const ViewSize& size) {
  OffscreenContext context(size, kScreenshotSamples);
  Renderer renderer;  // destroyed before the context
  renderer.set_scene(scene);
  renderer.set_overlays(overlays);
  renderer.render(camera, size);
  return context.read_image();
}

}  // namespace slalom::ui
