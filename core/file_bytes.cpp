#include "core/file_bytes.h"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace hexcut {
namespace {

std::string reason() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

}  // namespace

Result<std::string> read_file_bytes(const std::string& path) {
  errno = 0;
  File file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return Status::error(path + ": cannot open for reading (" + reason() + ")");
  std::string bytes;
  char chunk[1 << 16];
  size_t n;
  while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) bytes.append(chunk, n);
  // A directory opens but fails to read (EISDIR).
  if (std::ferror(file.get())) return Status::error(path + ": cannot read (" + reason() + ")");
  return bytes;
}

Status write_file_bytes(const std::string& path, const std::string& bytes) {
  FileSink file;
  if (Status s = file.open(path); !s) return s;
  file.write(bytes);
  return file.close();
}

FileSink::~FileSink() {
  if (file_) (void)close();
}

Status FileSink::open(const std::string& path) {
  if (file_) (void)close();
  path_ = path;
  error_ = 0;
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) return Status::error(path + ": cannot open for writing (" + reason() + ")");
  return Status();
}

void FileSink::write(const char* data, size_t size) {
  if (!file_ || error_ != 0 || size == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, size, file_) != size) error_ = errno != 0 ? errno : EIO;
}

Status FileSink::close() {
  if (!file_) return Status::error(path_ + ": not open for writing");
  errno = 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (error_ == 0 && !closed) error_ = errno != 0 ? errno : EIO;
  if (error_ == 0) return Status();
  // Only a regular file: writing to a device (/dev/full) must not unlink it.
  struct stat st;
  if (::stat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(path_.c_str());
  return Status::error(path_ + ": write failed (" + std::strerror(error_) + ")");
}

std::string file_extension(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace hexcut
