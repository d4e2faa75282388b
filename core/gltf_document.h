// Bytes to a tinygltf::Model, guarded: tinygltf trusts too much of what it reads, so the GLB
// container, the JSON's nesting and every buffer are checked (and the buffers resolved) here
// first, and tinygltf then reads no file itself. Internal to the glTF reader.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/gltf_reader.h"
#include "core/status.h"
#include "core/tinygltf_config.h"

namespace hexcut {

// The sizes of a buffer view and of an accessor as the file declares them (0 where absent or
// not an unsigned integer, as tinygltf reads them), in 64 bits: tinygltf's copies are size_t,
// 32 bits in WebAssembly, where a count of 2^32 + 3 would arrive as 3.
struct GltfViewSizes {
  uint64_t byte_offset = 0, byte_length = 0, byte_stride = 0;
};
struct GltfAccessorSizes {
  uint64_t byte_offset = 0, count = 0;
};

struct GltfDocument {
  tinygltf::Model model;                     // every buffer holds exactly its byteLength bytes
  std::vector<GltfViewSizes> views;          // one per model.bufferViews
  std::vector<GltfAccessorSizes> accessors;  // one per model.accessors
  std::vector<std::string> warnings;
};

Result<GltfDocument> parse_gltf_document(std::string_view bytes,
                                         const ExternalBufferReader& read_external);

}  // namespace hexcut
