#pragma once

// The one OpenGL 3.3 core renderer of Slalom Studio. It draws into whatever framebuffer is bound in the
// current context: the Viewport's (QOpenGLWidget) or an OffscreenContext's (EGL, headless). It calls GL
// through libOpenGL (glvnd), which dispatches to the current context whether GLX or EGL made it.
//
// Data is uploaded when it is set, not per frame: render() with unchanged inputs only issues draw calls.
// Every member function needs the context that constructed the renderer to be current.

#include "slalom/scene/item_ref.hpp"
#include "slalom/ui/render/camera.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace slalom::ui {

class Renderer {
 public:
  Renderer();  // throws std::runtime_error when a shader fails to build (message has the GL log)
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void set_scene(const RenderScene& scene);  // = set_course + set_meshes + set_voxels
  // Cheap: gates, boxes, spheres and markers are unit shapes placed per draw.
  void set_course(const scene::Course& course);
  void set_meshes(const std::map<std::string, TriangleMesh>& meshes);
  void set_voxels(const std::vector<Voxel>& voxels);
  void set_overlays(const Overlays& overlays);
  // Draws the overlays' aircraft with this mesh (nose along +x, length 1, centred) instead of the glyph.
  void set_aircraft_mesh(const TriangleMesh& mesh);
  void set_selection(std::optional<scene::ItemRef> item);
  void set_highlighted(std::vector<scene::ItemRef> items);

  // Clears and draws the whole view into the bound framebuffer of `size`.
  void render(const Camera& camera, const ViewSize& size);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slalom::ui
