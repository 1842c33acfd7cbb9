#include "app/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace rotorlab {

namespace fs = std::filesystem;

namespace {

std::string owner_of(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string pid(buf, static_cast<size_t>(n));
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

// The lock: flock on DIR/.rotorlab.lock. The holder unlinks the file when done, so after taking the lock
// check that the file we hold is still the one at that path (else a finished run removed it in between
// and a third run may hold a new one): retry then.
OutputFolderLock lock_folder(const std::string& dir, const std::string& name, std::vector<std::string> created) {
  const std::string path = (fs::path(dir) / kOutputLockName).string();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(name + " is not writable: " + std::strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string pid = owner_of(fd);
      close(fd);
      if (error != EWOULDBLOCK) throw std::runtime_error(name + ": cannot lock it: " + std::strerror(error));
      throw std::runtime_error(name + " is in use by another rotorlab" + (pid.empty() ? "" : " (pid " + pid + ")") +
                               "; wait for it to finish or choose another -o");
    }
    struct stat held = {}, named = {};
    if (fstat(fd, &held) == 0 && stat(path.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string pid = std::to_string(getpid()) + "\n";
      if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int error = errno;
        close(fd);
        unlink(path.c_str());
        throw std::runtime_error(name + " is not writable: " + std::strerror(error));
      }
      return OutputFolderLock(path, fd, std::move(created));
    }
    close(fd);  // removed or replaced while we waited for it: take the new one
  }
  throw std::runtime_error(name + ": cannot lock it (the lock file keeps changing)");
}

// DIR and those of its parents that do not exist yet, innermost first.
std::vector<std::string> missing_folders(const std::string& dir) {
  std::vector<std::string> missing;
  std::error_code error;
  fs::path p = fs::absolute(dir, error).lexically_normal();
  if (error) return missing;
  if (p.filename().empty()) p = p.parent_path();  // "a/b/" normalises to a trailing empty name
  // exists(p, error) says "no" for a missing path without an error; any other failure stops the walk.
  for (; p.has_relative_path() && !fs::exists(p, error) && !error; p = p.parent_path()) missing.push_back(p.string());
  return missing;
}

}  // namespace

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  unlink(path_.c_str());  // while still held, so no other run can hold the removed file
  close(fd_);
  // rmdir(2) removes only an empty folder: whatever the command (or anyone else) wrote stays.
  for (const std::string& dir : created_) {
    if (rmdir(dir.c_str()) != 0) break;
  }
}

OutputFolderLock prepare_output_folder(const std::string& dir) {
  const std::string name = "output folder '" + dir + "'";
  std::vector<std::string> created = missing_folders(dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (!error && !fs::is_directory(dir, error) && !error) error = std::make_error_code(std::errc::not_a_directory);
  if (error) throw std::runtime_error(name + ": cannot create it: " + error.message());
  // A probe file, not access(W_OK): it also catches read-only mounts and full quotas, and holds for root.
  const fs::path probe = fs::path(dir) / (".rotorlab_write_probe_" + std::to_string(getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(name + " is not writable: " + std::strerror(errno));
  std::fclose(f);
  fs::remove(probe, error);
  return lock_folder(dir, name, std::move(created));
}

}  // namespace rotorlab
