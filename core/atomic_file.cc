#include "core/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace rotorlab {

namespace fs = std::filesystem;

namespace {

// The extension of the file name (".csv"), or "" (a dot in a folder name or a leading dot is none).
std::string extension_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t name = slash == std::string::npos ? 0 : slash + 1;
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || dot <= name) return "";
  return path.substr(dot);
}

std::string reason(int error) { return std::strerror(error); }

// mkstemps and mkdtemp create 0600 / 0700; the outputs get the modes a plain create would give them.
mode_t creation_mode(mode_t full) {
  static const mode_t mask = [] {
    const mode_t m = umask(0);
    umask(m);
    return m;
  }();
  return full & ~mask;
}

}  // namespace

std::string temporary_template(const std::string& path) {
  const std::string ext = extension_of(path);
  const std::string stem = path.substr(0, path.size() - ext.size());
  return stem + ".tmp." + std::to_string(getpid()) + ".XXXXXX" + ext;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::string ext = extension_of(path_);
  std::string name = temporary_template(path_);
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = mkstemps(buffer.data(), static_cast<int>(ext.size()));
  if (fd < 0) throw std::runtime_error(path_ + ": cannot create a temporary file: " + reason(errno));
  tmp_path_ = buffer.data();
  exit_cleanup_ = std::make_unique<TemporaryPath>(tmp_path_);
  fchmod(fd, creation_mode(0666));
  stream_ = fdopen(fd, "wb");
  if (stream_ == nullptr) {
    const int error = errno;
    close(fd);
    std::remove(tmp_path_.c_str());
    throw std::runtime_error(path_ + ": cannot open a temporary file: " + reason(error));
  }
}

AtomicFile::~AtomicFile() {
  if (stream_ != nullptr) std::fclose(stream_);
  if (!committed_) std::remove(tmp_path_.c_str());
}

void AtomicFile::fail(const std::string& why) {
  std::remove(tmp_path_.c_str());
  throw std::runtime_error(path_ + ": cannot write it: " + why + "; nothing was written");
}

void AtomicFile::commit() {
  int error = 0;
  if (std::ferror(stream_) != 0) error = errno ? errno : EIO;
  if (std::fflush(stream_) != 0 && error == 0) error = errno;
  if (std::fclose(stream_) != 0 && error == 0) error = errno;
  stream_ = nullptr;
  if (error != 0) fail(reason(error) + (error == ENOSPC || error == EFBIG ? " (disk full?)" : ""));
  rename_into_place();
}

void AtomicFile::commit_written_by_name() {
  std::fclose(stream_);
  stream_ = nullptr;
  std::error_code error;
  const auto size = fs::file_size(tmp_path_, error);
  if (error) fail(error.message());
  if (size == 0) fail("the file came out empty (disk full?)");
  rename_into_place();
}

void AtomicFile::rename_into_place() {
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) fail("cannot rename " + tmp_path_ + ": " + reason(errno));
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  std::fwrite(text.data(), 1, text.size(), file.stream());
  file.commit();
}

AtomicFolder::AtomicFolder(std::string path) : path_(std::move(path)) {
  std::string name = path_ + ".tmp." + std::to_string(getpid()) + ".XXXXXX";
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    throw std::runtime_error(path_ + ": cannot create a temporary folder: " + reason(errno));
  }
  tmp_path_ = buffer.data();
  exit_cleanup_ = std::make_unique<TemporaryPath>(tmp_path_);
  chmod(tmp_path_.c_str(), creation_mode(0777));
}

AtomicFolder::~AtomicFolder() {
  std::error_code ignored;
  if (!committed_) fs::remove_all(tmp_path_, ignored);
}

void AtomicFolder::commit() {
  std::error_code error;
  fs::remove_all(path_, error);  // frames of an earlier run into the same folder
  if (!error) fs::rename(tmp_path_, path_, error);
  if (error) throw std::runtime_error(path_ + ": cannot move " + tmp_path_ + " into place: " + error.message());
  committed_ = true;
}

}  // namespace rotorlab
