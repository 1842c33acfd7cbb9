#pragma once
// The output folder of simulate, run, render, plot and analyze -o, checked before any work: created with its
// parents, and a file created and removed in it, so a folder that cannot be written costs the user no
// simulation or render (docs/reference/limits-and-exit-codes.md "Exit codes": 1, a runtime failure, not bad input). Then locked for the command's
// lifetime (flock(2) on DIR/.rotorlab.lock, which holds the owner's pid), so a second run into a folder in
// use is refused at once instead of mixing its files with the first one's. The folders it had to create
// are removed again if the command leaves them empty (a refusal after the check, e.g. the tuner's, or a
// stop signal, even one the watchdog ends): a command that wrote nothing leaves no trace. The folder is an output root (core/output_dir.h) while the
// lock is held: every file written below it is created relative to its descriptor, never through a link.
// The lock is opened with O_NOFOLLOW (a planted link or FIFO named .rotorlab.lock is refused); a lock left
// by a run that was killed is taken over with a note, and that run's temporaries are removed.
#include <memory>
#include <string>
#include <vector>

#include "core/output_dir.h"
#include "core/temporary_files.h"

namespace rotorlab {

// Holds the folder's lock; releasing it (destructor) removes the lock file, then each folder in `created`
// (innermost first) that is empty. Move-only.
class OutputFolderLock {
 public:
  OutputFolderLock(std::string dir, int dir_fd, int fd, std::vector<std::string> created = {});
  OutputFolderLock(OutputFolderLock&& other) noexcept
      : dir_fd_(other.dir_fd_), fd_(other.fd_), created_(std::move(other.created_)), root_(std::move(other.root_)),
        exit_cleanup_(std::move(other.exit_cleanup_)), created_cleanup_(std::move(other.created_cleanup_)) {
    other.fd_ = -1;
    other.dir_fd_ = -1;
  }
  OutputFolderLock& operator=(OutputFolderLock&&) = delete;
  OutputFolderLock(const OutputFolderLock&) = delete;
  ~OutputFolderLock();

 private:
  int dir_fd_ = -1;  // the folder, held open: the lock and every output are made relative to it
  int fd_ = -1;
  std::vector<std::string> created_;  // innermost first
  std::unique_ptr<OutputRoot> root_;
  std::unique_ptr<TemporaryPath> exit_cleanup_;  // the lock file, should the process end at once
  std::unique_ptr<CreatedFolders> created_cleanup_;  // and the folders in created_, if left empty
};

// The lock file's name inside an output folder.
constexpr const char* kOutputLockName = ".rotorlab.lock";

// Throws std::runtime_error "output folder 'DIR': cannot create it: REASON", "... is not writable: REASON",
// "output folder 'DIR' is in use by another rotorlab (pid N); wait for it to finish or choose another -o" or
// "output folder 'DIR': DIR/.rotorlab.lock is a symbolic link, not a lock rotorlab made; ...".
// `subfolders` (names inside DIR, e.g. "plots") are those the command will make: the ones missing now count
// as created, so that a command stopped before it wrote anything leaves neither them nor DIR behind.
[[nodiscard]] OutputFolderLock prepare_output_folder(const std::string& dir,
                                                     const std::vector<std::string>& subfolders = {});

}  // namespace rotorlab
