#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::scene::gltf {

// A glTF 2.0 asset built in memory: one binary buffer that buffer views slice, accessors over the
// views, materials, meshes and a tree of named nodes; written as one .glb, or as .gltf JSON naming
// its .bin. Indices returned are the glTF indices of what was added (accessor 3, node 12, ...).
class Builder {
 public:
  // What a buffer view holds, as glTF tells the GPU.
  enum class Target { none = 0, vertices = 34962, indices = 34963 };

  // `bytes` appended to the buffer at a 4-byte boundary; the buffer view over them.
  int add_buffer_view(std::span<const std::byte> bytes, Target target);
  // Float accessors of `components` (1 SCALAR, 3 VEC3, 4 VEC4) per element, each over a view of
  // its own, with min and max (POSITION and animation input need them).
  int add_floats(std::span<const float> values, int components, Target target);
  int add_vec3s(std::span<const Eigen::Vector3f> values);
  int add_indices(std::span<const std::uint32_t> indices);  // triangle lists, UNSIGNED_INT

  // A metallic-roughness material of one colour, linear RGBA.
  int add_material(std::string_view name, const std::array<float, 4>& rgba);

  // A mesh of one triangle primitive over accessors already added (several meshes may share them, e.g.
  // the same unit cube in two materials).
  struct Primitive {
    int positions = -1;
    int normals = -1;
    int indices = -1;
    int material = -1;
  };
  int add_mesh(std::string_view name, const Primitive& primitive);

  // A node: its local transform (translation, then rotation, then scale, as glTF composes them) and
  // optionally a mesh; `parent` makes it a child, else it is a root of the scene.
  struct Node {
    std::string name;
    std::optional<int> mesh;
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  };
  int add_node(const Node& node, std::optional<int> parent = std::nullopt);

  // One animation of node translations: per track, keyframe times in seconds (increasing) and the
  // node's translation at each, interpolated LINEAR between them.
  struct TranslationTrack {
    int node = -1;
    std::vector<float> times;
    std::vector<Eigen::Vector3f> translations;
  };
  void add_animation(std::string_view name, std::span<const TranslationTrack> tracks);

  // The whole asset as one binary glTF file.
  std::string glb() const;
  // The JSON of a .gltf whose buffer is the file at `buffer_uri` (a relative URI, percent-encoded),
  // and the bytes to write there.
  std::string gltf_json(std::string_view buffer_uri) const;
  const std::string& buffer() const { return buffer_; }

 private:
  nlohmann::json document(std::optional<std::string_view> buffer_uri) const;

  std::string buffer_;
  nlohmann::json buffer_views_ = nlohmann::json::array();
  nlohmann::json accessors_ = nlohmann::json::array();
  nlohmann::json materials_ = nlohmann::json::array();
  nlohmann::json meshes_ = nlohmann::json::array();
  nlohmann::json nodes_ = nlohmann::json::array();
  nlohmann::json animations_ = nlohmann::json::array();
  std::vector<int> roots_;
};

// `name` as a relative URI: every byte but the unreserved ones (RFC 3986) percent-encoded.
std::string uri_encode(std::string_view name);

}  // namespace slalom::scene::gltf
