// Reading a glTF accessor's values with every byte range checked first, so that no count or
// offset in the file can make us read outside a buffer or allocate more than the file backs.
// Internal to the glTF reader.
#pragma once

#include <vector>

#include "core/gltf_document.h"
#include "core/status.h"

namespace hexcut {

// Accessor `index` as count x components doubles (row by row), `type` being the
// TINYGLTF_TYPE_* it must have. Handles byteStride, normalised integers and sparse
// substitution; an accessor with no buffer view reads as zeros (then sparse values). Sizes are
// checked as the file declares them (doc.views, doc.accessors), never as tinygltf's size_t.
Result<std::vector<double>> read_accessor(const GltfDocument& doc, int index, int type);

}  // namespace hexcut
