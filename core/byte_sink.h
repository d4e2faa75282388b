// Where a writer puts its bytes as it makes them: a string in memory, or a file (file_bytes.h),
// so that a mesh's file need not be held whole in memory beside the mesh.
#pragma once

#include <cstddef>
#include <string>

namespace hexcut {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const char* data, size_t size) = 0;
  void write(const std::string& bytes) { write(bytes.data(), bytes.size()); }
};

class StringSink : public ByteSink {
 public:
  explicit StringSink(std::string& out) : out_(out) {}
  void write(const char* data, size_t size) override { out_.append(data, size); }
  using ByteSink::write;

 private:
  std::string& out_;
};

}  // namespace hexcut
