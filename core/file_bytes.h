// File reads and writes with errors that name the file.
#pragma once

#include <cstdio>
#include <string>

#include "core/byte_sink.h"
#include "core/status.h"

namespace hexcut {

Result<std::string> read_file_bytes(const std::string& path);
Status write_file_bytes(const std::string& path, const std::string& bytes);

// A file written as its bytes come. A failed write is remembered and reported by close(),
// which removes the unfinished file (a truncated mesh must not be left to be read as one).
class FileSink : public ByteSink {
 public:
  FileSink() = default;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  ~FileSink() override;

  Status open(const std::string& path);
  void write(const char* data, size_t size) override;
  using ByteSink::write;
  Status close();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  int error_ = 0;  // errno of the first failed write
};

// The lower-case extension with its dot (".vtu"), or "" when there is none.
std::string file_extension(const std::string& path);

}  // namespace hexcut
