#include "render/mesh/mesh_file_cache.h"

#include <utility>

namespace rotorlab {

MeshFileCache::MeshFileCache(const std::vector<std::string>& prefetch) {
  std::vector<std::packaged_task<MeshData()>> reads;
  for (const std::string& path : prefetch) {
    if (pending_.count(path)) continue;
    reads.emplace_back([path] { return load_mesh(path); });
    pending_.emplace(path, reads.back().get_future());
  }
  if (!reads.empty()) {
    reader_ = std::thread([reads = std::move(reads)]() mutable {
      for (auto& read : reads) read();  // an exception is kept in the read's future
    });
  }
}

MeshFileCache::~MeshFileCache() {
  if (reader_.joinable()) reader_.join();
}

const MeshData& MeshFileCache::get(const std::string& path) {
  auto it = loaded_.find(path);
  if (it != loaded_.end()) return it->second;
  const auto pending = pending_.find(path);
  if (pending == pending_.end()) return loaded_.emplace(path, load_mesh(path)).first->second;
  std::future<MeshData> read = std::move(pending->second);
  pending_.erase(pending);
  return loaded_.emplace(path, read.get()).first->second;  // waits; rethrows the reader's InputError
}

}  // namespace rotorlab
