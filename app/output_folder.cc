#include "app/output_folder.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace rotorlab {

namespace fs = std::filesystem;

void prepare_output_folder(const std::string& dir) {
  const std::string name = "output folder '" + dir + "'";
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
}

}  // namespace rotorlab
