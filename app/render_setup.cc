#include "app/render_setup.h"

#include <filesystem>

#include "app/command.h"
#include "render/arm_parts.h"
#include "plot/scope_panels.h"
#include "sim/input_error.h"

namespace rotorlab {

RenderSettings settings_from_scene(const Scene& scene) {
  const YAML::Node section = scene.root["render"];
  const std::string dir = std::filesystem::path(scene.file).parent_path().string();
  RenderSettings r = parse_render_settings(
      YamlSection(section ? section : YAML::Node(YAML::NodeType::Map), scene.file, "render"), dir.empty() ? "." : dir);
  r.world = scene.world.obstacles;  // drawn from the model's world, the one the vehicle flies in
  const std::vector<PartSettings> arm = arm_parts(scene.arm);  // and its arm, moved by the q_<joint> columns
  r.parts.insert(r.parts.end(), arm.begin(), arm.end());
  return r;
}

std::unique_ptr<FrameOverlay> panels_for(const Scene* scene, const TrajectorySampler& trajectory,
                                         const std::vector<std::string>& args) {
  const std::string spec = flag_value(args, "--panels", "");
  if (!spec.empty()) return make_scope_panels(parse_panels_option(spec, "--panels"), trajectory, "--panels");
  if (scene == nullptr || !scene->root["panels"]) return nullptr;
  return make_scope_panels(YamlSection(scene->root["panels"], scene->file, "panels"), trajectory);
}

void check_panels_fit(const Scene* scene, const RenderSettings& settings, const std::vector<std::string>& args) {
  const std::string spec = flag_value(args, "--panels", "");
  std::string where = "option --panels '" + spec + "'";
  PanelLayout layout;
  if (!spec.empty()) {
    layout = parse_panels_option(spec, "--panels");
  } else if (scene != nullptr && scene->root["panels"]) {
    const YamlSection section(scene->root["panels"], scene->file, "panels");
    layout = read_panel_layout(section);
    where = section.where();
  } else {
    return;  // no panels
  }
  const std::string problem = panel_size_problem(layout, settings.width_px, settings.height_px);
  if (!problem.empty()) throw InputError(where + ": " + problem);
}

std::string hud_title(const RenderSettings& settings, const std::string& scene_file, const std::string& csv) {
  if (!settings.title.empty()) return settings.title;
  return std::filesystem::path(scene_file.empty() ? csv : scene_file).stem().string();
}

}  // namespace rotorlab
