// rotorlab batch MANIFEST.yaml -o DIR [--jobs N] [--force] [--quiet]
// rotorlab batch MANIFEST.yaml -o DIR --slurm [--partition P --time T --cpus-per-task C] [--wait]
// rotorlab batch MANIFEST.yaml -o DIR --entry K | --collect      (what the Slurm jobs run)
// Every entry of the manifest (app/batch/batch_manifest.h) into DIR/<id>/, each by child processes of this program
// (app/batch/batch_entry.h), N at a time; then DIR/summary.csv and DIR/index.html (app/batch/batch_report.h). A bad
// manifest exits 2 before any work; a bad entry is a failed row, never a stopped batch.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include "app/batch/batch_entry.h"
#include "app/batch/batch_manifest.h"
#include "app/batch/batch_report.h"
#include "app/batch/batch_slurm.h"
#include "app/batch/child_process.h"
#include "app/command.h"
#include "app/interrupt_signals.h"
#include "app/output_folder.h"
#include "core/input_error.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "batch MANIFEST.yaml -o DIR [--jobs N] [--force] [--quiet] | -o DIR --slurm [--partition P] [--time T] "
    "[--cpus-per-task C] [--wait] | -o DIR --entry K | -o DIR --collect";
const std::vector<std::string> kValued = {"-o", "--jobs", "--entry", "--partition", "--time", "--cpus-per-task"};
const std::vector<std::string> kSwitches = {"--force", "--quiet", "--slurm", "--wait", "--collect"};
constexpr const char* kHelp =
    "Runs every entry of a manifest (docs/guides/teaching-assistant.md): a scene as `rotorlab run` does, a trajectory CSV as\n"
    "`render`, `plot` and `analyze` do, each into DIR/<id>/ (trajectory.csv, video.mp4, poster.png, plots/,\n"
    "result.csv, stderr.txt), then DIR/summary.csv and the gallery DIR/index.html. Exit codes: 0 every entry ok\n"
    "(or 'warning': its commands exited 0 but a flight check warned, badged so in the gallery), 1 some entry\n"
    "failed (summary.csv says why) or DIR cannot be written, 2 bad manifest (nothing run), 128 + N on signal N\n"
    "(130 Ctrl-C, 143 SIGTERM, 129 SIGHUP; finished entries kept, the others removed).\n"
    "  -o DIR                 output folder (required; created)\n"
    "  --jobs N               entries run at once (default: the number of cores)\n"
    "  --force                redo entries that are up to date (default: skip those whose result is ok and\n"
    "                         newer than their inputs, made by the same commands)\n"
    "  --quiet                no progress lines\n"
    "  --slurm                submit a Slurm job array instead (one task per entry) and a job after it that\n"
    "                         writes the summary and gallery; DIR must be on a filesystem the nodes share\n"
    "  --partition P          with --slurm: sbatch --partition (default: the cluster's default partition)\n"
    "  --time T               with --slurm: sbatch --time per task, e.g. 0:30:00 (default: the partition's)\n"
    "  --cpus-per-task C      with --slurm: sbatch --cpus-per-task (default: the cluster's, usually 1)\n"
    "  --wait                 with --slurm: return once the summary is written (sbatch --wait)\n"
    "  --entry K              run entry K only, 0-based in manifest order (what each array task runs;\n"
    "                         default: all)\n"
    "  --collect              write summary.csv and index.html from the entry folders (the job after the array)\n";

std::string required_dir(const std::vector<std::string>& args) {
  const std::string dir = flag_value(args, "-o", "");
  if (dir.empty()) throw InputError("option -o DIR is required (the folder for the entries and the gallery)");
  return dir;
}

std::vector<EntryResult> collected(const BatchManifest& m, const std::string& dir) {
  std::vector<EntryResult> results;
  for (const BatchEntry& e : m.entries) {
    results.push_back(read_entry_result(dir, e.id));
    results.back().title = card_title(e);
  }
  return results;
}

int write_report(const BatchManifest& m, const std::string& dir, const std::vector<EntryResult>& results, bool quiet) {
  const std::vector<std::string> files = write_batch_report(dir, batch_gallery_title(m), results);
  if (!quiet) {
    for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  }
  const bool all_ok = std::all_of(results.begin(), results.end(), [](const EntryResult& r) { return finished(r); });
  return all_ok ? kExitOk : kExitFailure;
}

void print_progress(const EntryResult& r, size_t done, size_t total) {
  std::printf("[%zu/%zu] %s: %s", done, total, r.id.c_str(), r.skipped ? "up to date" : r.status.c_str());
  if (!r.skipped) std::printf(" (exit %d, %.1f s)", r.exit_code, r.duration_s);
  if (r.status != "ok" && !r.message.empty()) std::printf(": %s", r.message.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

// N workers take the entries in order; a stop request lets no new entry start.
int run_locally(const BatchManifest& m, const std::string& dir, const std::vector<std::string>& args) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = static_cast<int>(number_flag(args, "--jobs", 1, 1024, "1 to 1024 entries at once", true).value_or(cores));
  const bool force = has_flag(args, "--force"), quiet = has_flag(args, "--quiet");
  const OutputFolderLock lock = prepare_output_folder(dir);
  const StopRequest* stop = &InterruptSignals::stop();
  std::vector<EntryResult> results(m.entries.size());
  std::atomic<size_t> next{0};
  size_t done = 0;
  std::mutex print;
  auto worker = [&] {
    for (size_t k; !stop->requested() && (k = next++) < m.entries.size();) {
      EntryResult r;
      try {
        r = run_batch_entry(m.entries[k], dir, force, stop);
      } catch (const std::exception& e) {  // e.g. DIR/<id> cannot be created: this entry's row, not the batch
        r.id = m.entries[k].id;
        r.status = "failed";
        r.exit_code = kExitFailure;
        r.message = std::string("rotorlab batch: error: ") + e.what();
      }
      const std::lock_guard<std::mutex> guard(print);
      results[k] = r;
      ++done;
      if (!quiet && r.status != "interrupted") print_progress(r, done, m.entries.size());
    }
  };
  std::vector<std::thread> workers;
  for (int i = 0; i < std::min<int>(jobs, static_cast<int>(m.entries.size())); ++i) workers.emplace_back(worker);
  for (auto& w : workers) w.join();
  if (stop->requested()) {
    std::fprintf(stderr, "rotorlab batch: interrupted (%s); finished entries are kept, unfinished ones removed; run "
                 "again to do the rest\n", strsignal(stop->signal()));
    return 128 + stop->signal();
  }
  std::vector<EntryResult> rows = collected(m, dir);
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].status == "not run" && !results[k].status.empty()) rows[k] = results[k];  // no folder to read it from
  }
  return write_report(m, dir, rows, quiet);
}

int run_one_entry(const BatchManifest& m, const std::string& dir, const std::vector<std::string>& args) {
  const double k = *number_flag(args, "--entry", 0, static_cast<double>(m.entries.size()) - 1,
                                "0 to " + std::to_string(m.entries.size() - 1) + " (the manifest's entries)");
  if (k != static_cast<double>(static_cast<size_t>(k))) throw InputError("--entry takes a whole number");
  fs::create_directories(dir);  // no folder lock: the array's tasks share DIR, each writes its own DIR/<id>/
  const EntryResult r = run_batch_entry(m.entries[static_cast<size_t>(k)], dir, has_flag(args, "--force"),
                                        &InterruptSignals::stop());
  print_progress(r, 1, 1);
  const int signal = InterruptSignals::stop().signal();
  return r.status == "interrupted" ? 128 + (signal ? signal : 2) : kExitOk;
}

int submit(const BatchManifest& m, const std::string& dir, const std::vector<std::string>& args) {
  SlurmOptions o;
  o.partition = flag_value(args, "--partition", "");
  o.time = flag_value(args, "--time", "");
  o.cpus_per_task = static_cast<int>(number_flag(args, "--cpus-per-task", 1, 4096, "1 to 4096", true).value_or(0));
  o.wait = has_flag(args, "--wait");
  {
    const OutputFolderLock lock = prepare_output_folder(dir);  // writable, and no local batch in it now
  }
  const SlurmSubmission s = submit_batch_to_slurm(self_executable(), m.file, dir, static_cast<int>(m.entries.size()),
                                                  o, &InterruptSignals::stop());
  std::printf("submitted job array %s (%zu tasks) and job %s for the summary and gallery\n", s.array_job_id.c_str(),
              m.entries.size(), s.collect_job_id.c_str());
  if (!o.wait) return kExitOk;
  std::printf("done: %s\n", (fs::path(dir) / "index.html").c_str());
  return s.collect_exit_code;
}

int run_batch(const std::vector<std::string>& args) {
  const std::vector<std::string> files = positionals(args, kValued);
  if (files.size() != 1) {
    throw InputError("expected one manifest file, got " + std::to_string(files.size()) + "; usage: rotorlab " + kUsage);
  }
  const int modes = has_flag(args, "--slurm") + has_flag(args, "--entry") + has_flag(args, "--collect");
  if (modes > 1) throw InputError("choose one of --slurm, --entry K and --collect");
  for (const char* f : {"--partition", "--time", "--cpus-per-task", "--wait"}) {
    if (has_flag(args, f) && !has_flag(args, "--slurm")) throw InputError(std::string(f) + " is for --slurm only");
  }
  const std::string dir = required_dir(args);
  const BatchManifest manifest = load_batch_manifest(files[0]);
  if (has_flag(args, "--entry")) return run_one_entry(manifest, dir, args);
  if (has_flag(args, "--slurm")) return submit(manifest, dir, args);
  if (has_flag(args, "--collect")) {
    const OutputFolderLock lock = prepare_output_folder(dir);
    return write_report(manifest, dir, collected(manifest, dir), false);
  }
  return run_locally(manifest, dir, args);
}

const bool kRegistered = register_command({"batch", kUsage, kValued, kSwitches, kHelp, &run_batch});

}  // namespace
}  // namespace rotorlab
