#include "slalom/ui/render/renderer.hpp"

#include "shapes.hpp"
#include "stroke_font.hpp"

#include "slalom/planning/angle_constants.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

namespace slalom::ui {

namespace {

using render::LitVertex;

// 16 bytes: vertex fetch is a large part of drawing 100,000 tree segments on llvmpipe.
struct LineVertex {
  Eigen::Vector3f position;
  std::array<std::uint8_t, 4> rgba;
};

LineVertex line_vertex(const Eigen::Vector3f& position, const Eigen::Vector4f& rgba) {
  const auto byte = [](float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  return {position, {byte(rgba[0]), byte(rgba[1]), byte(rgba[2]), byte(rgba[3])}};
}

// The palette: dark background, warm gates, cool obstacles; selection cyan, problems red.
const Eigen::Vector4f kBackground(0.11f, 0.12f, 0.15f, 1.0f);
const Eigen::Vector4f kGridMinor(0.24f, 0.26f, 0.30f, 1.0f);
const Eigen::Vector4f kGridMajor(0.36f, 0.38f, 0.44f, 1.0f);
const Eigen::Vector4f kWorldEdge(0.62f, 0.64f, 0.70f, 1.0f);
const Eigen::Vector4f kScaleBar(0.90f, 0.90f, 0.92f, 1.0f);
const Eigen::Vector4f kGate(1.00f, 0.55f, 0.10f, 1.0f);
const Eigen::Vector4f kGateArrow(1.00f, 0.85f, 0.30f, 1.0f);
const Eigen::Vector4f kKnownObstacle(0.56f, 0.62f, 0.72f, 1.0f);
const Eigen::Vector4f kUnknownObstacle(0.75f, 0.45f, 0.95f, 0.35f);
const Eigen::Vector4f kVoxel(0.50f, 0.66f, 0.46f, 1.0f);
const Eigen::Vector4f kStart(0.25f, 0.85f, 0.35f, 1.0f);
const Eigen::Vector4f kAircraft(0.95f, 0.95f, 0.98f, 1.0f);
const Eigen::Vector4f kSelected(0.25f, 0.85f, 1.00f, 1.0f);
const Eigen::Vector4f kHighlighted(1.00f, 0.22f, 0.25f, 1.0f);
const Eigen::Vector4f kLabel(1.0f, 1.0f, 1.0f, 1.0f);

constexpr float kGateTube = 0.1f;        // hoop tube radius over gate radius
constexpr float kPolylineWidthPx = 3.0f;
constexpr float kGateNumberPx = 16.0f;
constexpr float kLabelPx = 12.0f;

const char* const kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_instance;  // voxels: centre xyz, size w
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform bool u_instanced;
uniform vec2 u_height_range;  // voxels: the map's lowest and highest centre
out vec3 v_normal;
out vec3 v_world;
out float v_height;  // voxels: 0 at the lowest, 1 at the highest
void main() {
  // Voxels: u_model is the map's turn (yaw_deg), so each cube lies as the planner's map has it.
  vec3 world = u_instanced ? a_instance.xyz + mat3(u_model) * (a_position * a_instance.w) : (u_model * vec4(a_position, 1.0)).xyz;
  v_normal = u_normal_matrix * a_normal;
  v_world = world;
  v_height = u_instanced ? clamp((a_instance.z - u_height_range.x) / max(u_height_range.y - u_height_range.x, 1e-3), 0.0, 1.0) : 0.0;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";

// Two-sided: a sun from the south-east above plus a headlight, so every face the eye sees has shading.
const char* const kLitFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
in float v_height;
uniform vec4 u_rgba;
uniform vec3 u_eye;
uniform bool u_by_height;  // OctoMap voxels, coloured by height as octovis does: blue low ... red high
out vec4 frag;
vec3 height_colour(float t) {
  float h = (1.0 - t) * 4.0;  // hue from red (0) to blue (4) in sixths of the circle
  vec3 k = clamp(abs(mod(h + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(1.0), k, 0.8);
}
void main() {
  vec3 to_eye = normalize(u_eye - v_world);
  vec3 n = normalize(v_normal);
  if (dot(n, to_eye) < 0.0) n = -n;
  float sun = max(dot(n, normalize(vec3(0.4, -0.3, 0.85))), 0.0);
  float head = max(dot(n, to_eye), 0.0);
  vec3 base = u_by_height ? height_colour(v_height) : u_rgba.rgb;
  frag = vec4(min(base * (0.25 + 0.5 * sun + 0.35 * head), vec3(1.0)), u_rgba.a);
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_rgba;
uniform mat4 u_view_proj;
uniform vec4 u_tint;
uniform float u_point_size;
flat out vec4 v_rgba;  // every line and point has one colour: no interpolation to set up or evaluate
void main() {
  gl_Position = u_view_proj * vec4(a_position, 1.0);
  gl_PointSize = u_point_size;
  v_rgba = a_rgba * u_tint;
}
)";

const char* const kLineFragment = R"(#version 330 core
flat in vec4 v_rgba;
out vec4 frag;
void main() { frag = v_rgba; }
)";

// Round points. A separate program: a shader that can discard loses early depth testing.
const char* const kPointFragment = R"(#version 330 core
flat in vec4 v_rgba;
out vec4 frag;
void main() {
  if (length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  frag = v_rgba;
}
)";

GLuint compile_shader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("renderer: shader ") + name + " does not compile: " + log);
  }
  return shader;
}

GLuint link_program(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = compile_shader(GL_FRAGMENT_SHADER, fragment, name);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("renderer: program ") + name + " does not link: " + log);
  }
  return program;
}

// A vertex array with one buffer; `lit` picks the attribute layout.
struct Buffer {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLsizei count = 0;

  void create(bool lit) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    if (lit) {
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LitVertex), reinterpret_cast<void*>(offsetof(LitVertex, position)));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LitVertex), reinterpret_cast<void*>(offsetof(LitVertex, normal)));
    } else {
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, position)));
      glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, rgba)));
    }
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glBindVertexArray(0);
  }

  template <class Vertex>
  void upload(const std::vector<Vertex>& vertices, GLenum usage) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), usage);
    count = static_cast<GLsizei>(vertices.size());
  }

  void destroy() {
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    vao = vbo = 0;
  }
};

Buffer lit_buffer(const std::vector<LitVertex>& vertices) {
  Buffer b;
  b.create(true);
  b.upload(vertices, GL_STATIC_DRAW);
  return b;
}

Eigen::Affine3d oriented_frame(const Eigen::Vector3d& position, double yaw, double pitch) {
  // +x of the frame becomes the direction (cos p cos y, cos p sin y, sin p).
  return Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY());
}

double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

std::string scale_text(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, metres >= 1.0 ? "%.0f m" : "%.2g m", metres);
  return text;
}

}  // namespace

struct Renderer::Impl {
  GLuint lit = 0;
  GLuint line = 0;
  GLuint point = 0;
  Buffer cube, sphere, gate_hoop, gate_arrow, glyph;
  std::optional<Buffer> aircraft_mesh;
  std::map<std::string, Buffer> meshes;
  GLuint voxel_vao = 0, voxel_instances = 0;
  GLsizei voxel_count = 0;
  Eigen::Vector2f voxel_heights = Eigen::Vector2f::Zero();  // lowest and highest voxel centre
  Buffer grid;  // grid lines and world edges, then the scale bar's last kScaleBarVertices
  static constexpr GLsizei kScaleBarVertices = 6;
  Buffer polylines, segments, points, text;
  std::vector<GLint> polyline_first;
  std::vector<GLsizei> polyline_count;

  scene::Course course;
  std::optional<scene::ItemRef> selection;
  std::vector<scene::ItemRef> highlighted;
  std::vector<Label> overlay_labels;
  std::optional<Eigen::Vector3d> aircraft_position;
  Eigen::Vector3d aircraft_direction{1, 0, 0};
  float point_size_px = 6.0f;

  Eigen::Vector4f colour_of(const scene::ItemRef& item, const Eigen::Vector4f& base) const {
    Eigen::Vector4f c = base;
    if (selection == item) {
      c.head<3>() = kSelected.head<3>();
    } else if (std::find(highlighted.begin(), highlighted.end(), item) != highlighted.end()) {
      c.head<3>() = kHighlighted.head<3>();
    }
    return c;
  }

  GLint uniform(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }

  void draw_lit(const Buffer& b, const Eigen::Affine3d& model, const Eigen::Vector4f& rgba) const {
    const Eigen::Matrix4f m = model.matrix().cast<float>();
    const Eigen::Matrix3f n = model.linear().inverse().transpose().cast<float>();
    glUniformMatrix4fv(uniform(lit, "u_model"), 1, GL_FALSE, m.data());
    glUniformMatrix3fv(uniform(lit, "u_normal_matrix"), 1, GL_FALSE, n.data());
    glUniform4fv(uniform(lit, "u_rgba"), 1, rgba.data());
    glBindVertexArray(b.vao);
    glDrawArrays(GL_TRIANGLES, 0, b.count);
  }

  void rebuild_grid() {
    const scene::WorldBounds& w = course.world;
    const double s = grid_spacing(w);
    const float z = static_cast<float>(w.min.z());
    std::vector<LineVertex> v;
    const auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector4f& c) {
      v.push_back(line_vertex(a.cast<float>(), c));
      v.push_back(line_vertex(b.cast<float>(), c));
    };
    for (int axis = 0; axis < 2; ++axis) {
      const int other = 1 - axis;
      for (double t = std::ceil(w.min[axis] / s) * s; t <= w.max[axis] + 1e-9; t += s) {
        Eigen::Vector3d a(0, 0, z), b(0, 0, z);
        a[axis] = b[axis] = t;
        a[other] = w.min[other];
        b[other] = w.max[other];
        const bool major = std::lround(t / s) % 5 == 0;
        add(a, b, major ? kGridMajor : kGridMinor);
      }
    }
    const Eigen::AlignedBox3d box = world_box(course);
    constexpr std::array<std::pair<int, int>, 12> kEdges{
        {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
    for (const auto& [i, j] : kEdges) {
      add(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)),
          box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(j)), kWorldEdge);
    }
    // The scale bar below the south-west corner: one grid cell long, with end ticks.
    const Eigen::Vector3d bar0(w.min.x(), w.min.y() - 0.6 * s, z), bar1 = bar0 + Eigen::Vector3d(s, 0, 0);
    const Eigen::Vector3d tick(0, 0.2 * s, 0);
    add(bar0, bar1, kScaleBar);
    add(bar0 - tick, bar0 + tick, kScaleBar);
    add(bar1 - tick, bar1 + tick, kScaleBar);
    grid.upload(v, GL_STATIC_DRAW);
  }

  // Screen-space labels: gate order numbers, the grid scale, the overlay labels.
  void draw_labels(const Camera& camera, const ViewSize& size) {
    std::vector<LineVertex> v;
    const auto add_text = [&](const Eigen::Vector3d& world, const std::string& s, float height_px,
                              const Eigen::Vector4f& rgba, float drop_px) {
      const auto at = camera.project(world, size);
      if (!at) return;
      const Eigen::Vector2f anchor = at->cast<float>() + Eigen::Vector2f(0.0f, drop_px);
      for (const Eigen::Vector2f& p : render::stroke_text(s, anchor, height_px)) v.push_back(line_vertex({p.x(), p.y(), 0.0f}, rgba));
    };
    for (std::size_t i = 0; i < course.gates.size(); ++i) {
      const scene::Gate& g = course.gates[i];
      add_text(g.position + Eigen::Vector3d(0, 0, g.radius * 1.3), std::to_string(i + 1), kGateNumberPx,
               colour_of({scene::ItemRef::Kind::gate, static_cast<int>(i)}, kLabel), 0.0f);
    }
    const double s = grid_spacing(course.world);
    add_text(Eigen::Vector3d(course.world.min.x() + s / 2, course.world.min.y() - 0.6 * s, course.world.min.z()),
             scale_text(s), kLabelPx, kScaleBar, kLabelPx + 10.0f);
    for (const Label& l : overlay_labels) add_text(l.position.cast<double>(), l.text, kLabelPx, l.rgba, 0.0f);
    if (v.empty()) return;
    text.upload(v, GL_STREAM_DRAW);

    // Pixels (y down) to clip space.
    Eigen::Matrix4f pixels = Eigen::Matrix4f::Identity();
    pixels(0, 0) = 2.0f / static_cast<float>(size.width_px);
    pixels(1, 1) = -2.0f / static_cast<float>(size.height_px);
    pixels(0, 3) = -1.0f;
    pixels(1, 3) = 1.0f;
    glUniformMatrix4fv(uniform(line, "u_view_proj"), 1, GL_FALSE, pixels.data());
    glBindVertexArray(text.vao);
    // A dark outline first keeps labels readable over bright geometry.
    glUniform4f(uniform(line, "u_tint"), 0.0f, 0.0f, 0.0f, 0.85f);
    glLineWidth(4.0f);
    glDrawArrays(GL_LINES, 0, text.count);
    glUniform4f(uniform(line, "u_tint"), 1.0f, 1.0f, 1.0f, 1.0f);
    glLineWidth(2.0f);
    glDrawArrays(GL_LINES, 0, text.count);
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.lit = link_program(kLitVertex, kLitFragment, "lit");
  r.line = link_program(kLineVertex, kLineFragment, "line");
  r.point = link_program(kLineVertex, kPointFragment, "point");
  r.cube = lit_buffer(render::unit_cube());
  r.sphere = lit_buffer(render::unit_sphere());
  r.gate_hoop = lit_buffer(render::hoop(kGateTube));
  r.gate_arrow = lit_buffer(render::arrow());
  r.glyph = lit_buffer(render::aircraft_glyph());
  for (Buffer* b : {&r.grid, &r.polylines, &r.segments, &r.points, &r.text}) b->create(false);

  // Voxels: the cube's vertices, one instance (centre, size) per voxel.
  glGenVertexArrays(1, &r.voxel_vao);
  glGenBuffers(1, &r.voxel_instances);
  glBindVertexArray(r.voxel_vao);
  glBindBuffer(GL_ARRAY_BUFFER, r.cube.vbo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LitVertex), reinterpret_cast<void*>(offsetof(LitVertex, position)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LitVertex), reinterpret_cast<void*>(offsetof(LitVertex, normal)));
  glBindBuffer(GL_ARRAY_BUFFER, r.voxel_instances);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Voxel), nullptr);
  glVertexAttribDivisor(2, 1);
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  glBindVertexArray(0);
  r.rebuild_grid();
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  for (Buffer* b : {&r.cube, &r.sphere, &r.gate_hoop, &r.gate_arrow, &r.glyph, &r.grid, &r.polylines, &r.segments,
                    &r.points, &r.text}) {
    b->destroy();
  }
  for (auto& [file, b] : r.meshes) b.destroy();
  if (r.aircraft_mesh) r.aircraft_mesh->destroy();
  glDeleteBuffers(1, &r.voxel_instances);
  glDeleteVertexArrays(1, &r.voxel_vao);
  glDeleteProgram(r.lit);
  glDeleteProgram(r.line);
  glDeleteProgram(r.point);
}

void Renderer::set_scene(const RenderScene& scene) {
  set_course(scene.course);
  set_meshes(scene.meshes);
  set_voxels(scene.voxels);
}

void Renderer::set_course(const scene::Course& course) {
  const bool world_changed = !(course.world == impl_->course.world);
  impl_->course = course;
  if (world_changed) impl_->rebuild_grid();
}

void Renderer::set_meshes(const std::map<std::string, TriangleMesh>& meshes) {
  for (auto& [file, b] : impl_->meshes) b.destroy();
  impl_->meshes.clear();
  for (const auto& [file, mesh] : meshes) impl_->meshes.emplace(file, lit_buffer(render::flat_triangles(mesh)));
}

void Renderer::set_voxels(const std::vector<Voxel>& voxels) {
  static_assert(sizeof(Voxel) == 4 * sizeof(float), "the instance attribute reads centre and size as one vec4");
  glBindBuffer(GL_ARRAY_BUFFER, impl_->voxel_instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(voxels.size() * sizeof(Voxel)), voxels.data(), GL_STATIC_DRAW);
  impl_->voxel_count = static_cast<GLsizei>(voxels.size());
  impl_->voxel_heights = {std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()};
  for (const Voxel& v : voxels) {
    impl_->voxel_heights.x() = std::min(impl_->voxel_heights.x(), v.center.z());
    impl_->voxel_heights.y() = std::max(impl_->voxel_heights.y(), v.center.z());
  }
}

void Renderer::set_overlays(const Overlays& overlays) {
  Impl& r = *impl_;
  std::vector<LineVertex> v;
  r.polyline_first.clear();
  r.polyline_count.clear();
  for (const Polyline& p : overlays.polylines) {
    r.polyline_first.push_back(static_cast<GLint>(v.size()));
    r.polyline_count.push_back(static_cast<GLsizei>(p.points.size()));
    for (const auto& q : p.points) v.push_back(line_vertex(q, p.rgba));
  }
  r.polylines.upload(v, GL_STATIC_DRAW);

  const auto coloured = [](const std::vector<Eigen::Vector3f>& positions, const std::vector<Eigen::Vector4f>& rgba,
                           std::size_t per_colour) {
    assert(rgba.empty() || rgba.size() * per_colour == positions.size());
    std::vector<LineVertex> out(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      out[i] = line_vertex(positions[i], rgba.empty() ? Eigen::Vector4f(1, 1, 1, 1) : rgba[i / per_colour]);
    }
    return out;
  };
  assert(overlays.segments.size() % 2 == 0);
  r.segments.upload(coloured(overlays.segments, overlays.segment_rgba, 2), GL_STATIC_DRAW);
  r.points.upload(coloured(overlays.points, overlays.point_rgba, 1), GL_STATIC_DRAW);
  r.point_size_px = overlays.point_size_px;
  r.overlay_labels = overlays.labels;
  r.aircraft_position = overlays.aircraft_position;
  r.aircraft_direction = overlays.aircraft_direction;
}

void Renderer::set_aircraft_mesh(const TriangleMesh& mesh) {
  if (impl_->aircraft_mesh) impl_->aircraft_mesh->destroy();
  impl_->aircraft_mesh = lit_buffer(render::flat_triangles(mesh));
}

void Renderer::set_selection(std::optional<scene::ItemRef> item) { impl_->selection = item; }

void Renderer::set_highlighted(std::vector<scene::ItemRef> items) { impl_->highlighted = std::move(items); }

void Renderer::render(const Camera& camera, const ViewSize& size) {
  Impl& r = *impl_;
  const scene::Course& c = r.course;
  using Kind = scene::ItemRef::Kind;

  glViewport(0, 0, size.width_px, size.height_px);
  glClearColor(kBackground.x(), kBackground.y(), kBackground.z(), kBackground.w());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The frame stays opaque: a translucent line or obstacle blends into the colour only. Its alpha in the
  // framebuffer would reach the window compositor (QOpenGLWidget) and a PNG, tinting what is behind.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_PROGRAM_POINT_SIZE);
  const Eigen::Matrix4f view_proj = (camera.projection_matrix(size.aspect()) * camera.view_matrix()).cast<float>();

  // Grid, world box, scale bar.
  glUseProgram(r.line);
  glUniformMatrix4fv(r.uniform(r.line, "u_view_proj"), 1, GL_FALSE, view_proj.data());
  glUniform4f(r.uniform(r.line, "u_tint"), 1, 1, 1, 1);
  glBindVertexArray(r.grid.vao);
  glLineWidth(1.0f);
  glDrawArrays(GL_LINES, 0, r.grid.count - Impl::kScaleBarVertices);
  glLineWidth(2.0f);
  glDrawArrays(GL_LINES, r.grid.count - Impl::kScaleBarVertices, Impl::kScaleBarVertices);

  // Lit solids: gates, start, known obstacles, voxels, the aircraft.
  glUseProgram(r.lit);
  glUniformMatrix4fv(r.uniform(r.lit, "u_view_proj"), 1, GL_FALSE, view_proj.data());
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  glUniform3fv(r.uniform(r.lit, "u_eye"), 1, eye.data());
  glUniform1i(r.uniform(r.lit, "u_instanced"), GL_FALSE);
  glVertexAttrib4f(2, 0, 0, 0, 1);
  for (std::size_t i = 0; i < c.gates.size(); ++i) {
    const scene::Gate& g = c.gates[i];
    const scene::ItemRef ref{Kind::gate, static_cast<int>(i)};
    const Eigen::Affine3d frame = oriented_frame(g.position, deg_to_rad(g.yaw_deg), deg_to_rad(g.pitch_deg));
    r.draw_lit(r.gate_hoop, frame * Eigen::Scaling(g.radius), r.colour_of(ref, kGate));
    r.draw_lit(r.gate_arrow, frame * Eigen::Translation3d(-0.4 * g.radius, 0, 0) * Eigen::Scaling(1.6 * g.radius),
               r.colour_of(ref, kGateArrow));
  }
  const double marker = marker_length(c);
  r.draw_lit(r.glyph,
             oriented_frame(c.start.position, deg_to_rad(c.start.yaw_deg), deg_to_rad(c.start.pitch_deg)) *
                 Eigen::Translation3d(-0.5 * marker, 0, 0) * Eigen::Scaling(marker),
             r.colour_of({Kind::start, 0}, kStart));
  if (r.aircraft_position) {
    const Eigen::Vector3d d = r.aircraft_direction.normalized();
    const Eigen::Affine3d frame =
        oriented_frame(*r.aircraft_position, std::atan2(d.y(), d.x()), std::asin(std::clamp(d.z(), -1.0, 1.0)));
    if (r.aircraft_mesh) {
      r.draw_lit(*r.aircraft_mesh, frame * Eigen::Scaling(marker), kAircraft);
    } else {
      r.draw_lit(r.glyph, frame * Eigen::Translation3d(-0.5 * marker, 0, 0) * Eigen::Scaling(marker), kAircraft);
    }
  }
  const auto draw_obstacles = [&](bool known) {
    for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
      const scene::Obstacle& o = c.obstacles[i];
      if (o.known != known) continue;
      const Eigen::Vector4f rgba = r.colour_of({Kind::obstacle, static_cast<int>(i)}, known ? kKnownObstacle : kUnknownObstacle);
      if (const auto* b = std::get_if<scene::BoxShape>(&o.shape)) {
        r.draw_lit(r.cube, Eigen::Translation3d((b->min + b->max) / 2) * Eigen::Scaling(Eigen::Vector3d(b->max - b->min)), rgba);
      } else if (const auto* s = std::get_if<scene::SphereShape>(&o.shape)) {
        r.draw_lit(r.sphere, Eigen::Translation3d(s->center) * Eigen::Scaling(s->radius), rgba);
      } else if (const auto* m = std::get_if<scene::MeshShape>(&o.shape)) {
        const auto mesh = r.meshes.find(m->file);
        if (mesh != r.meshes.end()) {
          r.draw_lit(mesh->second, mesh_transform(*m), rgba);
        } else {
          r.draw_lit(r.cube, Eigen::Translation3d(m->translate) * Eigen::Scaling(placeholder_mesh_size(*m)), rgba);
        }
      }
    }
  };
  draw_obstacles(true);
  if (r.voxel_count > 0) {
    glUniform1i(r.uniform(r.lit, "u_instanced"), GL_TRUE);
    glUniform1i(r.uniform(r.lit, "u_by_height"), GL_TRUE);
    glUniform2fv(r.uniform(r.lit, "u_height_range"), 1, r.voxel_heights.data());
    glUniform4fv(r.uniform(r.lit, "u_rgba"), 1, kVoxel.data());
    const double yaw_deg = r.course.octomap ? r.course.octomap->yaw_deg : 0.0;
    const Eigen::Matrix4f turn = Eigen::Affine3d(Eigen::AngleAxisd(yaw_deg * planning::kDegToRad, Eigen::Vector3d::UnitZ())).matrix().cast<float>();
    const Eigen::Matrix3f normal_turn = turn.topLeftCorner<3, 3>();  // a rotation is its own inverse transpose
    glUniformMatrix4fv(r.uniform(r.lit, "u_model"), 1, GL_FALSE, turn.data());
    glUniformMatrix3fv(r.uniform(r.lit, "u_normal_matrix"), 1, GL_FALSE, normal_turn.data());
    glBindVertexArray(r.voxel_vao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, r.cube.count, r.voxel_count);
    glUniform1i(r.uniform(r.lit, "u_instanced"), GL_FALSE);
    glUniform1i(r.uniform(r.lit, "u_by_height"), GL_FALSE);
  }

  // Overlays: polylines thick, tree segments thin, points round.
  glUseProgram(r.line);
  if (!r.polyline_first.empty()) {
    glBindVertexArray(r.polylines.vao);
    glLineWidth(kPolylineWidthPx);
    glMultiDrawArrays(GL_LINE_STRIP, r.polyline_first.data(), r.polyline_count.data(),
                      static_cast<GLsizei>(r.polyline_first.size()));
  }
  if (r.segments.count > 0) {
    glBindVertexArray(r.segments.vao);
    glLineWidth(1.0f);
    // Search trees are dense 1 px lines: single-sample coverage costs llvmpipe about 40 % less than 4x
    // multisampled coverage, and aliasing hardly shows in them.
    glDisable(GL_MULTISAMPLE);
    glDrawArrays(GL_LINES, 0, r.segments.count);
    glEnable(GL_MULTISAMPLE);
  }
  if (r.points.count > 0) {
    glUseProgram(r.point);
    glUniformMatrix4fv(r.uniform(r.point, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    glUniform4f(r.uniform(r.point, "u_tint"), 1, 1, 1, 1);
    glUniform1f(r.uniform(r.point, "u_point_size"), r.point_size_px);
    glBindVertexArray(r.points.vao);
    glDrawArrays(GL_POINTS, 0, r.points.count);
  }

  // Unknown obstacles last, translucent, without hiding what is behind them.
  glUseProgram(r.lit);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  draw_obstacles(false);

  glUseProgram(r.line);
  glDisable(GL_DEPTH_TEST);
  r.draw_labels(camera, size);

  // Leave the state a host (QOpenGLWidget's compositor) expects.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glLineWidth(1.0f);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace slalom::ui
