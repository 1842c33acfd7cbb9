#include "render/settings/render_overrides.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "core/input_error.h"

namespace rotorlab {
namespace {

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

[[noreturn]] void bad(const std::string& flag, const std::string& value, const std::string& allowed) {
  throw InputError("option " + flag + ": '" + value + "' is not allowed; " + allowed);
}

double to_number(const std::string& flag, const std::string& value) {
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(x)) bad(flag, value, "expected a number");
  return x;
}

int to_integer(const std::string& flag, const std::string& value) {
  char* end = nullptr;
  const long x = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || x < -1000000 || x > 1000000) bad(flag, value, "expected an integer");
  return static_cast<int>(x);
}

int frame_side(const std::string& flag, const std::string& value) {
  const int px = to_integer(flag, value);
  if (!is_valid_frame_side(px)) {
    bad(flag, value, "expected an even number of pixels between 2 and " + std::to_string(kMaxFrameSide_px) +
                         " (H.264 yuv420p needs even sizes)");
  }
  return px;
}

double positive(const std::string& flag, const std::string& value) {
  const double x = to_number(flag, value);
  if (!(x > 0.0)) bad(flag, value, "expected a number > 0");
  return x;
}

int pick(const std::string& flag, const std::string& value, const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), value);
  if (it == names.end()) bad(flag, value, "allowed: " + join(names));
  return static_cast<int>(it - names.begin());
}

// "8:10@0.5" -> {8, 10, 0.5}.
SpeedSegment speed_segment(const std::string& flag, const std::string& value) {
  const size_t colon = value.find(':'), at = value.find('@');
  const std::string form = "expected FROM:TO@SPEED, seconds and a speed, e.g. 8:10@0.5";
  if (colon == std::string::npos || at == std::string::npos || at < colon) bad(flag, value, form);
  SpeedSegment g;
  g.from_s = to_number(flag, value.substr(0, colon));
  g.to_s = to_number(flag, value.substr(colon + 1, at - colon - 1));
  g.speed = to_number(flag, value.substr(at + 1));
  const std::string problem = speed_segment_problem(g);
  if (!problem.empty()) bad(flag, value, problem);
  return g;
}

// Adds one --slow segment; the first on the command line replaces the scene's render.slow list.
void add_speed_segment(RenderSettings& r, const std::string& flag, const std::string& value, bool first) {
  if (first) r.speed_segments.clear();
  if (r.speed_segments.size() >= kMaxSpeedSegments) {
    bad(flag, value, "at most " + std::to_string(kMaxSpeedSegments) + " segments");
  }
  r.speed_segments.push_back(speed_segment(flag, value));
  const int other = overlapping_speed_segment(r.speed_segments, r.speed_segments.size() - 1);
  if (other >= 0) {
    bad(flag, value, "it overlaps --slow " + speed_segment_text(r.speed_segments[static_cast<size_t>(other)]) +
                         "; segments may touch but not overlap");
  }
  std::sort(r.speed_segments.begin(), r.speed_segments.end(),
            [](const SpeedSegment& a, const SpeedSegment& b) { return a.from_s < b.from_s; });
}

}  // namespace

bool is_valid_frame_side(int px) { return px >= 2 && px <= kMaxFrameSide_px && px % 2 == 0; }

bool is_valid_msaa(int samples) {
  return samples == 0 || samples == 1 || samples == 2 || samples == 4 || samples == 8;
}

const std::vector<AaMode>& aa_modes() {
  // Measured quality and cost of each: docs/rendering.md "Anti-aliasing" (tests/app/aa_quality_test.cc, bench/).
  static const std::vector<AaMode> modes = {{"none", 1, false, false},  {"fxaa", 1, true, false},
                                            {"msaa2", 2, false, false},  {"msaa4", 4, false, false},
                                            {"msaa8", 8, false, false},  {"msaa4-whole-frame", 4, false, true}};
  return modes;
}

const std::vector<std::string>& aa_mode_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const AaMode& m : aa_modes()) n.push_back(m.name);
    return n;
  }();
  return names;
}

void set_aa_mode(RenderSettings& settings, const std::string& name) {
  for (const AaMode& m : aa_modes()) {
    if (name == m.name) {
      settings.msaa_samples = m.msaa_samples;
      settings.fxaa = m.fxaa;
      settings.msaa_whole_frame = m.whole_frame;
      return;
    }
  }
  throw std::invalid_argument("unknown anti-aliasing mode '" + name + "'");
}

std::string aa_mode_name(const RenderSettings& settings) {
  const int samples = std::max(1, settings.msaa_samples);
  if (samples == 1) return settings.fxaa ? "fxaa" : "none";
  return "msaa" + std::to_string(samples) + (settings.fxaa ? "+fxaa" : "") +
         (settings.msaa_whole_frame ? "-whole-frame" : "");
}

const std::vector<QualityPreset>& quality_presets() {
  static const std::vector<QualityPreset> presets = {
      {"draft", "none", false, "ultrafast", 28},    // a quick look while tuning
      {"lecture", "msaa4", true, "superfast", 22},  // the defaults
      {"final", "msaa4", true, "medium", 18},       // the clip for the lecture: smaller steps, sharper
  };
  return presets;
}

const std::vector<std::string>& quality_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const QualityPreset& q : quality_presets()) n.push_back(q.name);
    return n;
  }();
  return names;
}

const std::vector<std::string>& render_override_valued_flags() {
  static const std::vector<std::string> flags = {"--title", "--width", "--height", "--fps",  "--speed", "--start", "--end",
                                                 "--crf",   "--preset", "--gl",   "--msaa",  "--camera", "--slow",
                                                 "--aa",    "--quality"};
  return flags;
}

const std::vector<std::string>& render_override_switches() {
  static const std::vector<std::string> flags = {"--no-shadows", "--no-hud", "--no-trail"};
  return flags;
}

std::string render_overrides_help() {
  return "  --width N --height N   frame size in pixels, even (default 1280x720)\n"
         "  --fps F                output frames per second (default 30)\n"
         "  --speed F              playback speed: 2 = time-lapse x2, 0.5 = slow motion (default 1)\n"
         "  --slow FROM:TO@SPEED   play trajectory time FROM..TO s at SPEED (0.5 = half real time) in the same\n"
         "                         video, with a \"0.5×\" marker in the HUD; repeatable; replaces the scene's\n"
         "                         render.slow list (default: none)\n"
         "  --title TEXT           the HUD's title (default: the scene's render.title, else its file name)\n"
         "  --start S --end S      time span of the trajectory to render, seconds (default: all of it)\n"
         "  --crf N                H.264 quality 0..51, lower is better (default 22)\n"
         "  --preset P             x264 preset: " + join(x264_presets()) + " (default superfast)\n"
         "  --gl osmesa|egl        OpenGL backend (default osmesa)\n"
         "  --aa MODE              anti-aliasing: " + join(aa_mode_names()) + " (default " +
             aa_mode_name(RenderSettings{}) + ")\n"
         "  --msaa N               the same as --aa msaaN: 0, 1, 2, 4 or 8 samples (0 and 1: none; default: --aa's)\n"
         "  --quality Q            " + join(quality_names()) + ": sets --aa, shadows, --preset and --crf together\n"
         "                         (draft: --aa none, no shadows, ultrafast, CRF 28; lecture, the default:\n"
         "                         msaa4, shadows, superfast, CRF 22; final: msaa4, shadows, medium, CRF 18);\n"
         "                         --aa, --no-shadows, --preset and --crf given as well win\n"
         "  --camera MODE          " + join(camera_mode_names()) + " (default auto)\n"
         "  --no-shadows --no-hud --no-trail   leave out shadows, the HUD box, the flown trail (default: drawn)\n";
}

void apply_render_overrides(RenderSettings& r, const std::vector<std::string>& args) {
  const auto& valued = render_override_valued_flags();
  for (size_t i = 0; i + 1 < args.size(); ++i) {  // first, so that the flags it stands for override it
    if (args[i] != "--quality") continue;
    const QualityPreset& q = quality_presets()[static_cast<size_t>(pick(args[i], args[i + 1], quality_names()))];
    set_aa_mode(r, q.aa);
    r.shadows = q.shadows;
    r.x264_preset = q.x264_preset;
    r.crf = q.crf;
  }
  bool first_slow = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--no-shadows") r.shadows = false;
    if (flag == "--no-hud") r.hud = false;
    if (flag == "--no-trail") r.trail = false;
    if (std::find(valued.begin(), valued.end(), flag) == valued.end()) continue;
    if (i + 1 >= args.size()) throw InputError("option " + flag + " needs a value");
    const std::string& v = args[++i];
    if (flag == "--title") r.title = v;
    if (flag == "--width") r.width_px = frame_side(flag, v);
    if (flag == "--height") r.height_px = frame_side(flag, v);
    if (flag == "--fps") r.fps = positive(flag, v);
    if (flag == "--fps" && r.fps > 1000.0) bad(flag, v, "expected at most 1000 frames per second");
    if (flag == "--speed") r.playback_speed = positive(flag, v);
    if (flag == "--slow") add_speed_segment(r, flag, v, std::exchange(first_slow, false));
    if (flag == "--start") r.start_s = to_number(flag, v);
    if (flag == "--end") r.end_s = to_number(flag, v);
    if (flag == "--crf") r.crf = to_integer(flag, v);
    if (flag == "--crf" && (r.crf < 0 || r.crf > 51)) bad(flag, v, "expected an integer 0..51");
    if (flag == "--preset") r.x264_preset = x264_presets()[static_cast<size_t>(pick(flag, v, x264_presets()))];
    if (flag == "--gl") pick(flag, v, gl_backend_names()), r.backend = gl_backend_named(v);
    if (flag == "--msaa") r.msaa_samples = to_integer(flag, v), r.fxaa = false, r.msaa_whole_frame = false;
    if (flag == "--msaa" && !is_valid_msaa(r.msaa_samples)) bad(flag, v, "allowed: 0, 1, 2, 4, 8");
    if (flag == "--aa") set_aa_mode(r, aa_mode_names()[static_cast<size_t>(pick(flag, v, aa_mode_names()))]);
    if (flag == "--camera") pick(flag, v, camera_mode_names()), r.camera.mode = camera_mode_named(v).mode;
  }
  if (!std::isnan(r.start_s) && !std::isnan(r.end_s) && !(r.end_s > r.start_s)) {
    throw InputError("options --start/--end: the end time (" + std::to_string(r.end_s) +
                     " s) must be after the start time (" + std::to_string(r.start_s) + " s)");
  }
}

}  // namespace rotorlab
