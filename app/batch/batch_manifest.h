#pragma once
// The manifest of `rotorlab batch` (docs/guides/teaching-assistant.md "Batch a class"): a YAML file listing entries,
// each a scene (simulated, plotted and rendered as `rotorlab run` does) or a trajectory CSV with an optional
// scene (rendered and plotted as `render`, `plot` and `analyze` do), with an id, and options shared by all.
//   title: "Exercise 3: PD hover"             # the gallery's heading (default: the manifest's folder name)
//   options: {width: 640, height: 360, duration: 10, camera: chase, panels: right}
//   entries:
//     - {id: alice, scene: submissions/alice/scene.yaml}
//     - {id: bob, trajectory: bob/flight.csv, scene: scenes/quad_x.yaml, options: {camera: top}}
//     - {glob: submissions/*/scene.yaml}       # id: the folder that * matched (else the file's stem)
// Paths are relative to the manifest's folder. Everything is checked before any work starts: a missing file,
// a duplicate id, an unknown key or a bad option is an InputError naming the manifest's file:line. A glob
// whose wildcard names folders (`subs/*/scene.yaml`) lists every folder; one without the file becomes a
// failed entry (its row holds the message `rotorlab run` gives for that file) instead of stopping the batch.
#include <string>
#include <vector>

namespace rotorlab {

struct BatchEntry {
  std::string id;
  std::string scene;       // the scene file ("" for a trajectory entry without scene)
  std::string trajectory;  // the trajectory CSV ("" for a scene entry)
  std::vector<std::string> options;  // command-line flags, shared then the entry's own: {"--width", "640"}
  std::string where;       // "manifest.yaml:12", for messages

  bool is_scene() const { return trajectory.empty(); }
  // The files the entry reads (a trajectory's schema file among them, whether or not it exists): outputs
  // older than one of them are redone.
  std::vector<std::string> inputs() const;
};

struct BatchManifest {
  std::string file;
  std::string title;  // `title:`, "" when the manifest has none
  std::vector<BatchEntry> entries;
};

// The gallery page's heading: the manifest's title, else the name of the folder it lies in ("class" for
// scenes/class/manifest.yaml), else the file's name.
std::string batch_gallery_title(const BatchManifest& manifest);

// Throws InputError "FILE:LINE: ..." as described above.
BatchManifest load_batch_manifest(const std::string& file);

// The option keys a manifest accepts (the run/render flags without "--"), for messages and the manual.
const std::vector<std::string>& batch_option_keys();

// Ids name folders: letters, digits, '.', '_' and '-', not starting with '.', without ".tmp" (temporaries'
// names), and none of slurm, index.html, summary.csv (the batch's own files beside the entries).
bool is_valid_batch_id(const std::string& id);

}  // namespace rotorlab
