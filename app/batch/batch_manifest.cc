#include "app/batch/batch_manifest.h"

#include <glob.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/yaml/yaml_fields.h"
#include "render/settings/render_overrides.h"
#include "render/settings/render_settings.h"
#include "trajectory/trajectory_schema_file.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// Scene-only options: a trajectory entry has nothing to simulate, so they do not apply to it.
const std::vector<std::string> kSceneOnlyKeys = {"duration", "log-rate", "strict"};
const std::vector<std::string> kSwitchKeys = {"no-shadows", "no-hud", "no-trail", "strict"};

bool is_switch(const std::string& key) {
  return std::find(kSwitchKeys.begin(), kSwitchKeys.end(), key) != kSwitchKeys.end();
}

bool has_wildcard(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

bool is_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string line_of(const YamlSection& s, const std::string& key) {
  const std::string w = s.where(key);  // "file:line: field 'x'"
  return w.substr(0, w.find(": field"));
}

// An option map as flags, in the file's order; each checked here so that a typo costs no work.
std::vector<std::string> read_options(const YamlSection& section) {
  if (!section.node().IsMap()) section.fail("", "options are a map of option: value, as on the command line");
  std::vector<std::string> keys;
  for (const auto& kv : section.node()) keys.push_back(kv.first.as<std::string>());
  section.check_keys(batch_option_keys());
  std::vector<std::string> flags;
  for (const std::string& key : keys) {
    const YAML::Node value = section.node()[key];
    if (is_switch(key)) {
      if (section.boolean(key, false)) flags.push_back("--" + key);
      continue;
    }
    std::vector<YAML::Node> values;
    if (value.IsSequence() && key == "slow") {
      for (const auto& v : value) values.push_back(v);
    } else {
      values.push_back(value);
    }
    for (const auto& v : values) {
      if (!v.IsScalar()) section.fail(key, "expected a single value (as on the command line: --" + key + " VALUE)");
      flags.push_back("--" + key);
      flags.push_back(v.as<std::string>());
    }
  }
  // The render flags are checked by the code the commands use, with the manifest's line in front.
  try {
    RenderSettings settings;
    apply_render_overrides(settings, flags);
  } catch (const InputError& e) {
    throw InputError(line_of(section, "") + ": field '" + section.path() + "': " + e.what());
  }
  return flags;
}

std::vector<std::string> without_scene_only(const std::vector<std::string>& flags) {
  std::vector<std::string> out;
  for (size_t i = 0; i < flags.size(); ++i) {
    const std::string key = flags[i].substr(2);
    const bool scene_only = std::find(kSceneOnlyKeys.begin(), kSceneOnlyKeys.end(), key) != kSceneOnlyKeys.end();
    const bool valued = !is_switch(key);
    if (!scene_only) out.push_back(flags[i]);
    if (valued && i + 1 < flags.size()) {
      if (!scene_only) out.push_back(flags[i + 1]);
      ++i;
    }
  }
  return out;
}

// The flags as (flag, values) groups: a switch has none, --slow may have several.
std::vector<std::pair<std::string, std::vector<std::string>>> grouped(const std::vector<std::string>& flags) {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (size_t i = 0; i < flags.size(); ++i) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == flags[i]; });
    if (it == groups.end()) it = groups.insert(groups.end(), {flags[i], {}});
    if (!is_switch(flags[i].substr(2)) && i + 1 < flags.size()) it->second.push_back(flags[++i]);
  }
  return groups;
}

// The shared options with the entry's own in place of those it names (the commands take a flag's first value).
std::vector<std::string> merged(const std::vector<std::string>& shared, const std::vector<std::string>& own) {
  auto groups = grouped(shared);
  for (const auto& g : grouped(own)) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& s) { return s.first == g.first; });
    if (it == groups.end()) groups.push_back(g);
    else it->second = g.second;
  }
  std::vector<std::string> flags;
  for (const auto& [flag, values] : groups) {
    if (values.empty()) flags.push_back(flag);
    for (const auto& v : values) {
      flags.push_back(flag);
      flags.push_back(v);
    }
  }
  return flags;
}

std::string resolve(const std::string& base, const std::string& path) {
  return fs::path(path).is_absolute() ? path : (fs::path(base) / path).lexically_normal().string();
}

std::vector<std::string> glob_paths(const std::string& pattern, bool folders_only) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), folders_only ? GLOB_ONLYDIR : 0, nullptr, &g) == 0) {
    for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  }
  ::globfree(&g);
  if (folders_only) {
    out.erase(std::remove_if(out.begin(), out.end(), [](const std::string& p) { return !fs::is_directory(p); }),
              out.end());
  }
  return out;  // glob(3) sorts them
}

struct EntryReader {
  const BatchManifest& manifest;
  std::string base;
  std::vector<std::string> shared;

  BatchEntry common(const YamlSection& e, const std::string& where) const {
    BatchEntry entry;
    entry.where = where;
    entry.options = e.has("options") ? merged(shared, read_options(e.child("options"))) : shared;
    return entry;
  }

  void require_file(const YamlSection& e, const std::string& key, const std::string& path) const {
    if (!is_file(path)) e.fail(key, "file " + why_not_readable(path) + " (paths are relative to the manifest's folder)");
  }

  BatchEntry single(const YamlSection& e) const {
    e.check_keys({"id", "scene", "trajectory", "options"});
    BatchEntry entry = common(e, line_of(e, "id"));
    entry.id = e.text("id");
    if (!is_valid_batch_id(entry.id)) {
      e.fail("id", "'" + entry.id + "' is not a folder name: allowed: letters, digits, '.', '_' and '-', not first '.', "
             "not .tmp, not slurm, index.html or summary.csv");
    }
    if (!e.has("scene") && !e.has("trajectory")) e.fail("", "give scene: SCENE.yaml or trajectory: CSV (or both)");
    if (e.has("scene")) entry.scene = resolve(base, e.text("scene"));
    if (e.has("trajectory")) entry.trajectory = resolve(base, e.text("trajectory"));
    if (e.has("scene")) require_file(e, "scene", entry.scene);
    if (e.has("trajectory")) require_file(e, "trajectory", entry.trajectory);
    return entry;
  }

  // `glob: PATTERN` (a scene, or with `kind: trajectory` a CSV; `scene:` then the scene for all of them).
  std::vector<BatchEntry> expand(const YamlSection& e) const {
    e.check_keys({"glob", "kind", "scene", "options"});
    const std::string kind = e.choice("kind", {"scene", "trajectory"}, "scene");
    const std::string pattern = resolve(base, e.text("glob"));
    const fs::path pat(pattern);
    const bool by_folder = !has_wildcard(pat.filename().string());
    std::string shared_scene;
    if (e.has("scene")) {
      if (kind == "scene") e.fail("scene", "a scene glob lists the scenes; scene: is for kind: trajectory");
      shared_scene = resolve(base, e.text("scene"));
      require_file(e, "scene", shared_scene);
    }
    std::vector<std::string> files;
    if (by_folder) {
      for (const auto& d : glob_paths(pat.parent_path().string(), true)) {
        files.push_back((fs::path(d) / pat.filename()).string());
      }
    } else {
      files = glob_paths(pattern, false);
    }
    if (files.empty()) e.fail("glob", "'" + pattern + "' matches no " + (by_folder ? "folder" : "file"));
    std::vector<BatchEntry> out;
    for (const std::string& f : files) {
      BatchEntry entry = common(e, line_of(e, "glob"));
      entry.id = by_folder ? fs::path(f).parent_path().filename().string() : fs::path(f).stem().string();
      if (kind == "scene") entry.scene = f;
      if (kind == "trajectory") {
        entry.trajectory = f;
        entry.scene = shared_scene;
      }
      if (!is_valid_batch_id(entry.id)) {
        e.fail("glob", "'" + f + "' gives the id '" + entry.id + "', which is not a folder name (allowed: letters, "
               "digits, '.', '_' and '-'); list that entry with its own id:");
      }
      out.push_back(entry);
    }
    return out;
  }
};

}  // namespace

const std::vector<std::string>& batch_option_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : render_override_valued_flags()) k.push_back(f.substr(2));
    for (const auto& f : render_override_switches()) k.push_back(f.substr(2));
    for (const char* own : {"panels", "duration", "log-rate", "strict"}) k.emplace_back(own);
    return k;
  }();
  return keys;
}

bool is_valid_batch_id(const std::string& id) {
  if (id.empty() || id[0] == '.' || id.size() > 200 || id.find(".tmp") != std::string::npos) return false;
  for (const char* taken : {"slurm", "index.html", "summary.csv"}) {  // what the batch writes beside the entries
    if (id == taken) return false;
  }
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

std::vector<std::string> BatchEntry::inputs() const {
  std::vector<std::string> files;
  if (!scene.empty()) files.push_back(scene);
  if (!trajectory.empty()) {
    files.push_back(trajectory);
    files.push_back(schema_path_for(trajectory));  // read with it when present (an absent file is never newer)
  }
  return files;
}

std::string batch_gallery_title(const BatchManifest& manifest) {
  if (!manifest.title.empty()) return manifest.title;
  const fs::path folder = fs::absolute(fs::path(manifest.file)).lexically_normal().parent_path();
  const std::string name = folder.filename().string();
  return name.empty() ? fs::path(manifest.file).filename().string() : name;
}

BatchManifest load_batch_manifest(const std::string& file) {
  BatchManifest manifest;
  manifest.file = file;
  const YamlSection root = load_yaml_file(file, "batch manifest");
  if (!root.node().IsMap()) root.fail("", "a batch manifest is a map with entries: (and optional options:)");
  root.check_keys({"title", "options", "entries"});
  if (root.has("title")) manifest.title = root.text("title");
  EntryReader reader{manifest, fs::path(file).parent_path().string(), {}};
  if (reader.base.empty()) reader.base = ".";
  if (root.has("options")) reader.shared = read_options(root.child("options"));
  std::map<std::string, std::string> seen;  // id -> where
  for (const YamlSection& e : root.items("entries")) {
    if (!e.node().IsMap()) e.fail("", "each entry is a map: {id: ID, scene: FILE} or {glob: PATTERN}");
    const std::vector<BatchEntry> entries = e.has("glob") ? reader.expand(e) : std::vector<BatchEntry>{reader.single(e)};
    for (BatchEntry entry : entries) {
      if (!entry.is_scene()) entry.options = without_scene_only(entry.options);
      const auto [it, fresh] = seen.emplace(entry.id, entry.where);
      if (!fresh) {
        throw InputError(entry.where + ": duplicate id '" + entry.id + "' (first at " + it->second +
                         "); each entry needs its own id, it names the entry's folder");
      }
      manifest.entries.push_back(entry);
    }
  }
  if (manifest.entries.empty()) root.fail("entries", "the manifest lists no entries");
  return manifest;
}

}  // namespace rotorlab
