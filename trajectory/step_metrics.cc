#include "trajectory/step_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/stage_hook.h"

namespace rotorlab {
namespace {

// Indices where a step starts: the first sample holding a new reference value.
std::vector<size_t> step_starts(const std::vector<double>& ref, const std::vector<double>& y, bool angle,
                                const StepOptions& o) {
  auto diff = [&](double a, double b) { return angle ? wrap_angle_rad(a - b) : a - b; };
  auto holds = [&](size_t i) {  // reference constant for the next two samples (or to the end)
    for (size_t k = i + 1; k < std::min(ref.size(), i + 3); ++k) {
      if (std::fabs(ref[k] - ref[i]) > 1e-9 * (1.0 + std::fabs(ref[i]))) return false;
    }
    return true;
  };
  std::vector<size_t> starts;
  if (!ref.empty() && std::fabs(diff(ref[0], y[0])) >= o.min_step_size && holds(0)) starts.push_back(0);
  for (size_t i = 1; i < ref.size(); ++i) {
    if (std::fabs(diff(ref[i], ref[i - 1])) >= o.min_step_size && holds(i)) starts.push_back(i);
  }
  return starts;
}

// Every sample at which the reference differs from the one before (by more than rounding): a step, or
// the first sample of a ramp. The reference of one channel moving changes what every other channel does
// (a y step tilts the vehicle and disturbs x), so a step's numbers stop at the next change on any channel.
std::vector<size_t> reference_changes(const std::vector<double>& ref) {
  std::vector<size_t> changes;
  for (size_t i = 1; i < ref.size(); ++i) {
    const bool moved = std::fabs(ref[i] - ref[i - 1]) > 1e-9 * (1.0 + std::fabs(ref[i - 1]));
    if (moved && (changes.empty() || changes.back() != i - 1)) changes.push_back(i);
  }
  return changes;
}

// A reference logged as its state at every sample (an axis no loop commands, e.g. x in the planar height
// mode): no command, so its changes end no other channel's window.
bool follows_its_state(const std::vector<double>& ref, const std::vector<double>& y) {
  for (size_t i = 0; i < ref.size(); ++i) {
    if (std::fabs(ref[i] - y[i]) > 1e-9 * (1.0 + std::fabs(y[i]))) return false;
  }
  return true;
}

// Time at which the sampled signal e first reaches `level` (rising), interpolated; empty if never.
std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& e, size_t begin,
                                     size_t end, double level) {
  for (size_t k = begin; k < end; ++k) {
    if (e[k] < level) continue;
    if (k == begin) return t[k];
    return t[k - 1] + (level - e[k - 1]) / (e[k] - e[k - 1]) * (t[k] - t[k - 1]);
  }
  return std::nullopt;
}

StepMetrics measure(const Channel& channel, const std::vector<double>& t, const std::vector<double>& ref,
                    const std::vector<double>& y_raw, size_t begin, size_t end, bool angle, const StepOptions& o) {
  StepMetrics m;
  m.channel = channel.name;
  m.unit = channel.unit;
  const double r = ref[begin];
  // Angles: the state as seen from the new reference (short way round).
  std::vector<double> y(y_raw);
  if (angle) {
    for (size_t k = begin; k < end; ++k) y[k] = r + wrap_angle_rad(y_raw[k] - r);
  }
  m.t_step_s = t[begin];
  m.t_end_s = t[end - 1];
  m.start_value = y[begin];
  m.reference = r;
  const double amplitude = r - y[begin];
  std::vector<double> e(y.size(), 0.0);  // normalised response: 0 at the step, 1 at the reference
  double peak = 0.0;
  for (size_t k = begin; k < end; ++k) {
    e[k] = (y[k] - y[begin]) / amplitude;
    peak = std::max(peak, e[k]);
  }
  const auto t10 = first_crossing(t, e, begin, end, 0.1), t90 = first_crossing(t, e, begin, end, 0.9);
  if (t10 && t90) m.rise_time_s = *t90 - *t10;
  if (const auto t63 = first_crossing(t, e, begin, end, 1.0 - std::exp(-1.0))) m.time_constant_s = *t63 - t[begin];
  m.overshoot_percent = std::max(0.0, peak - 1.0) * 100.0;
  m.steady_state_error = r - y[end - 1];

  const double band = o.settle_band * std::fabs(amplitude);
  size_t last_out = end;  // last sample outside the band
  for (size_t k = begin; k < end; ++k) {
    if (std::fabs(y[k] - r) > band) last_out = k;
  }
  if (last_out == end) {
    m.settling_time_s = 0.0;
  } else if (last_out + 1 < end) {
    const double a = std::fabs(y[last_out] - r), b = std::fabs(y[last_out + 1] - r);
    m.settling_time_s = t[last_out] + (a - band) / (a - b) * (t[last_out + 1] - t[last_out]) - t[begin];
  }
  return m;
}

// Under the text table: where each row's numbers come from.
constexpr const char* kWindowNote =
    "each step is measured from t_step_s up to until_s: the next reference change on any channel, or the end\n";

// {"key": value, ...} on one line, each key and value encoded by nlohmann (a space after ':' and ',', as
// people read it).
std::string one_line(const nlohmann::ordered_json& object) {
  const auto text = [](const nlohmann::ordered_json& j) {
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  };
  std::string out = "{";
  for (const auto& item : object.items()) {
    out += (out.size() > 1 ? ", " : "") + text(item.key()) + ": " + text(item.value());
  }
  return out + "}";
}

std::string number(const std::optional<double>& v, const char* format) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, *v);
  return buf;
}

// "0.5236" for a length, "0.5236 (30.00 deg)" for an angle in rad (deg_format for the degrees).
std::string with_degrees(double value, const char* format, const char* deg_format, bool angle) {
  const std::string rad = number(value, format);
  if (!angle) return rad;
  return rad + " (" + number(value * kDegPerRad, deg_format) + " deg)";
}

// A name as one CSV cell (RFC 4180: quoted when it has a comma, quote or line break, quotes doubled).
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<std::string> step_channels(const TrajectoryTable& table) {
  std::vector<std::string> channels;
  const std::string suffix = "_ref";
  for (size_t i = 0; i < table.columns().size(); ++i) {
    const std::string& c = table.columns()[i];
    if (c.size() <= suffix.size() || c.compare(c.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    // A reference a controller computes (schema group "control": an outer loop's output) is no command.
    if (table.channel(i).group == kComputedReferenceGroup) continue;
    const std::string state = c.substr(0, c.size() - suffix.size());
    if (table.has(state)) channels.push_back(state);
  }
  return channels;
}

std::vector<StepMetrics> analyze_steps(const TrajectoryTable& table, const StepOptions& options) {
  if (!table.has("t")) throw InputError("trajectory has no column 't' (time), needed for step responses");
  const std::vector<double>& t = table.column("t");
  const std::vector<std::string> channels = step_channels(table);
  std::vector<std::vector<size_t>> starts;
  std::vector<size_t> changes;  // every sample where some reference changes: a window ends at the next one
  for (const std::string& channel : channels) {
    const bool angle = table.channel(*table.index(channel)).kind == ChannelKind::kAngle;
    const std::vector<double>& ref = table.column(channel + "_ref");
    const std::vector<double>& y = table.column(channel);
    starts.push_back(step_starts(ref, y, angle, options));
    if (follows_its_state(ref, y)) continue;  // an axis nothing commands: its moves are the state's
    const std::vector<size_t> moves = reference_changes(ref);
    changes.insert(changes.end(), moves.begin(), moves.end());
  }
  std::sort(changes.begin(), changes.end());
  std::vector<StepMetrics> all;
  for (size_t c = 0; c < channels.size(); ++c) {
    reached_stage("channels");
    throw_if_stopped(options.stop);
    const std::vector<double>& ref = table.column(channels[c] + "_ref");
    const std::vector<double>& y = table.column(channels[c]);
    // The state's channel says whether it is a wrapped angle and what its unit is (the schema the run
    // declared, or the contract's); nothing is inferred from the name.
    const Channel& state = table.channel(*table.index(channels[c]));
    const bool angle = state.kind == ChannelKind::kAngle;
    for (const size_t begin : starts[c]) {
      const auto next = std::upper_bound(changes.begin(), changes.end(), begin);
      const size_t end = next == changes.end() ? t.size() : *next;
      const double jump = angle ? wrap_angle_rad(ref[begin] - y[begin]) : ref[begin] - y[begin];
      if (end - begin < 2 || std::fabs(jump) < options.min_step_size) continue;  // already there
      all.push_back(measure(state, t, ref, y, begin, end, angle, options));
    }
  }
  return all;
}

std::string step_report_text(const std::vector<StepMetrics>& steps, const std::vector<std::string>& channels) {
  std::string out;
  char line[256];
  if (steps.empty()) {
    std::string names;
    for (const auto& c : channels) names += (names.empty() ? "" : ", ") + c;
    return "no steps found (reference channels: " + (names.empty() ? std::string("none") : names) + ")\n";
  }
  // Angle rows carry degrees beside the radians (scenes are usually written in degrees); the value
  // columns widen only when there is one.
  const bool any_angle =
      std::any_of(steps.begin(), steps.end(), [](const StepMetrics& m) { return m.unit == "rad"; });
  const int value_w = any_angle ? 22 : 10, error_w = any_angle ? 27 : 11;
  size_t run_w = 0;
  for (const StepMetrics& m : steps) run_w = std::max(run_w, m.run.size());
  const auto run_cell = [&](const std::string& run) {
    return run_w == 0 ? std::string() : run + std::string(std::max(run_w, size_t{3}) - run.size() + 1, ' ');
  };
  std::snprintf(line, sizeof(line), "%-8s %4s %9s %9s %*s %*s %9s %9s %10s %10s %*s\n", "channel", "unit", "t_step_s",
                "until_s", value_w, "from", value_w, "to", "rise_s", "tau63_s", "overshoot%", "settle2%_s", error_w,
                "ss_error");
  out += run_cell(run_w ? "run" : "") + line;
  for (const StepMetrics& m : steps) {
    auto cell = [](const std::optional<double>& v) { return v ? number(v, "%.4f") : std::string("-"); };
    const bool angle = m.unit == "rad";
    const std::string from = with_degrees(m.start_value, "%.4f", "%.2f", angle);
    const std::string to = with_degrees(m.reference, "%.4f", "%.2f", angle);
    const std::string error = with_degrees(m.steady_state_error, "%.3e", "%.2e", angle);
    std::snprintf(line, sizeof(line), "%-8s %4s %9.3f %9.3f %*s %*s %9s %9s %10.2f %10s %*s\n", m.channel.c_str(),
                  m.unit.c_str(), m.t_step_s, m.t_end_s, value_w, from.c_str(), value_w, to.c_str(), cell(m.rise_time_s).c_str(),
                  cell(m.time_constant_s).c_str(), m.overshoot_percent,
                  m.settling_time_s ? cell(m.settling_time_s).c_str() : "unsettled", error_w, error.c_str());
    out += run_cell(m.run) + line;
  }
  return out + kWindowNote;
}

std::vector<StepFigure> step_figures(const StepMetrics& m) {
  return {{"t_step_s", m.t_step_s},
          {"t_end_s", m.t_end_s},
          {"from", m.start_value},
          {"to", m.reference},
          {"rise_time_s", m.rise_time_s},
          {"time_constant_s", m.time_constant_s},
          {"overshoot_percent", m.overshoot_percent},
          {"settling_time_s", m.settling_time_s},
          {"steady_state_error", m.steady_state_error}};
}

std::string step_report_csv(const std::vector<StepMetrics>& steps) {
  const bool runs = std::any_of(steps.begin(), steps.end(), [](const StepMetrics& m) { return !m.run.empty(); });
  std::string out = std::string(runs ? "run," : "") + "channel,unit";
  for (const StepFigure& f : step_figures(StepMetrics{})) out += std::string(",") + f.name;
  out += "\n";
  const auto cell = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? number(v, "%.9g") : ""; };
  for (const StepMetrics& m : steps) {
    out += (runs ? csv_text(m.run) + "," : std::string()) + csv_text(m.channel) + "," + csv_text(m.unit);
    for (const StepFigure& f : step_figures(m)) out += "," + cell(f.value);
    out += "\n";
  }
  return out;
}

std::string step_report_json(const std::vector<StepMetrics>& steps) {
  // ordered_json keeps the keys in the order the CSV has its columns; nlohmann writes NaN as null and
  // escapes any name.
  auto value = [](const std::optional<double>& v) -> nlohmann::ordered_json {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  std::string out = "[";
  for (size_t i = 0; i < steps.size(); ++i) {
    const StepMetrics& m = steps[i];
    nlohmann::ordered_json j;
    if (!m.run.empty()) j["run"] = m.run;
    j["channel"] = m.channel;
    j["unit"] = m.unit;
    for (const StepFigure& f : step_figures(m)) j[f.name] = value(f.value);
    out += std::string(i ? ",\n " : "\n ") + one_line(j);
  }
  return out + (steps.empty() ? "]\n" : "\n]\n");
}

std::vector<StepMetrics> compare_runs(const std::vector<std::string>& labels,
                                      const std::vector<std::vector<StepMetrics>>& steps_per_run) {
  std::vector<std::string> channel_order;
  struct Keyed {
    size_t channel, run;
    StepMetrics m;
  };
  std::vector<Keyed> all;
  for (size_t r = 0; r < steps_per_run.size(); ++r) {
    for (StepMetrics m : steps_per_run[r]) {
      auto it = std::find(channel_order.begin(), channel_order.end(), m.channel);
      if (it == channel_order.end()) it = channel_order.insert(channel_order.end(), m.channel);
      m.run = labels[r];
      all.push_back({static_cast<size_t>(it - channel_order.begin()), r, std::move(m)});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Keyed& a, const Keyed& b) {
    if (a.channel != b.channel) return a.channel < b.channel;
    if (a.m.t_step_s != b.m.t_step_s) return a.m.t_step_s < b.m.t_step_s;
    return a.run < b.run;
  });
  std::vector<StepMetrics> out;
  for (Keyed& k : all) out.push_back(std::move(k.m));
  return out;
}

std::vector<std::string> write_step_tables(const std::vector<StepMetrics>& steps,
                                           const std::vector<std::string>& channels, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string base = (std::filesystem::path(dir) / "step_response").string();
  std::vector<std::string> written = {base + ".txt", base + ".csv", base + ".json"};
  write_file_atomically(written[0], step_report_text(steps, channels));
  write_file_atomically(written[1], step_report_csv(steps));
  write_file_atomically(written[2], step_report_json(steps));
  return written;
}

}  // namespace rotorlab
