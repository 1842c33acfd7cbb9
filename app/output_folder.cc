#include "app/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/input_file.h"
#include "core/stage_hook.h"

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

// Opens DIR/.rotorlab.lock relative to the folder, never through a link, and only as a regular file.
int open_lock_file(int dir_fd, const std::string& dir, const std::string& name) {
  const int fd = openat(dir_fd, kOutputLockName, O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  struct stat info {};
  const bool planted = fd < 0 ? errno == ELOOP : fstat(fd, &info) != 0 || !S_ISREG(info.st_mode);
  if (fd < 0 && !planted) throw std::runtime_error(name + " is not writable: " + std::strerror(errno));
  if (planted) {
    if (fd >= 0) close(fd);
    struct stat at {};
    fstatat(dir_fd, kOutputLockName, &at, AT_SYMLINK_NOFOLLOW);
    throw std::runtime_error(name + ": " + (fs::path(dir) / kOutputLockName).string() + " is " + file_kind(at.st_mode) +
                             ", not a lock rotorlab made; remove it (rotorlab never writes through a link or into "
                             "a special file in its output folder)");
  }
  return fd;
}

// The lock: flock on DIR/.rotorlab.lock. The holder unlinks the file when done, so after taking the lock
// check that the file we hold is still the one at that name (else a finished run removed it in between
// and a third run may hold a new one): retry then. A pid already in a lock we could take is that of a
// run that ended without removing it (killed): taken over with a note.
int lock_folder(int dir_fd, const std::string& dir, const std::string& name) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open_lock_file(dir_fd, dir, name);
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string pid = owner_of(fd);
      close(fd);
      if (error != EWOULDBLOCK) throw std::runtime_error(name + ": cannot lock it: " + std::strerror(error));
      throw std::runtime_error(name + " is in use by another rotorlab" + (pid.empty() ? "" : " (pid " + pid + ")") +
                               "; wait for it to finish or choose another -o");
    }
    struct stat held = {}, named = {};
    if (fstat(fd, &held) == 0 && fstatat(dir_fd, kOutputLockName, &named, AT_SYMLINK_NOFOLLOW) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      const std::string stale = owner_of(fd);
      if (!stale.empty()) {
        std::fprintf(stderr, "note: %s: took over the lock left by pid %s, which ended without releasing it\n",
                     name.c_str(), stale.c_str());
      }
      const std::string pid = std::to_string(getpid()) + "\n";
      if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int error = errno;
        unlinkat(dir_fd, kOutputLockName, 0);
        close(fd);
        throw std::runtime_error(name + " is not writable: " + std::strerror(error));
      }
      return fd;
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

// A probe file, not access(W_OK): it also catches read-only mounts and full quotas, and holds for root.
void probe_writable(int dir_fd, const std::string& name) {
  const std::string probe = ".rotorlab_write_probe_" + std::to_string(getpid());
  const int fd = openat(dir_fd, probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(name + " is not writable: " + std::strerror(errno));
  close(fd);
  unlinkat(dir_fd, probe.c_str(), 0);
}

}  // namespace

OutputFolderLock::OutputFolderLock(std::string dir, int dir_fd, int fd, std::vector<std::string> created)
    : dir_fd_(dir_fd),
      fd_(fd),
      created_(std::move(created)),
      root_(std::make_unique<OutputRoot>(dir, dir_fd)),
      exit_cleanup_(std::make_unique<TemporaryPath>((fs::path(dir) / kOutputLockName).string())),
      created_cleanup_(std::make_unique<CreatedFolders>(created_)) {}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  root_.reset();
  exit_cleanup_.reset();
  created_cleanup_.reset();
  unlinkat(dir_fd_, kOutputLockName, 0);  // while still held, so no other run can hold the removed file
  close(fd_);
  close(dir_fd_);
  // rmdir(2) removes only an empty folder: whatever the command (or anyone else) wrote stays.
  for (const std::string& dir : created_) {
    if (rmdir(dir.c_str()) != 0 && errno != ENOENT) break;  // a subfolder the command never made: go on
  }
}

OutputFolderLock prepare_output_folder(const std::string& dir, const std::vector<std::string>& subfolders) {
  const std::string name = "output folder '" + dir + "'";
  std::vector<std::string> created = missing_folders(dir);
  const size_t outer = created.size();  // each subfolder's missing list ends with these
  for (const std::string& sub : subfolders) {
    const std::vector<std::string> below = missing_folders((fs::path(dir) / sub).string());
    if (below.size() > outer) created.insert(created.begin(), below.begin(), below.end() - static_cast<long>(outer));
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (!error && !fs::is_directory(dir, error) && !error) error = std::make_error_code(std::errc::not_a_directory);
  if (error) throw std::runtime_error(name + ": cannot create it: " + error.message());
  const int dir_fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) throw std::runtime_error(name + ": cannot open it: " + std::strerror(errno));
  try {
    probe_writable(dir_fd, name);
    const int fd = lock_folder(dir_fd, dir, name);
    const int stale = remove_stale_temporaries(dir_fd);
    if (stale > 0) {
      std::fprintf(stderr, "note: %s: removed %d temporar%s left by a run that was killed\n", name.c_str(), stale,
                   stale == 1 ? "y" : "ies");
    }
    OutputFolderLock lock(dir, dir_fd, fd, std::move(created));
    reached_stage("locked");
    return lock;
  } catch (...) {
    close(dir_fd);
    throw;
  }
}

}  // namespace rotorlab
