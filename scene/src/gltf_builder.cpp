#include "gltf_builder.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

namespace slalom::scene::gltf {

namespace {

constexpr int kComponentFloat = 5126;
constexpr int kComponentUnsignedInt = 5125;

const char* accessor_type(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
  }
  assert(!"gltf: 1 to 4 components");
  return "SCALAR";
}

void append_u32(std::string& out, std::uint32_t v) {
  const char bytes[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff), static_cast<char>((v >> 16) & 0xff),
                         static_cast<char>((v >> 24) & 0xff)};
  out.append(bytes, 4);
}

// JSON never fails on a name that is not UTF-8 (a course typed in the GUI may hold one): such bytes
// become U+FFFD.
std::string json_text(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

}  // namespace

int Builder::add_buffer_view(std::span<const std::byte> bytes, Target target) {
  buffer_.resize((buffer_.size() + 3) & ~std::size_t{3}, '\0');
  nlohmann::json view{{"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", bytes.size()}};
  if (target != Target::none) view["target"] = static_cast<int>(target);
  buffer_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  buffer_views_.push_back(std::move(view));
  return static_cast<int>(buffer_views_.size() - 1);
}

int Builder::add_floats(std::span<const float> values, int components, Target target) {
  assert(components >= 1 && components <= 4 && values.size() % static_cast<std::size_t>(components) == 0 && !values.empty());
  std::vector<float> lo(static_cast<std::size_t>(components), std::numeric_limits<float>::max());
  std::vector<float> hi(static_cast<std::size_t>(components), std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t c = i % static_cast<std::size_t>(components);
    lo[c] = std::min(lo[c], values[i]);
    hi[c] = std::max(hi[c], values[i]);
  }
  const int view = add_buffer_view(std::as_bytes(values), target);
  accessors_.push_back({{"bufferView", view},
                        {"componentType", kComponentFloat},
                        {"count", values.size() / static_cast<std::size_t>(components)},
                        {"type", accessor_type(components)},
                        {"min", lo},
                        {"max", hi}});
  return static_cast<int>(accessors_.size() - 1);
}

int Builder::add_vec3s(std::span<const Eigen::Vector3f> values) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  return add_floats(std::span(values.data()->data(), values.size() * 3), 3, Target::vertices);
}

int Builder::add_indices(std::span<const std::uint32_t> indices) {
  assert(!indices.empty() && indices.size() % 3 == 0);
  const int view = add_buffer_view(std::as_bytes(indices), Target::indices);
  accessors_.push_back({{"bufferView", view}, {"componentType", kComponentUnsignedInt}, {"count", indices.size()}, {"type", "SCALAR"}});
  return static_cast<int>(accessors_.size() - 1);
}

int Builder::add_material(std::string_view name, const std::array<float, 4>& rgba) {
  materials_.push_back({{"name", name},
                        {"pbrMetallicRoughness", {{"baseColorFactor", rgba}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}});
  return static_cast<int>(materials_.size() - 1);
}

int Builder::add_mesh(std::string_view name, const Primitive& p) {
  nlohmann::json primitive{{"attributes", {{"POSITION", p.positions}}}, {"mode", 4}};
  if (p.normals >= 0) primitive["attributes"]["NORMAL"] = p.normals;
  if (p.indices >= 0) primitive["indices"] = p.indices;
  if (p.material >= 0) primitive["material"] = p.material;
  meshes_.push_back({{"name", name}, {"primitives", nlohmann::json::array({std::move(primitive)})}});
  return static_cast<int>(meshes_.size() - 1);
}

int Builder::add_node(const Node& node, std::optional<int> parent) {
  nlohmann::json j{{"name", node.name}};
  if (node.mesh) j["mesh"] = *node.mesh;
  if (!node.translation.isZero(0.0)) j["translation"] = {node.translation.x(), node.translation.y(), node.translation.z()};
  const Eigen::Quaterniond q = node.rotation.normalized();
  if (!q.isApprox(Eigen::Quaterniond::Identity(), 0.0)) j["rotation"] = {q.x(), q.y(), q.z(), q.w()};
  if (node.scale != Eigen::Vector3d::Ones()) j["scale"] = {node.scale.x(), node.scale.y(), node.scale.z()};
  nodes_.push_back(std::move(j));
  const int index = static_cast<int>(nodes_.size() - 1);
  if (parent) {
    assert(*parent >= 0 && *parent < index);
    nodes_[static_cast<std::size_t>(*parent)]["children"].push_back(index);
  } else {
    roots_.push_back(index);
  }
  return index;
}

void Builder::add_animation(std::string_view name, std::span<const TranslationTrack> tracks) {
  nlohmann::json channels = nlohmann::json::array(), samplers = nlohmann::json::array();
  for (const TranslationTrack& track : tracks) {
    assert(track.node >= 0 && !track.times.empty() && track.times.size() == track.translations.size());
    assert(std::is_sorted(track.times.begin(), track.times.end()) &&
           std::adjacent_find(track.times.begin(), track.times.end()) == track.times.end());
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    // Animation data is no vertex or index data: its views have no target.
    const int input = add_floats(track.times, 1, Target::none);
    const int output = add_floats(std::span(track.translations.data()->data(), 3 * track.translations.size()), 3, Target::none);
    channels.push_back({{"sampler", samplers.size()}, {"target", {{"node", track.node}, {"path", "translation"}}}});
    samplers.push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
  }
  if (channels.empty()) return;
  animations_.push_back({{"name", name}, {"channels", std::move(channels)}, {"samplers", std::move(samplers)}});
}

nlohmann::json Builder::document(std::optional<std::string_view> buffer_uri) const {
  nlohmann::json doc{{"asset", {{"version", "2.0"}, {"generator", "Slalom Studio"}}},
                     {"scene", 0},
                     {"scenes", nlohmann::json::array({{{"nodes", roots_}}})},
                     {"nodes", nodes_}};
  if (!meshes_.empty()) doc["meshes"] = meshes_;
  if (!materials_.empty()) doc["materials"] = materials_;
  if (!animations_.empty()) doc["animations"] = animations_;
  if (!accessors_.empty()) doc["accessors"] = accessors_;
  if (!buffer_views_.empty()) {
    doc["bufferViews"] = buffer_views_;
    nlohmann::json buffer{{"byteLength", buffer_.size()}};
    if (buffer_uri) buffer["uri"] = *buffer_uri;
    doc["buffers"] = nlohmann::json::array({std::move(buffer)});
  }
  return doc;
}

std::string Builder::glb() const {
  std::string json = json_text(document(std::nullopt));
  json.resize((json.size() + 3) & ~std::size_t{3}, ' ');  // chunks are 4-byte aligned: JSON with spaces
  const std::size_t bin = (buffer_.size() + 3) & ~std::size_t{3};  // the binary one with zeros
  const std::size_t total = 12 + 8 + json.size() + (buffer_.empty() ? 0 : 8 + bin);
  assert(total <= std::numeric_limits<std::uint32_t>::max());  // validate() bounds the course far below
  std::string out;
  out.reserve(total);
  out.append("glTF", 4);
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(total));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  out.append("JSON", 4);
  out += json;
  if (!buffer_.empty()) {
    append_u32(out, static_cast<std::uint32_t>(bin));
    out.append("BIN\0", 4);
    out += buffer_;
    out.resize(total, '\0');
  }
  return out;
}

std::string Builder::gltf_json(std::string_view buffer_uri) const { return json_text(document(buffer_uri)); }

std::string uri_encode(std::string_view name) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                            c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out += ch;
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

}  // namespace slalom::scene::gltf
