#include "core/gltf_document.h"

#include <cstdint>
#include <deque>
#include <exception>
#include <limits>
#include <map>
#include <new>
#include <nlohmann/json.hpp>

#include "core/base64.h"
#include "core/byte_order.h"

namespace hexcut {
namespace {

using nlohmann::json;

constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
// tinygltf parses "extras" recursively: a deeply nested document would exhaust the stack.
constexpr int kMaxJsonDepth = 64;

uint32_t u32_at(std::string_view bytes, size_t offset) {
  return static_cast<uint32_t>(load_bytes(bytes.data() + offset, 4, false));
}

struct GlbChunks {
  std::string_view json;
  std::string_view bin;
  bool has_bin = false;
};

// The GLB container checked against the bytes we have, before tinygltf sees it.
Result<GlbChunks> split_glb(std::string_view bytes) {
  const std::string have = ", file has " + std::to_string(bytes.size());
  if (bytes.size() < 20)
    return Status::error("truncated GLB: " + std::to_string(bytes.size()) +
                         " bytes, less than its headers (20 bytes)");
  if (const uint32_t version = u32_at(bytes, 4); version != 2) {
    return Status::error("GLB version " + std::to_string(version) + " (only 2 is supported)");
  }
  const uint64_t length = u32_at(bytes, 8);
  if (length > bytes.size()) {
    return Status::error("truncated GLB: header declares " + std::to_string(length) + " bytes" +
                         have);
  }
  const uint64_t json_length = u32_at(bytes, 12);
  if (u32_at(bytes, 16) != kChunkJson) return Status::error("GLB: the first chunk is not JSON");
  if (20 + json_length > length) {
    return Status::error("truncated GLB: JSON chunk declares " + std::to_string(json_length) +
                         " bytes, past the end of the " + std::to_string(length) + "-byte GLB");
  }
  GlbChunks chunks;
  chunks.json = bytes.substr(20, json_length);
  const uint64_t bin_at = 20 + json_length;
  if (bin_at + 8 <= length && u32_at(bytes, bin_at + 4) == kChunkBin) {
    const uint64_t bin_length = u32_at(bytes, bin_at);
    if (bin_at + 8 + bin_length > length) {
      return Status::error("truncated GLB: BIN chunk declares " + std::to_string(bin_length) +
                           " bytes, " + std::to_string(length - bin_at - 8) + " remain");
    }
    chunks.bin = bytes.substr(bin_at + 8, bin_length);
    chunks.has_bin = true;
  }
  return chunks;
}

// Deepest nesting of objects and arrays, counted outside strings.
int json_depth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A uri's %XX escapes decoded, as glTF uris are percent-encoded.
std::string percent_decode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 &&
        hex_digit(uri[i + 2]) >= 0) {
      out.push_back(static_cast<char>(16 * hex_digit(uri[i + 1]) + hex_digit(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

// `o[key]`, or null when `o` is no object or has no such member.
const json* member(const json& o, const char* key) {
  if (!o.is_object()) return nullptr;
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

// The bytes of every buffer, under the names tinygltf is told to read them by.
struct BufferFiles {
  std::map<std::string, std::string_view> by_name;
  std::deque<std::string> owned;  // decoded data URIs and external files; a deque never moves them
};

// The bytes buffer `index` declares, wherever they are; at least its byteLength of them.
Result<std::string_view> buffer_bytes(const json& buffer, size_t index, const GlbChunks* glb,
                                      const ExternalBufferReader& read_external,
                                      BufferFiles* files) {
  const std::string label = "buffer " + std::to_string(index);
  const json* length_json = member(buffer, "byteLength");
  if (!length_json || !length_json->is_number_unsigned() || length_json->get<uint64_t>() < 1) {
    return Status::error(label + ": byteLength missing or not a positive integer");
  }
  const uint64_t length = length_json->get<uint64_t>();
  const std::string declares = label + " declares " + std::to_string(length) + " bytes, ";
  const auto enough = [&](std::string_view data,
                          const std::string& where) -> Result<std::string_view> {
    if (data.size() < length) {
      return Status::error(declares + where + " holds " + std::to_string(data.size()));
    }
    return data.substr(0, length);
  };

  const json* uri_json = member(buffer, "uri");
  if (!uri_json) {
    if (!glb || !glb->has_bin)
      return Status::error(label + " has no uri and there is no BIN chunk");
    return enough(glb->bin, "the BIN chunk");
  }
  if (!uri_json->is_string()) return Status::error(label + ": uri is not a string");
  const std::string uri = uri_json->get<std::string>();
  if (uri.rfind("data:", 0) == 0) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos || comma < 7 || uri.compare(comma - 7, 7, ";base64") != 0) {
      return Status::error(label + ": data URI is not base64");
    }
    // Checked before decoding, so a short URI cannot make us decode anything.
    if ((uri.size() - comma - 1) / 4 * 3 < length) {
      return Status::error(declares + "its data URI holds fewer");
    }
    Result<std::string> data = base64_decode(std::string_view(uri).substr(comma + 1));
    if (!data) return Status::error(label + ": data URI: " + data.message());
    files->owned.push_back(std::move(data.value()));
    return enough(files->owned.back(), "its data URI");
  }
  const std::string path = percent_decode(uri);
  const std::string named = label + " '" + path + "'";
  if (!read_external) {
    return Status::error(named + " not found (missing buffer: external files cannot be read " +
                         "when loading from memory)");
  }
  Result<std::string> data = read_external(path);
  if (!data) return Status::error(named + " " + data.message());
  files->owned.push_back(std::move(data.value()));
  return enough(files->owned.back(), "the file");
}

// Points every buffer of `doc` at bytes we hold, under names only our callbacks know.
Status resolve_buffers(json* doc, const GlbChunks* glb, const ExternalBufferReader& read_external,
                       BufferFiles* files) {
  const auto buffers = doc->find("buffers");
  if (buffers == doc->end() || !buffers->is_array()) return Status();
  for (size_t i = 0; i < buffers->size(); ++i) {
    json& buffer = (*buffers)[i];
    Result<std::string_view> bytes = buffer_bytes(buffer, i, glb, read_external, files);
    if (!bytes) return bytes.status();
    const std::string name = "hexcut-buffer-" + std::to_string(i);
    files->by_name[name] = bytes.value();
    buffer["uri"] = name;
  }
  return Status();
}

// `o[key]` if it is an unsigned integer, else 0: what tinygltf reads into a size_t, unwrapped.
uint64_t declared(const json& o, const char* key) {
  const json* value = member(o, key);
  return value && value->is_number_unsigned() ? value->get<uint64_t>() : 0;
}

// The 64-bit sizes of every buffer view and accessor. The strides and component types tinygltf
// refuses are refused here first, so that its checks never judge a size_t copy that wrapped.
Status read_declared_sizes(const json& doc, GltfDocument* out) {
  if (const json* views = member(doc, "bufferViews"); views && views->is_array()) {
    for (const json& view : *views) {
      const GltfViewSizes sizes{declared(view, "byteOffset"), declared(view, "byteLength"),
                                declared(view, "byteStride")};
      if (sizes.byte_stride > 252 || sizes.byte_stride % 4 != 0) {
        return Status::error("buffer view " + std::to_string(out->views.size()) + ": byteStride " +
                             std::to_string(sizes.byte_stride) +
                             " is not a multiple of 4 up to 252");
      }
      out->views.push_back(sizes);
    }
  }
  if (const json* accessors = member(doc, "accessors"); accessors && accessors->is_array()) {
    for (const json& accessor : *accessors) {
      const json* type = member(accessor, "componentType");
      if (type && type->is_number_unsigned() &&
          (type->get<uint64_t>() < TINYGLTF_COMPONENT_TYPE_BYTE ||
           type->get<uint64_t>() > TINYGLTF_COMPONENT_TYPE_DOUBLE)) {
        return Status::error("accessor " + std::to_string(out->accessors.size()) +
                             ": componentType " + type->dump() + " is not a glTF component type");
      }
      out->accessors.push_back({declared(accessor, "byteOffset"), declared(accessor, "count")});
    }
  }
  return Status();
}

const char* const kUndecodable[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                    "KHR_meshopt_compression"};

// Refuses what we cannot read and drops what we never need, before tinygltf parses it.
Status prepare(json* doc, std::vector<std::string>* warnings) {
  const json* asset = member(*doc, "asset");
  const json* version = asset ? member(*asset, "version") : nullptr;
  if (!version || !version->is_string() || version->get<std::string>().rfind("2.", 0) != 0) {
    return Status::error("not glTF 2.0 (asset.version " + (version ? version->dump() : "missing") +
                         ")");
  }
  if (const json* required = member(*doc, "extensionsRequired"); required && required->is_array()) {
    for (const json& e : *required) {
      const std::string name = e.is_string() ? e.get<std::string>() : e.dump();
      for (const char* undecodable : kUndecodable) {
        if (name == undecodable) {
          return Status::error("requires " + name + ", which hexcut cannot decode");
        }
      }
      warnings->push_back("required extension " + name + " is ignored");
    }
  }
  // Textures are no cutter's business, and decoding embedded images would only cost time.
  doc->erase("images");
  // tinygltf 2.7 refuses an indices accessor without a buffer view, though an empty one is
  // valid glTF: such a primitive simply has no triangles.
  const json* accessors = member(*doc, "accessors");
  const auto meshes = doc->find("meshes");
  if (!accessors || !accessors->is_array() || meshes == doc->end() || !meshes->is_array()) {
    return Status();
  }
  for (json& mesh : *meshes) {
    const auto primitives = mesh.find("primitives");  // end() for a non-object too
    if (primitives == mesh.end() || !primitives->is_array()) continue;
    for (json& primitive : *primitives) {
      const json* index = member(primitive, "indices");
      if (!index || !index->is_number_unsigned() || index->get<size_t>() >= accessors->size()) {
        continue;
      }
      const json& accessor = (*accessors)[index->get<size_t>()];
      const json* count = member(accessor, "count");
      if (count && *count == 0 && !member(accessor, "bufferView") && !member(accessor, "sparse")) {
        primitive.erase("indices");
      }
    }
  }
  return Status();
}

bool file_exists(const std::string& name, void* user) {
  return static_cast<const BufferFiles*>(user)->by_name.count(name) > 0;
}

std::string same_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                     void* user) {
  const auto& by_name = static_cast<const BufferFiles*>(user)->by_name;
  const auto it = by_name.find(name);
  if (it == by_name.end()) {
    if (err) *err = "no such buffer";
    return false;
  }
  out->assign(it->second.begin(), it->second.end());
  return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err = "writing is not allowed";
  return false;
}

// tinygltf's messages end in newlines; ours are one line each.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

Result<GltfDocument> parse_gltf_document(std::string_view bytes,
                                         const ExternalBufferReader& read_external) {
  if (bytes.size() > std::numeric_limits<uint32_t>::max()) {
    return Status::error("larger than 4 GiB, the glTF limit");
  }
  GlbChunks glb;
  const bool is_glb = bytes.substr(0, 4) == "glTF";
  std::string_view text = bytes;
  if (is_glb) {
    Result<GlbChunks> chunks = split_glb(bytes);
    if (!chunks) return chunks.status();
    glb = chunks.value();
    text = glb.json;
  }
  if (json_depth(text) > kMaxJsonDepth) {
    return Status::error("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    return Status::error(std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object()) return Status::error("the glTF JSON is not an object");

  GltfDocument out;
  if (Status s = prepare(&doc, &out.warnings); !s) return s;
  BufferFiles files;
  if (Status s = resolve_buffers(&doc, is_glb ? &glb : nullptr, read_external, &files); !s) {
    return s;
  }
  if (Status s = read_declared_sizes(doc, &out); !s) return s;
  const std::string prepared = doc.dump();

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &same_path, &read_whole_file, &write_whole_file, &files});
  std::string err, warn;
  bool loaded = false;
  try {
    loaded = loader.LoadASCIIFromString(&out.model, &err, &warn, prepared.data(),
                                        static_cast<unsigned int>(prepared.size()), "");
  } catch (const std::bad_alloc&) {
    return Status::error("out of memory while parsing the glTF");
  } catch (const std::exception& e) {
    return Status::error(std::string("glTF parser failed: ") + e.what());
  }
  if (!loaded) return Status::error("invalid glTF: " + joined(lines(err)));
  for (std::string& w : lines(warn)) out.warnings.push_back(std::move(w));
  return out;
}

}  // namespace hexcut
