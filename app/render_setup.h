#pragma once
// What `render`, `run` and `compare --view-only` build alike from a scene and the command line: the render
// settings, the scope panels and the HUD title, so the three lay a frame out the same way.
#include <memory>
#include <string>
#include <vector>

#include "render/overlay/frame_overlay.h"
#include "render/overlay/hud_overlay.h"
#include "render/settings/render_settings.h"
#include "sim/spec/scene.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {

// The scene's render: section (defaults when it has none); paths in it are relative to the scene file.
RenderSettings settings_from_scene(const Scene& scene);
// The scope panels beside the 3D view: --panels SPEC wins over the scene's `panels:` section; nullptr for none.
// Their time axis is settings' [start_s, end_s]; a note on stderr says which groups a frame of settings'
// size has no readable room for (plot/scope_panels.h readable_layout).
std::unique_ptr<FrameOverlay> panels_for(const Scene* scene, const TrajectorySampler& trajectory,
                                         const std::vector<std::string>& args, const RenderSettings& settings);
// The run's flight checks (sim/run/flight_checks.h, what `simulate` and `run` warn about on stderr) as HUD rows,
// so the video shows them from the moment they happen: "crashed 10.2 m/s", "below floor -0.12 m". Empty
// without a scene (no floor or waypoints to check against).
std::vector<HudWarning> hud_warnings(const Scene* scene, const TrajectoryTable& trajectory);
// Throws InputError (naming --panels or the scene's panels: line) when the frame is too small for the panels
// and the 3D view beside them (plot/scope_panels.h kMinPanelSide_px): checked before simulating or rendering.
void check_panels_fit(const Scene* scene, const RenderSettings& settings, const std::vector<std::string>& args);
// What the render section asks of the trajectory and of its files, checked when the scene loads (draw_scene.cc
// makes the same checks when it draws, without a line): forces.contact needs a contact section and its c_*
// columns, each part's joint (and the arm payload's attach) column must be among `columns`, and every mesh file (parts,
// world) must hold triangles assimp reads within the input limits. Throws InputError "FILE:LINE: field
// 'render....': ...". `columns`: the trajectory's (simulated_columns for a scene about to be simulated).
void check_drawable(const Scene& scene, const RenderSettings& settings, const std::vector<std::string>& columns);
// Without a scene: a preset airframe matching the CSV's rotor columns (4 -> quad_x, 6 -> hexa_x, 8 -> octo_x),
// Hummingbird-sized (arm 0.17 m, propellers 0.1 m).
Airframe airframe_by_rotor_columns(const TrajectorySampler& trajectory);
// The HUD title: render.title when set, else the scene file's stem, else the trajectory file's stem.
std::string hud_title(const RenderSettings& settings, const std::string& scene_file, const std::string& csv);

}  // namespace rotorlab
