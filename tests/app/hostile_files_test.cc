// Hostile file systems, in the bad-input suite's form: every reader given a folder, a FIFO or a device
// (refused at once with what the path is, never waited on), inputs sized to exhaust memory (a 10^7-row log,
// a CSV of one endless line or 10^5+ columns, a glTF whose nodes reuse the next one twice), a CSV with a
// byte order mark (accepted), and output folders with planted links and special files (never followed,
// never replaced). Each case checks the exit code, the message, the output folder, and that nothing
// outside the output folder changed.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "tests/support/in_process.h"
#include "tests/support/output_state.h"
#include "tests/support/scratch_files.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

std::string scratch() {
  static const std::string dir = test::make_scratch_dir("hostile_files");
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  return test::write_scratch_file(scratch(), name, text);
}

std::string fifo(const std::string& name) {
  const std::string path = scratch() + "/" + name;
  fs::remove(path);
  EXPECT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
  return path;
}

std::string folder(const std::string& name) {
  const std::string path = scratch() + "/" + name;
  fs::create_directories(path);
  return path;
}

const std::string kScene = test::read_scratch_file("tests/data/scenes/hover_quad_x.yaml");
const std::string kCsv = "tests/render/data/rpy_short.csv";
const std::string kPng = "tests/app/data/compare_base.png";

// What is in the scratch folder outside `out` (path -> size and modification time), to show nothing changed.
std::map<std::string, std::string> outside(const std::string& out) {
  std::map<std::string, std::string> seen;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(scratch(), error); it != fs::recursive_directory_iterator(); ++it) {
    const std::string p = it->path().string();
    if (p.rfind(out, 0) == 0) {
      it.disable_recursion_pending();
      continue;
    }
    struct stat info {};
    if (::lstat(p.c_str(), &info) != 0) continue;
    if (S_ISLNK(info.st_mode)) it.disable_recursion_pending();
    seen[p] = std::to_string(info.st_size) + "@" + std::to_string(info.st_mtim.tv_nsec) + std::to_string(info.st_mtim.tv_sec);
  }
  return seen;
}

struct Case {
  std::string name;
  std::vector<std::string> args;     // "OUT" is replaced by the case's output folder
  int exit_code;
  std::vector<std::string> message;  // each must appear in stderr
};

// `planted`: the case put a file of its own in the output folder (a link, a FIFO), so the folder is not
// empty afterwards; what rotorlab may not leave there is then only its temporaries.
void run_cases(const std::vector<Case>& cases, bool planted = false) {
  for (const Case& c : cases) {
    const std::string out = scratch() + "/out_" + c.name;
    const std::vector<std::string> args = test::with_output_folder(c.args, out);
    const auto before = outside(out);
    const test::Captured r = test::run_in_process(args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.name << "\n" << r.err;
    for (const std::string& m : c.message) EXPECT_NE(r.err.find(m), std::string::npos) << c.name << ": " << m << "\n" << r.err;
    if (!planted) {
      EXPECT_TRUE(testing::final_files_in(out).empty()) << c.name;
      EXPECT_FALSE(fs::exists(fs::path(out) / ".rotorlab.lock")) << c.name;
    }
    EXPECT_TRUE(testing::temporaries_in(out).empty()) << c.name;
    EXPECT_EQ(outside(out), before) << c.name << ": something outside the output folder changed";
  }
}

// Folders, FIFOs and a device where every reader expects a regular file: refused at once, saying what it is.
TEST(HostileFiles, EveryReaderRefusesAFolderAFifoOrADeviceSayingWhatItIs) {
  const std::string dir = folder("a_folder.csv"), pipe = fifo("a_fifo.csv"), device = scratch() + "/zero.csv";
  fs::remove(device);
  fs::create_symlink("/dev/zero", device);  // named .csv, as compare picks CSV or PNG by the name
  const std::string scene_dir = folder("a_folder.yaml"), scene_pipe = fifo("a_fifo.yaml");
  const std::string png_dir = folder("a_folder.png"), png_pipe = fifo("a_fifo.png");
  const std::vector<std::string> small = {"--width", "64", "--height", "36", "--quiet"};
  auto render = [&](const std::string& csv) {
    std::vector<std::string> a = {"render", "--trajectory", csv, "-o", "OUT"};
    a.insert(a.end(), small.begin(), small.end());
    return a;
  };
  std::vector<Case> cases;
  for (const auto& [what, path] : std::vector<std::pair<std::string, std::string>>{
           {"is a directory", dir}, {"is a FIFO (named pipe)", pipe}, {"is a character device", device}}) {
    const std::string tag = what.substr(5, 3);
    cases.push_back({"render_" + tag, render(path), 2, {path + ": trajectory file " + what + ", not a regular file"}});
    cases.push_back({"plot_" + tag, {"plot", "--trajectory", path, "-o", "OUT"}, 2, {path + ": trajectory file " + what}});
    cases.push_back({"analyze_" + tag, {"analyze", "--trajectory", path, "-o", "OUT"}, 2, {path + ": trajectory file " + what}});
    cases.push_back({"compare_csv_" + tag, {"compare", path, kCsv}, 2, {path + ": trajectory file " + what}});
  }
  for (const auto& [what, path] : std::vector<std::pair<std::string, std::string>>{
           {"is a directory", scene_dir}, {"is a FIFO (named pipe)", scene_pipe}, {"is a character device", "/dev/null"}}) {
    const std::string tag = what.substr(5, 3);
    cases.push_back({"simulate_" + tag, {"simulate", path, "-o", "OUT"}, 2, {path + ": scene file " + what}});
    cases.push_back({"tune_" + tag, {"tune", path, "-o", "OUT", "--target", "attitude=0.2"}, 2, {path + ": scene file " + what}});
    cases.push_back({"batch_" + tag, {"batch", path, "-o", "OUT"}, 2, {path + ": batch manifest " + what}});
  }
  cases.push_back({"compare_png_dir", {"compare", png_dir, kPng}, 2, {png_dir + ": PNG file is a directory"}});
  cases.push_back({"compare_png_fifo", {"compare", kPng, png_pipe}, 2, {png_pipe + ": PNG file is a FIFO (named pipe)"}});
  // A manifest entry's scene that is a FIFO: the line of the entry and what the file is.
  const std::string entry_manifest = write_file("fifo_entry.yaml", "entries:\n  - {id: a, scene: a_fifo.yaml}\n");
  cases.push_back({"batch_entry_fifo", {"batch", entry_manifest, "-o", "OUT"}, 2,
                   {entry_manifest + ":2:", "is a FIFO (named pipe), not a regular file"}});
  // A mesh that is a FIFO or a folder: the scene's line, the path tried and what it is.
  const std::string mesh_pipe = fifo("a_fifo.obj");
  const std::string mesh_scene = write_file("fifo_mesh.yaml", kScene + "world:\n  objects:\n    - {mesh: a_fifo.obj}\n");
  cases.push_back({"mesh_fifo", {"simulate", mesh_scene, "-o", "OUT"}, 2, {mesh_scene + ":", mesh_pipe, "a FIFO (named pipe), not a regular file"}});
  folder("a_folder.obj");
  const std::string dir_mesh_scene = write_file("dir_mesh.yaml", kScene + "world:\n  objects:\n    - {mesh: a_folder.obj}\n");
  cases.push_back({"mesh_dir", {"simulate", dir_mesh_scene, "-o", "OUT"}, 2, {"a_folder.obj (a directory, not a regular file)"}});
  // The schema beside a CSV, a FIFO: refused, not waited on.
  const std::string csv_with_fifo_schema = write_file("fifo_schema.csv", test::read_scratch_file(kCsv));
  fifo("fifo_schema.schema.json");
  cases.push_back({"schema_fifo", {"plot", "--trajectory", csv_with_fifo_schema, "-o", "OUT"}, 2,
                   {"fifo_schema.schema.json: the trajectory schema beside " + csv_with_fifo_schema + " is a FIFO"}});
  EXPECT_GE(cases.size(), 25u);
  run_cases(cases);
}

// A glTF whose 26 nodes each list the next one twice: 2^25 instances for assimp to build from 1 kB.
std::string gltf_dag(int levels) {
  std::string nodes;
  for (int i = 0; i < levels; ++i) {
    nodes += std::string(i ? "," : "") + "{\"children\":[" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]}";
  }
  nodes += ",{\"mesh\":0}";
  return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[" + nodes +
         "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]}";
}

TEST(HostileFiles, InputsSizedToExhaustMemoryAreRefusedBeforeTheyAre) {
  std::vector<Case> cases;
  const std::string dag = write_file("dag.gltf", gltf_dag(25));
  const std::string dag_scene = write_file("dag.yaml", kScene + "world:\n  objects:\n    - {mesh: dag.gltf}\n");
  const std::vector<std::string> small = {"--width", "64", "--height", "36", "--quiet"};
  std::vector<std::string> render_dag = {"render", "--scene", dag_scene, "--trajectory", kCsv, "-o", "OUT"};
  render_dag.insert(render_dag.end(), small.begin(), small.end());
  cases.push_back({"gltf_dag", render_dag, 2, {"mesh file '", "more than 100000 node instances", "Input limits"}});
  const std::string cycle = write_file("cycle.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"children\":[1]},{\"children\":[0]}]}");
  const std::string cycle_scene = write_file("cycle.yaml", kScene + "world:\n  objects:\n    - {mesh: cycle.gltf}\n");
  std::vector<std::string> render_cycle = {"render", "--scene", cycle_scene, "--trajectory", kCsv, "-o", "OUT"};
  render_cycle.insert(render_cycle.end(), small.begin(), small.end());
  cases.push_back({"gltf_cycle", render_cycle, 2, {"is its own ancestor"}});
  // A glTF whose buffer is a FIFO: assimp opens it through InputFile, which refuses it at once.
  fifo("buffer_fifo.bin");
  const std::string buffered = write_file("buffered.gltf",
      "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
      "\"buffers\":[{\"uri\":\"buffer_fifo.bin\",\"byteLength\":36}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]}");
  const std::string buffered_scene = write_file("buffered.yaml", kScene + "world:\n  objects:\n    - {mesh: buffered.gltf}\n");
  std::vector<std::string> render_buffered = {"render", "--scene", buffered_scene, "--trajectory", kCsv, "-o", "OUT"};
  render_buffered.insert(render_buffered.end(), small.begin(), small.end());
  cases.push_back({"gltf_buffer_fifo", render_buffered, 2, {"buffer_fifo.bin", "is a FIFO (named pipe), not a regular file"}});
  // A 10^7-row log of a quadrotor's columns: within the row limit, over the memory budget, with the number.
  std::string long_log = kScene;
  long_log.replace(long_log.find("duration_s: 3"), 13, "duration_s: 9999");
  long_log.replace(long_log.find("log_rate_hz: 50"), 15, "log_rate_hz: 1000");
  const std::string long_scene = write_file("long_log.yaml", long_log);
  // Named by the scene file, the line and the key that set the rows (or the options that overrode them).
  cases.push_back({"log_memory", {"simulate", long_scene, "-o", "OUT"}, 2,
                   {long_scene + ":23: field 'simulation.log_rate_hz': the trajectory log (duration_s / log period + 1 rows) "
                    "needs about", "9999001 rows x", "more than the memory budget of 2048 MiB", "--no-limits"}});
  const std::string hover = write_file("hover.yaml", kScene);
  cases.push_back({"log_memory_options", {"simulate", hover, "--duration", "9999", "--log-rate", "1000", "-o", "OUT"}, 2,
                   {hover + ": options --duration/--log-rate: the trajectory log", "9999001 rows x", "2048 MiB"}});
  // CSVs: one line of 20 MiB (sparse, no disk), 100001 columns, more lines than the row limit.
  const std::string one_line = write_file("one_line.csv", "t,x,y,z\n0,");
  fs::resize_file(one_line, 20u << 20);
  cases.push_back({"csv_endless_line", {"analyze", "--trajectory", one_line}, 2, {one_line + ":2: the line is longer than 16 MiB"}});
  std::string wide = "t";
  for (int c = 0; c < 100000; ++c) wide += ",c" + std::to_string(c);
  const std::string wide_csv = write_file("wide.csv", wide + "\n");
  cases.push_back({"csv_wide", {"plot", "--trajectory", wide_csv, "-o", "OUT"}, 2, {wide_csv + ":1: 100001 columns, more than the limit of 100000"}});
  const std::string many_rows = write_file("many_rows.csv", "t,x\n" + std::string(10'000'001, '\n'));
  cases.push_back({"csv_rows", {"analyze", "--trajectory", many_rows}, 2, {many_rows + ": 10000003 rows (lines in the file) exceed the limit of 1e+07"}});
  const std::string huge_csv = write_file("huge.csv", "t,x\n0,0\n");
  fs::resize_file(huge_csv, (4ull << 30) + 1);
  cases.push_back({"csv_file_size", {"render", "--trajectory", huge_csv, "-o", "OUT", "--quiet"}, 2,
                   {huge_csv + ": trajectory file is 4294967297 bytes, more than the limit of 4 GiB"}});
  run_cases(cases);
}

TEST(HostileFiles, ACsvWithAByteOrderMarkIsRead) {
  const std::string csv = write_file("bom.csv", "\xEF\xBB\xBF" + test::read_scratch_file(kCsv));
  const std::string out = scratch() + "/out_bom";
  const test::Captured r = test::run_in_process({"plot", "--trajectory", csv, "-o", out});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out + "/plots/position.png")) << r.err;
  const test::Captured a = test::run_in_process({"analyze", "--trajectory", csv});
  EXPECT_EQ(a.exit_code, 0) << a.err;
}

// Planted links and special files in an output folder: refused (exit 1, or compare's 4), the link's
// target untouched, nothing written through them.
TEST(HostileFiles, OutputsNeverFollowAPlantedLinkOrReplaceASpecialFile) {
  const std::string victim = write_file("victim.txt", "keep me\n");
  const std::string victim_dir = folder("victim_dir");
  std::vector<Case> cases;
  auto planted = [&](const std::string& name, const std::string& entry, const std::string& target) {
    const std::string out = scratch() + "/out_" + name;
    fs::remove_all(out);
    fs::create_directories(out);
    fs::create_symlink(target, fs::path(out) / entry);
  };
  planted("lock_link", ".rotorlab.lock", victim);
  cases.push_back({"lock_link", {"simulate", "tests/data/scenes/hover_quad_x.yaml", "-o", "OUT"}, 1,
                   {"/.rotorlab.lock is a symbolic link, not a lock rotorlab made"}});
  planted("lock_link_missing", ".rotorlab.lock", scratch() + "/created_outside.txt");
  cases.push_back({"lock_link_missing", {"analyze", "--trajectory", kCsv, "-o", "OUT"}, 1, {"is a symbolic link"}});
  planted("plots_link", "plots", victim_dir);
  cases.push_back({"plots_link", {"plot", "--trajectory", kCsv, "-o", "OUT"}, 1,
                   {"plots is a symbolic link inside the output folder, not a folder", "nothing was written"}});
  planted("csv_link", "trajectory.csv", victim);
  cases.push_back({"csv_link", {"simulate", "tests/data/scenes/hover_quad_x.yaml", "-o", "OUT"}, 1,
                   {"trajectory.csv is a symbolic link, not a regular file; rotorlab replaces only regular files"}});
  const std::string diff_fifo = fifo("diff_fifo.png");
  cases.push_back({"diff_fifo", {"compare", kPng, "tests/app/data/compare_changed.png", "--diff", diff_fifo}, 4,
                   {diff_fifo + " is a FIFO (named pipe), not a regular file"}});
  cases.push_back({"diff_device", {"compare", kPng, "tests/app/data/compare_changed.png", "--diff", "/dev/full"}, 4,
                   {"/dev/full is a character device, not a regular file; rotorlab replaces only regular files"}});
  {
    const std::string out = scratch() + "/out_csv_dir";
    fs::create_directories(out + "/trajectory.csv");
  }
  cases.push_back({"csv_dir", {"simulate", "tests/data/scenes/hover_quad_x.yaml", "-o", "OUT"}, 1,
                   {"trajectory.csv is a directory, not a regular file"}});
  {
    const std::string out = scratch() + "/out_lock_fifo";
    fs::create_directories(out);
    ::mkfifo((out + "/.rotorlab.lock").c_str(), 0644);
  }
  cases.push_back({"lock_fifo", {"simulate", "tests/data/scenes/hover_quad_x.yaml", "-o", "OUT"}, 1,
                   {".rotorlab.lock is a FIFO (named pipe), not a lock rotorlab made"}});
  run_cases(cases, /*planted=*/true);
  EXPECT_EQ(test::read_scratch_file(victim), "keep me\n");
  EXPECT_TRUE(fs::is_empty(victim_dir));
  EXPECT_FALSE(fs::exists(scratch() + "/created_outside.txt"));
  struct stat full {};
  ASSERT_EQ(::stat("/dev/full", &full), 0);
  EXPECT_TRUE(S_ISCHR(full.st_mode)) << "the device is still a device";
  EXPECT_TRUE(fs::is_symlink(scratch() + "/out_csv_link/trajectory.csv")) << "the link was not replaced either";
}

}  // namespace
}  // namespace rotorlab
