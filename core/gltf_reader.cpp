#include "core/gltf_reader.h"

#include <Eigen/Geometry>
#include <cctype>
#include <cstdint>
#include <limits>
#include <utility>

#include "core/gltf_accessor.h"
#include "core/gltf_document.h"

namespace hexcut {
namespace {

using Triangle = std::array<int32_t, 3>;
using Affine = Eigen::Affine3d;

std::string quoted_or_index(const char* kind, const std::string& name, int index) {
  return std::string(kind) + (name.empty() ? " " + std::to_string(index) : " '" + name + "'");
}

// The node's own transform: its matrix, or translation * rotation * scale.
Result<Affine> local_transform(const tinygltf::Node& node, const std::string& label) {
  const auto sized = [](const std::vector<double>& v, size_t n) {
    return v.empty() || v.size() == n;
  };
  if (!sized(node.matrix, 16) || !sized(node.translation, 3) || !sized(node.rotation, 4) ||
      !sized(node.scale, 3)) {
    return Status::error(label + ": matrix, translation, rotation or scale of the wrong size");
  }
  Affine m = Affine::Identity();
  if (!node.matrix.empty()) {
    m.matrix() = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());  // column-major
  } else {
    if (!node.translation.empty()) m.translate(Vec3(node.translation.data()));
    if (!node.rotation.empty()) {
      const Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1],
                                 node.rotation[2]);
      if (!(q.norm() > 0)) return Status::error(label + ": zero rotation quaternion");
      m.rotate(q.normalized());
    }
    if (!node.scale.empty()) m.scale(Vec3(node.scale.data()));
  }
  if (!m.matrix().allFinite()) return Status::error(label + ": non-finite transform");
  return m;
}

// The triangles a primitive's vertex sequence makes in its mode (glTF 2.0 spec 3.7.2.1).
std::vector<Triangle> assemble(const std::vector<uint32_t>& v, int mode) {
  std::vector<Triangle> out;
  const auto at = [&](size_t i) { return static_cast<int32_t>(v[i]); };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < v.size(); i += 3) out.push_back({at(i), at(i + 1), at(i + 2)});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < v.size(); ++i) {
      const size_t odd = i % 2;
      out.push_back({at(i), at(i + 1 + odd), at(i + 2 - odd)});
    }
  } else {  // fan
    for (size_t i = 1; i + 1 < v.size(); ++i) out.push_back({at(i), at(i + 1), at(0)});
  }
  return out;
}

std::string_view without_bom(std::string_view bytes) {
  return bytes.substr(0, 3) == "\xEF\xBB\xBF" ? bytes.substr(3) : bytes;
}

bool is_triangle_mode(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

class SceneReader {
 public:
  explicit SceneReader(const GltfDocument& doc)
      : doc_(doc), m_(doc.model), reached_(doc.model.nodes.size(), 0) {}

  Result<GltfTriangles> read() {
    Result<std::vector<int>> roots = scene_roots();
    if (!roots) return roots.status();
    // Depth first with an explicit stack: a hostile file may nest nodes very deeply.
    std::vector<std::pair<int, Affine>> stack;
    for (auto r = roots->rbegin(); r != roots->rend(); ++r)
      stack.emplace_back(*r, Affine::Identity());
    while (!stack.empty()) {
      auto [index, parent] = std::move(stack.back());
      stack.pop_back();
      if (index < 0 || static_cast<size_t>(index) >= m_.nodes.size()) {
        return Status::error("node " + std::to_string(index) + " does not exist");
      }
      if (reached_[index]++) {
        return Status::error("node " + std::to_string(index) +
                             " is reached twice in the scene graph (a cycle or a shared child)");
      }
      const tinygltf::Node& node = m_.nodes[index];
      Result<Affine> local = local_transform(node, quoted_or_index("node", node.name, index));
      if (!local) return local.status();
      const Affine world = parent * local.value();
      if (node.mesh >= 0) {
        if (Status s = add_mesh(index, world); !s) return s;
      }
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
        stack.emplace_back(*c, world);
      }
    }
    if (triangle_primitives_ == 0) return Status::error("no triangle meshes in the scene");
    return std::move(out_);
  }

 private:
  // The default scene, else scene 0, else (no scenes) every node that is nobody's child.
  Result<std::vector<int>> scene_roots() const {
    if (!m_.scenes.empty()) {
      const int scene = m_.defaultScene >= 0 ? m_.defaultScene : 0;
      if (static_cast<size_t>(scene) >= m_.scenes.size()) {
        return Status::error("scene " + std::to_string(scene) + " does not exist");
      }
      return m_.scenes[scene].nodes;
    }
    std::vector<char> is_child(m_.nodes.size(), 0);
    for (const tinygltf::Node& n : m_.nodes) {
      for (int c : n.children) {
        if (c >= 0 && static_cast<size_t>(c) < is_child.size()) is_child[c] = 1;
      }
    }
    std::vector<int> roots;
    for (size_t i = 0; i < is_child.size(); ++i) {
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }

  Status add_mesh(int node_index, const Affine& world) {
    const tinygltf::Node& node = m_.nodes[node_index];
    if (static_cast<size_t>(node.mesh) >= m_.meshes.size()) {
      return Status::error(quoted_or_index("node", node.name, node_index) + ": mesh " +
                           std::to_string(node.mesh) + " does not exist");
    }
    const tinygltf::Mesh& mesh = m_.meshes[node.mesh];
    const std::string base = !node.name.empty()   ? node.name
                             : !mesh.name.empty() ? mesh.name
                                                  : "mesh " + std::to_string(node.mesh);
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string label =
          quoted_or_index("mesh", mesh.name, node.mesh) + " primitive " + std::to_string(p);
      const std::string name = mesh.primitives.size() == 1 ? base : base + "/" + std::to_string(p);
      if (Status s = add_primitive(mesh.primitives[p], world, label, name); !s) {
        return Status::error(label + ": " + s.message());
      }
    }
    return Status();
  }

  Status add_primitive(const tinygltf::Primitive& prim, const Affine& world,
                       const std::string& label, const std::string& name) {
    if (!is_triangle_mode(prim.mode)) {
      out_.warnings.push_back(label + ": mode " + std::to_string(prim.mode) +
                              " is not triangles; skipped");
      return Status();
    }
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) {
      out_.warnings.push_back(label + ": no POSITION attribute; skipped");
      return Status();
    }
    ++triangle_primitives_;

    RawSurface surface{name, {}, {}};
    Result<std::vector<double>> xyz = read_accessor(doc_, position->second, TINYGLTF_TYPE_VEC3);
    if (!xyz) return xyz.status();
    const size_t vertices = xyz->size() / 3;
    if (vertices > static_cast<size_t>(std::numeric_limits<int32_t>::max())) {
      return Status::error(std::to_string(vertices) + " vertices are too many");
    }
    surface.positions.reserve(vertices);
    for (size_t v = 0; v < vertices; ++v) {
      const Vec3 p(xyz.value()[3 * v], xyz.value()[3 * v + 1], xyz.value()[3 * v + 2]);
      if (!p.allFinite())
        return Status::error("non-finite coordinate at vertex " + std::to_string(v));
      const Vec3 q = world * p;
      if (!q.allFinite()) {
        return Status::error("vertex " + std::to_string(v) + " is non-finite after the transform");
      }
      surface.positions.push_back(q);
    }

    Result<std::vector<uint32_t>> sequence = vertex_sequence(prim, vertices);
    if (!sequence) return sequence.status();
    if (prim.mode == TINYGLTF_MODE_TRIANGLES && sequence->size() % 3 != 0) {
      out_.warnings.push_back(label + ": " + std::to_string(sequence->size() % 3) +
                              " trailing indices ignored (not a multiple of 3)");
    }
    surface.triangles = assemble(sequence.value(), prim.mode);
    // A mirroring transform turns counter-clockwise into clockwise.
    if (world.linear().determinant() < 0) reverse_winding(surface.triangles);
    out_.surfaces.push_back(std::move(surface));
    return Status();
  }

  // The indices, checked against the vertex count, or 0..n-1 without an index accessor.
  Result<std::vector<uint32_t>> vertex_sequence(const tinygltf::Primitive& prim,
                                                size_t vertices) const {
    std::vector<uint32_t> sequence;
    if (prim.indices < 0) {
      sequence.resize(vertices);
      for (size_t i = 0; i < vertices; ++i) sequence[i] = static_cast<uint32_t>(i);
      return sequence;
    }
    const tinygltf::Accessor& a = m_.accessors[prim.indices];  // in range: tinygltf checks
    if ((a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) ||
        a.normalized) {
      return Status::error("indices are not unsigned bytes, shorts or ints");
    }
    Result<std::vector<double>> indices = read_accessor(doc_, prim.indices, TINYGLTF_TYPE_SCALAR);
    if (!indices) return indices.status();
    sequence.reserve(indices->size());
    for (double i : indices.value()) {
      if (i >= static_cast<double>(vertices)) {
        return Status::error("index " + std::to_string(static_cast<uint64_t>(i)) +
                             " out of range (" + std::to_string(vertices) + " vertices)");
      }
      sequence.push_back(static_cast<uint32_t>(i));
    }
    return sequence;
  }

  const GltfDocument& doc_;
  const tinygltf::Model& m_;
  std::vector<char> reached_;
  int64_t triangle_primitives_ = 0;
  GltfTriangles out_;
};

}  // namespace

bool looks_like_gltf(std::string_view bytes) {
  if (bytes.substr(0, 4) == "glTF") return true;
  bytes = without_bom(bytes);
  size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return i < bytes.size() && bytes[i] == '{';
}

Result<GltfTriangles> read_gltf(std::string_view bytes, const ExternalBufferReader& read_external) {
  Result<GltfDocument> doc = parse_gltf_document(without_bom(bytes), read_external);
  if (!doc) return doc.status();
  Result<GltfTriangles> triangles = SceneReader(doc.value()).read();
  if (!triangles) return triangles.status();
  std::vector<std::string>& warnings = doc->warnings;  // the document's come first
  warnings.insert(warnings.end(), triangles->warnings.begin(), triangles->warnings.end());
  triangles->warnings = std::move(warnings);
  return triangles;
}

}  // namespace hexcut
