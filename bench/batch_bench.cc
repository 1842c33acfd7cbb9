// Wall time of `rotorlab batch --jobs J` against the same entries run one after another with `rotorlab run`
// (what a shell loop does): N copies of a shipped scene (default 8 of scenes/quad_x.yaml, 10 s at 1280x720).
// The two alternate, several rounds, so load changes on a shared machine hit both; each prints the median wall
// time and the children's CPU time. Run from the source folder:
//   build/bench/bench_batch_bench [--entries N] [--duration S] [--size WxH] [--jobs J] [--rounds R]
//                                 [--scene FILE] [--program build/rotorlab]
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <fstream>
#include <thread>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

std::string arg(int argc, char** argv, const char* flag, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], flag) == 0) return argv[i + 1];
  }
  return fallback;
}

double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs argv with its output to /dev/null; returns the exit code.
int run(const std::vector<std::string>& args) {
  std::vector<char*> c;
  for (const auto& a : args) c.push_back(const_cast<char*>(a.c_str()));
  c.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, c[0], &fa, nullptr, c.data(), environ) != 0) return -1;
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Timing {
  std::vector<double> wall_s, cpu_s;
};

template <typename F>
void timed(Timing& t, F&& f) {
  const double cpu0 = children_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  t.wall_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  t.cpu_s.push_back(children_cpu_s() - cpu0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int entries = std::stoi(arg(argc, argv, "--entries", "8"));
  const std::string duration = arg(argc, argv, "--duration", "10");
  const std::string size = arg(argc, argv, "--size", "1280x720");
  const std::string jobs = arg(argc, argv, "--jobs", "2");
  const int rounds = std::stoi(arg(argc, argv, "--rounds", "2"));
  const std::string scene = fs::absolute(arg(argc, argv, "--scene", "scenes/quad_x.yaml")).string();
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string program =
      fs::absolute(arg(argc, argv, "--program", (fs::path(self).parent_path().parent_path() / "rotorlab").string()));
  const std::string width = size.substr(0, size.find('x')), height = size.substr(size.find('x') + 1);
  std::string t = (fs::temp_directory_path() / "batch_bench_XXXXXX").string();
  const std::string dir = mkdtemp(t.data());
  std::ofstream m(dir + "/m.yaml");
  m << "options: {width: " << width << ", height: " << height << ", duration: " << duration << "}\nentries:\n";
  for (int i = 0; i < entries; ++i) m << "  - {id: e" << i << ", scene: " << scene << "}\n";
  m.close();
  std::printf("%d entries of %s (%s s at %s), %d rounds, %u cores\n", entries, scene.c_str(), duration.c_str(),
              size.c_str(), rounds, std::max(1u, std::thread::hardware_concurrency()));
  Timing sequential, batch;
  bool ok = true;
  for (int r = 0; r < rounds; ++r) {
    timed(sequential, [&] {
      for (int i = 0; i < entries; ++i) {
        ok &= run({program, "run", scene, "-o", dir + "/seq/e" + std::to_string(i), "--width", width, "--height", height,
                   "--duration", duration, "--quiet"}) == 0;
      }
    });
    timed(batch, [&] {
      ok &= run({program, "batch", dir + "/m.yaml", "-o", dir + "/batch", "--jobs", jobs, "--force", "--quiet"}) == 0;
    });
    std::printf("round %d: %d x run %.1f s wall, batch --jobs %s %.1f s wall\n", r + 1, entries,
                sequential.wall_s.back(), jobs.c_str(), batch.wall_s.back());
    std::fflush(stdout);
  }
  std::printf("median: %d x rotorlab run one after another %.1f s wall (%.1f s CPU); batch --jobs %s %.1f s wall "
              "(%.1f s CPU); batch / sequential = %.2f\n",
              entries, median(sequential.wall_s), median(sequential.cpu_s), jobs.c_str(), median(batch.wall_s),
              median(batch.cpu_s), median(batch.wall_s) / median(sequential.wall_s));
  fs::remove_all(dir);
  if (!ok) std::fprintf(stderr, "some run failed\n");
  return ok ? 0 : 1;
}
