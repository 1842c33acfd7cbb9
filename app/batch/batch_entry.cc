#include "app/batch/batch_entry.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/batch/child_process.h"
#include "app/batch/csv_rows.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/input_limits.h"
#include "core/yaml/yaml_fields.h"
#include "render/image/png_io.h"
#include "render/video/video_probe.h"
#include "trajectory/trajectory_schema_file.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kResultFile = "result.csv";
constexpr const char* kCommandsFile = "commands.txt";
constexpr const char* kErrorsFile = "stderr.txt";
constexpr const char* kLogFile = "log.txt";
const CsvRow kResultColumns = {"id", "status", "exit_code", "message", "duration_s"};
// The step-response numbers the summary keeps, per channel (trajectory/step_metrics.h).
const std::vector<std::string> kMetricColumns = {"rise_time_s", "overshoot_percent", "settling_time_s",
                                                 "steady_state_error"};

// A file the batch or its children wrote, "" when there is none yet; read through InputFile (a FIFO or a
// folder planted under that name is refused, not read or waited on).
std::string read_text(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";
  return read_input_file(path, "batch file", InputLimits::kMaxResultFileBytes);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
  }
  return lines;
}

// The line a user would act on: the command's "error:" line, else (failed) its last line, else (ok) its first
// warning; a death by signal says which.
std::string message_from(const std::string& stderr_text, const ChildResult& r) {
  const std::vector<std::string> lines = lines_of(stderr_text);
  std::string message;
  for (const std::string& l : lines) {
    if (l.find(": error: ") != std::string::npos) {
      message = l;
      break;
    }
  }
  if (message.empty() && r.exit_code == 0) {  // a warning if any: a note (what a preview left out) is no finding
    for (const std::string& l : lines) {
      if (l.find(": note: ") == std::string::npos) {
        message = l;
        break;
      }
    }
  }
  if (message.empty() && !lines.empty() && r.exit_code != 0) message = lines.back();
  if (r.signal != 0) {
    const std::string died = std::string("killed by signal ") + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
    message = message.empty() ? died : died + "; last message: " + message;
  }
  return message;
}

double mtime_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return -1.0;
  return static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
}

std::string commands_text(const std::vector<std::vector<std::string>>& commands) {
  std::string text;
  for (const auto& c : commands) {
    for (size_t i = 0; i < c.size(); ++i) text += (i ? " " : "") + c[i];
    text += '\n';
  }
  return text;
}

// The first step of each channel in DIR/plots/step_response.csv, as channel_metric columns.
std::vector<std::pair<std::string, std::string>> read_metrics(const std::string& entry_dir) {
  std::vector<std::pair<std::string, std::string>> metrics;
  const std::string path = (fs::path(entry_dir) / "plots" / "step_response.csv").string();
  if (!fs::exists(path)) return metrics;
  const std::vector<CsvRow> rows = parse_csv(read_text(path));
  if (rows.empty()) return metrics;
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < rows[0].size(); ++i) column[rows[0][i]] = i;
  if (!column.count("channel")) return metrics;
  std::vector<std::string> seen;
  for (size_t r = 1; r < rows.size(); ++r) {
    const std::string& channel = rows[r][column["channel"]];
    if (std::find(seen.begin(), seen.end(), channel) != seen.end()) continue;
    seen.push_back(channel);
    for (const std::string& m : kMetricColumns) {
      if (column.count(m) && column[m] < rows[r].size()) metrics.emplace_back(channel + "_" + m, rows[r][column[m]]);
    }
  }
  return metrics;
}

// poster.png: the middle frame of the video, for the gallery's card before it plays.
void write_poster(const std::string& entry_dir) {
  const std::string video = (fs::path(entry_dir) / "video.mp4").string();
  if (!fs::exists(video)) return;
  const VideoInfo info = probe_video(video);
  if (info.frames <= 0) return;
  write_png((fs::path(entry_dir) / "poster.png").string(), decode_video_frame(video, info.frames / 2));
}

void write_result(const std::string& dir, const EntryResult& r) {
  CsvRow header = kResultColumns, row = {r.id, r.status, std::to_string(r.exit_code), r.message, ""};
  char duration[32];
  std::snprintf(duration, sizeof(duration), "%.2f", r.duration_s);
  row[4] = duration;
  for (const auto& [k, v] : r.metrics) {
    header.push_back(k);
    row.push_back(v);
  }
  write_file_atomically((fs::path(dir) / kResultFile).string(), csv_line(header) + csv_line(row));
}

bool up_to_date(const BatchEntry& entry, const std::string& folder, const std::string& commands) {
  const std::string result = (fs::path(folder) / kResultFile).string();
  const double made = mtime_of(result);
  if (made < 0 || read_text((fs::path(folder) / kCommandsFile).string()) != commands) return false;
  for (const std::string& in : entry.inputs()) {
    if (mtime_of(in) >= made) return false;
  }
  return finished(read_entry_result(fs::path(folder).parent_path().string(), entry.id));
}

}  // namespace

bool finished(const EntryResult& r) { return r.status == "ok" || r.status == "warning"; }

std::string card_title(const BatchEntry& entry) {
  if (!entry.is_scene()) return entry.id;
  try {
    const YamlSection root = load_yaml_file(entry.scene);
    if (root.has("render") && root.child("render").has("title")) {
      const std::string title = root.child("render").text("title", "");
      if (!title.empty() && title != entry.id) return entry.id + ": " + title;
    }
  } catch (const std::exception&) {
    // A scene that does not read is the entry's failure to report (its run says why), not the title's.
  }
  return entry.id;
}

std::string status_of_exit(int exit_code) {
  switch (exit_code) {
    case 0: return "ok";
    case 1: return "failed";
    case 2: return "bad input";
    case 3: return "diverged";
    case 129: case 130: case 131: case 141: case 143: return "interrupted";  // 128 + a stop signal
    default: return exit_code > 128 ? "crashed" : "failed";
  }
}

std::vector<std::vector<std::string>> entry_commands(const BatchEntry& entry, const std::string& out_dir) {
  std::vector<std::vector<std::string>> commands;
  auto with_options = [&](std::vector<std::string> c) {
    for (const auto& o : entry.options) c.push_back(o);
    return c;
  };
  // The HUD names the entry, not the file every submission shares (scene.yaml).
  if (entry.is_scene()) {
    commands.push_back(with_options({"run", entry.scene, "-o", out_dir, "--quiet", "--title", card_title(entry)}));
    // The card's 3D replay (docs/replays.md), from the trajectory the run wrote: nothing is simulated twice.
    commands.push_back({"export", "--trajectory", (fs::path(out_dir) / "trajectory.csv").string(), "--scene",
                        entry.scene, "-o", out_dir, "--quiet", "--title", card_title(entry)});
    return commands;
  }
  std::vector<std::string> scene;
  if (!entry.scene.empty()) scene = {"--scene", entry.scene};
  std::vector<std::string> render = {"render", "--trajectory", entry.trajectory, "-o", out_dir, "--quiet",
                                     "--title", entry.id};
  render.insert(render.end(), scene.begin(), scene.end());
  commands.push_back(with_options(render));
  std::vector<std::string> plot = {"plot", "--trajectory", entry.trajectory, "-o", out_dir};
  plot.insert(plot.end(), scene.begin(), scene.end());
  commands.push_back(plot);
  commands.push_back({"analyze", "--trajectory", entry.trajectory, "-o", (fs::path(out_dir) / "plots").string()});
  std::vector<std::string> replay = {"export", "--trajectory", entry.trajectory, "-o", out_dir, "--quiet", "--title", entry.id};
  replay.insert(replay.end(), scene.begin(), scene.end());
  commands.push_back(replay);
  return commands;
}

EntryResult run_batch_entry(const BatchEntry& entry, const std::string& out_dir, bool force, const StopRequest* stop) {
  const std::string folder = (fs::path(out_dir) / entry.id).string();
  // The commands as recorded name the final folder, so that a re-run compares like with like.
  const std::string commands = commands_text(entry_commands(entry, folder));
  if (!force && up_to_date(entry, folder, commands)) {
    EntryResult r = read_entry_result(out_dir, entry.id);
    r.skipped = true;
    r.title = card_title(entry);
    return r;
  }
  // A re-run replaces what an entry's commands write; anything else a user put in the folder stays.
  AtomicFolder tmp(folder, {kResultFile, kCommandsFile, kErrorsFile, kLogFile, "video.mp4", "poster.png", "plots",
                            "trajectory.csv", "trajectory.schema.json", "flight.glb", "replay.html"});
  const std::string work = tmp.temporary_path();
  const std::string program = self_executable();
  EntryResult r;
  r.id = entry.id;
  r.title = card_title(entry);
  r.exit_code = 0;
  const std::string errors = (fs::path(work) / kErrorsFile).string();
  for (std::vector<std::string> argv : entry_commands(entry, work)) {
    argv.insert(argv.begin(), program);
    const std::string before = read_text(errors);
    const ChildResult c = run_child(argv, (fs::path(work) / kLogFile).string(), errors, stop);
    r.duration_s += c.wall_s;
    r.exit_code = c.exit_code;
    // A later command's silence keeps an earlier one's warning (the flight checks print during `run`).
    const std::string message = message_from(read_text(errors).substr(before.size()), c);
    if (c.exit_code != 0 || !message.empty()) r.message = message;
    if (c.exit_code != 0) break;
  }
  r.status = status_of_exit(r.exit_code);
  // A command that finished but warned (a flight check: under the floor, out of the flight volume, rotors
  // saturated) is not "ok": its own row and badge, while the exit code stays the command's.
  if (r.exit_code == 0 && read_text(errors).find(": warning: ") != std::string::npos) r.status = "warning";
  if (r.status == "interrupted" || (stop != nullptr && stop->requested())) {
    r.status = "interrupted";
    return r;  // the temporary folder goes with `tmp`
  }
  try {  // the command's outputs are whole; what the batch adds to them must not lose the entry's row
    if (r.exit_code == 0 || r.exit_code == 3) write_poster(work);
    r.metrics = read_metrics(work);
    if (!entry.is_scene() && r.exit_code == 0) {
      fs::copy_file(entry.trajectory, fs::path(work) / "trajectory.csv");
      // Its schema file goes with it, so the entry's folder reads back with the units the commands used.
      const std::string schema = schema_path_for(entry.trajectory);
      if (fs::exists(schema)) fs::copy_file(schema, fs::path(work) / "trajectory.schema.json");
    }
  } catch (const std::exception& e) {
    r.status = "failed";
    r.exit_code = 1;
    r.message = std::string("rotorlab batch: error: ") + e.what();
  }
  write_file_atomically((fs::path(work) / kCommandsFile).string(), commands);
  write_result(work, r);
  tmp.commit();
  return r;
}

EntryResult read_entry_result(const std::string& out_dir, const std::string& id) {
  EntryResult r;
  r.id = id;
  r.status = "not run";
  const std::string path = (fs::path(out_dir) / id / kResultFile).string();
  if (!fs::exists(path)) return r;
  std::vector<CsvRow> rows;
  try {
    rows = parse_csv(read_text(path));
  } catch (const InputError& e) {  // a FIFO or a folder under that name: the row says what it is
    r.message = e.what();
    return r;
  }
  if (rows.size() != 2 || rows[0].size() != rows[1].size() || rows[0].size() < kResultColumns.size()) {
    r.message = path + ": unreadable result (expected a header and one row)";
    return r;
  }
  r.status = rows[1][1];
  r.exit_code = std::atoi(rows[1][2].c_str());
  r.message = rows[1][3];
  r.duration_s = std::atof(rows[1][4].c_str());
  for (size_t i = kResultColumns.size(); i < rows[0].size(); ++i) r.metrics.emplace_back(rows[0][i], rows[1][i]);
  r.has_video = fs::exists(fs::path(out_dir) / id / "video.mp4");
  r.has_replay = fs::exists(fs::path(out_dir) / id / "replay.html");
  return r;
}

}  // namespace rotorlab
