// Step-response metrics against analytic responses built here: first-order 1 - exp(-t/tau) and the
// underdamped second-order step response, sampled at 1 ms, with the expected numbers worked out from
// their formulas (not from the code under test).
#include "trajectory/step_metrics.h"

#include <gtest/gtest.h>

#include "tests/support/output_state.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.h"

#include <nlohmann/json.hpp>

namespace rotorlab {
namespace {

constexpr double kDt = 0.001;

// Table t, <name>, <name>_ref sampled at 1 ms on [0, t_end].
TrajectoryTable make_table(const std::string& name, double t_end, const std::function<double(double)>& ref,
                           const std::function<double(double)>& y) {
  TrajectoryTable table({"t", name, name + "_ref"});
  const int n = static_cast<int>(std::lround(t_end / kDt));
  for (int i = 0; i <= n; ++i) {
    const double t = i * kDt;
    table.append({t, y(t), ref(t)});
  }
  return table;
}

// Unit-step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), zeta < 1.
double second_order(double t, double zeta, double wn) {
  if (t <= 0) return 0.0;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + std::acos(zeta));
}

// Bisection for f(t) = 0 on [a, b] with a sign change.
double root(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    if ((f(a) < 0) == (f(m) < 0)) a = m; else b = m;
  }
  return 0.5 * (a + b);
}

TEST(StepResponse, FirstOrderRecoversTimeConstantRiseAndSettling) {
  const double tau = 0.2, t0 = 1.0, amplitude = 2.0;
  const auto table = make_table(
      "x", 4.0, [&](double t) { return t >= t0 ? amplitude : 0.0; },
      [&](double t) { return t >= t0 ? amplitude * (1 - std::exp(-(t - t0) / tau)) : 0.0; });
  const auto steps = analyze_steps(table);
  ASSERT_EQ(steps.size(), 1u);
  const StepMetrics& m = steps[0];
  EXPECT_EQ(m.channel, "x");
  EXPECT_EQ(m.unit, "m");
  EXPECT_NEAR(m.t_step_s, t0, 1e-9);
  ASSERT_TRUE(m.time_constant_s);
  EXPECT_NEAR(*m.time_constant_s, tau, 0.01 * tau);
  ASSERT_TRUE(m.rise_time_s);
  EXPECT_NEAR(*m.rise_time_s, tau * std::log(9.0), 1e-3);      // 10 % at tau ln(10/9), 90 % at tau ln 10
  ASSERT_TRUE(m.settling_time_s);
  EXPECT_NEAR(*m.settling_time_s, tau * std::log(50.0), 1e-3);  // |e| = 2 % at tau ln 50 = 3.91 tau
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
  EXPECT_NEAR(m.steady_state_error, amplitude * std::exp(-15.0), 1e-6);
}

TEST(StepResponse, SecondOrderUnderdampedOvershootRiseSettling) {
  const double zeta = 0.3, wn = 10.0, t0 = 0.5;
  const auto table = make_table(
      "z", 5.0, [&](double t) { return t >= t0 ? 1.0 : 0.0; }, [&](double t) { return second_order(t - t0, zeta, wn); });
  const auto steps = analyze_steps(table);
  ASSERT_EQ(steps.size(), 1u);
  const StepMetrics& m = steps[0];
  const double overshoot = 100 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));  // 37.2 %
  EXPECT_NEAR(m.overshoot_percent, overshoot, 0.05);

  const double t_peak = M_PI / (wn * std::sqrt(1 - zeta * zeta));
  const double t10 = root([&](double t) { return second_order(t, zeta, wn) - 0.1; }, 0, t_peak);
  const double t90 = root([&](double t) { return second_order(t, zeta, wn) - 0.9; }, 0, t_peak);
  const double t63 = root([&](double t) { return second_order(t, zeta, wn) - (1 - std::exp(-1.0)); }, 0, t_peak);
  ASSERT_TRUE(m.rise_time_s && m.time_constant_s);
  EXPECT_NEAR(*m.rise_time_s, t90 - t10, 1e-4);
  EXPECT_NEAR(*m.time_constant_s, t63, 1e-4);

  // Settling: scan back from the envelope bound exp(-zeta wn t)/sqrt(1-zeta^2) = 2 % for the last exit.
  const double t_env = -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn);
  auto outside = [&](double t) { return std::fabs(second_order(t, zeta, wn) - 1) - 0.02; };
  double t = t_env;
  while (outside(t) < 0) t -= 1e-5;
  const double t_settle = root(outside, t, t + 1e-5);
  ASSERT_TRUE(m.settling_time_s);
  EXPECT_NEAR(*m.settling_time_s, t_settle, 2e-3);
  EXPECT_LT(*m.settling_time_s, 4.0 / (zeta * wn) + 0.2);  // sanity: near the 4/(zeta wn) rule of thumb
}

TEST(StepResponse, MultipleAndNegativeStepsEachMeasuredInTheirWindow) {
  // Reference 0 -> 1 at t = 1, then 1 -> -0.5 at t = 3; the state is first order with tau = 0.3.
  const double tau = 0.3;
  auto ref = [](double t) { return t >= 3.0 ? -0.5 : (t >= 1.0 ? 1.0 : 0.0); };
  auto y = [&](double t) {
    if (t < 1.0) return 0.0;
    const double y3 = 1 - std::exp(-2.0 / tau);
    if (t < 3.0) return 1 - std::exp(-(t - 1.0) / tau);
    return -0.5 + (y3 + 0.5) * std::exp(-(t - 3.0) / tau);
  };
  const auto steps = analyze_steps(make_table("y", 6.0, ref, y));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_NEAR(steps[0].t_step_s, 1.0, 1e-9);
  EXPECT_NEAR(steps[0].t_end_s, 2.999, 1e-9);
  EXPECT_NEAR(steps[1].t_step_s, 3.0, 1e-9);
  EXPECT_NEAR(steps[1].reference, -0.5, 1e-12);
  for (const auto& m : steps) {
    ASSERT_TRUE(m.time_constant_s && m.settling_time_s && m.rise_time_s);
    EXPECT_NEAR(*m.time_constant_s, tau, 0.01 * tau);
    EXPECT_NEAR(*m.settling_time_s, tau * std::log(50.0), 2e-3);
    EXPECT_NEAR(*m.rise_time_s, tau * std::log(9.0), 2e-3);
    EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
  }
}

TEST(StepResponse, ReferenceDifferentFromInitialStateIsAStepAtTheStart) {
  const auto steps = analyze_steps(make_table(
      "z", 3.0, [](double) { return 1.0; }, [](double t) { return 1 - std::exp(-t / 0.5); }));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_DOUBLE_EQ(steps[0].t_step_s, 0.0);
  EXPECT_NEAR(*steps[0].time_constant_s, 0.5, 0.005);
}

TEST(StepResponse, RampsAndMatchingReferencesAreNotSteps) {
  // A linear reference followed exactly, and a constant reference the state already holds.
  EXPECT_TRUE(analyze_steps(make_table("x", 2.0, [](double t) { return 0.5 * t; }, [](double t) { return 0.5 * t; }))
                  .empty());
  EXPECT_TRUE(analyze_steps(make_table("x", 2.0, [](double) { return 1.0; }, [](double) { return 1.0; })).empty());
}

TEST(StepResponse, YawStepAcrossPiIsMeasuredTheShortWay) {
  // yaw_ref 3.0 -> -3.0 rad: the short way is +(2 pi - 6) = +0.283 rad through +-pi.
  const double tau = 0.25, t0 = 0.5, from = 3.0, step = 2 * M_PI - 6.0;
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };
  const auto steps = analyze_steps(make_table(
      "yaw", 3.0, [&](double t) { return t >= t0 ? -3.0 : from; },
      [&](double t) { return wrap(t >= t0 ? from + step * (1 - std::exp(-(t - t0) / tau)) : from); }));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].unit, "rad");
  EXPECT_NEAR(*steps[0].time_constant_s, tau, 0.01 * tau);
  EXPECT_DOUBLE_EQ(steps[0].overshoot_percent, 0.0);
  EXPECT_NEAR(steps[0].steady_state_error, 0.0, 1e-3);
}

TEST(StepResponse, SlowResponseIsReportedUnsettled) {
  const auto steps = analyze_steps(make_table(
      "x", 1.0, [](double t) { return t >= 0.1 ? 1.0 : 0.0; },
      [](double t) { return t >= 0.1 ? 1 - std::exp(-(t - 0.1) / 2.0) : 0.0; }));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_FALSE(steps[0].settling_time_s);
  EXPECT_FALSE(steps[0].time_constant_s);  // never reached 63 % within the window
  EXPECT_NEAR(steps[0].steady_state_error, std::exp(-0.9 / 2.0), 1e-9);
}

TEST(StepResponse, ChannelsNeedBothReferenceAndState) {
  TrajectoryTable table({"t", "x", "x_ref", "y_ref", "theta", "theta_ref"});
  EXPECT_EQ(step_channels(table), (std::vector<std::string>{"x", "theta"}));
}

TEST(StepResponse, ReportsInTextCsvJsonWithMissingValuesMarked) {
  const auto table = make_table(
      "x", 1.0, [](double t) { return t >= 0.1 ? 1.0 : 0.0; },
      [](double t) { return t >= 0.1 ? 1 - std::exp(-(t - 0.1) / 2.0) : 0.0; });
  const auto steps = analyze_steps(table);
  const std::string csv = step_report_csv(steps);
  EXPECT_EQ(csv.rfind("channel,unit,t_step_s,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_NE(step_report_json(steps).find("\"settling_time_s\": null"), std::string::npos);
  EXPECT_NE(step_report_text(steps, {"x"}).find("unsettled"), std::string::npos);
  EXPECT_NE(step_report_text({}, {"x"}).find("no steps found"), std::string::npos);

  const auto dir = std::filesystem::path(ROTORLAB_BINARY_DIR) / "test_out" / "step_report";
  std::filesystem::remove_all(dir);
  write_step_tables(steps, step_channels(table), dir.string());
  for (const char* ext : {".txt", ".csv", ".json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("step_response") + ext))) << ext;
    EXPECT_TRUE(testing::temporaries_in(dir.string()).empty()) << ext;
  }
}

// The CSV's columns, the JSON's keys and the Python dict come from one list of a step's figures: the same
// names in the same order, and a first-order step's analytic values (from 0 to A, tau, rise tau ln 9, no
// overshoot) in each.
TEST(StepResponse, TheCsvAndTheJsonWriteTheFiguresListUnderItsNames) {
  const double tau = 0.2, amplitude = 2.0;
  const auto steps = analyze_steps(make_table(
      "x", 4.0, [&](double t) { return t >= 1.0 ? amplitude : 0.0; },
      [&](double t) { return t >= 1.0 ? amplitude * (1 - std::exp(-(t - 1.0) / tau)) : 0.0; }));
  ASSERT_EQ(steps.size(), 1u);
  const std::vector<StepFigure> figures = step_figures(steps[0]);
  const std::map<std::string, double> expected = {{"from", 0.0}, {"to", amplitude}, {"time_constant_s", tau},
                                                  {"rise_time_s", tau * std::log(9.0)}, {"overshoot_percent", 0.0}};
  std::istringstream csv(step_report_csv(steps));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const nlohmann::ordered_json json = nlohmann::ordered_json::parse(step_report_json(steps)).at(0);
  std::string names = "channel,unit";
  for (const StepFigure& f : figures) names += std::string(",") + f.name;
  EXPECT_EQ(header, names);
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  ASSERT_EQ(keys.size(), figures.size() + 2);
  std::istringstream cells(row);
  std::string cell;
  std::getline(cells, cell, ',');
  std::getline(cells, cell, ',');
  for (size_t i = 0; i < figures.size(); ++i) {
    EXPECT_EQ(keys[i + 2], figures[i].name);
    ASSERT_TRUE(figures[i].value) << figures[i].name;
    std::getline(cells, cell, ',');
    EXPECT_NEAR(std::stod(cell), *figures[i].value, 1e-8 * (1.0 + std::fabs(*figures[i].value))) << figures[i].name;
    EXPECT_EQ(json.at(figures[i].name).get<double>(), *figures[i].value) << figures[i].name;
    if (expected.count(figures[i].name)) {
      EXPECT_NEAR(*figures[i].value, expected.at(figures[i].name), 0.01 * tau) << figures[i].name;
    }
  }
}

TEST(StepResponse, TableWithoutTimeIsAnInputError) {
  TrajectoryTable table({"x", "x_ref"});
  EXPECT_THROW(analyze_steps(table), InputError);
}

TEST(StepResponse, TextReportGivesAnglesInDegreesBesideRadians) {
  // A yaw step 0 -> pi/6 rad (30 deg) with a first-order response, and an x step 0 -> 1 m.
  const double tau = 0.2, t0 = 0.5;
  auto first_order = [&](double target) {
    return [=](double t) { return t >= t0 ? target * (1 - std::exp(-(t - t0) / tau)) : 0.0; };
  };
  auto reference = [&](double target) { return [=](double t) { return t >= t0 ? target : 0.0; }; };
  const auto yaw = analyze_steps(make_table("yaw", 3.0, reference(M_PI / 6), first_order(M_PI / 6)));
  const auto x = analyze_steps(make_table("x", 3.0, reference(1.0), first_order(1.0)));
  ASSERT_EQ(yaw.size(), 1u);
  ASSERT_EQ(x.size(), 1u);
  const std::string angle_text = step_report_text(yaw, {"yaw"});
  EXPECT_NE(angle_text.find("0.5236 (30.00 deg)"), std::string::npos) << angle_text;  // pi/6 = 0.52360 rad
  EXPECT_NE(angle_text.find("0.0000 (0.00 deg)"), std::string::npos) << angle_text;
  // The error after 12.5 time constants: 30 deg * exp(-12.5) = 1.117e-4 deg, 1.951e-6 rad.
  EXPECT_NE(angle_text.find("1.951e-06 (1.12e-04 deg)"), std::string::npos) << angle_text;
  // Lengths stay as they were: no degrees, the narrow columns.
  const std::string length_text = step_report_text(x, {"x"});
  EXPECT_EQ(length_text.find("deg"), std::string::npos) << length_text;
  EXPECT_NE(length_text.find("    1.0000 "), std::string::npos) << length_text;
  // The machine formats keep radians only (their columns are a contract).
  EXPECT_EQ(step_report_csv(yaw).find("deg"), std::string::npos);
  EXPECT_EQ(step_report_json(yaw).find("deg"), std::string::npos);
}


// Hand-made samples every 0.1 s: x steps 0 -> 1 at t = 1 s and y 0 -> 0.5 at t = 6 s. x rises linearly
// to 1 at t = 2 s, peaks at 1.004 from 2.1 to 2.9 s, then holds 1; the y step tilts the vehicle and knocks x
// to 1.148 at t = 6.7 s. Worked out by hand: x's own window is [1, 5.9] s, its peak 1.004 (0.4 %
// overshoot), its last sample outside the 2 % band t = 1.9 s (x = 0.9), back inside at 2.0 s (x = 1.0), so
// settling at 1.9 + (0.1 - 0.02) / (0.1 - 0) * 0.1 = 1.98 s, 0.98 s after the step; error 0 at 5.9 s.
// Measured over the whole run instead, the peak would be the disturbance's 1.148: 14.8 %.
TrajectoryTable two_axis_table() {
  TrajectoryTable table({"t", "x", "x_ref", "y", "y_ref"});
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    double x = 0.0;
    if (i >= 10) x = std::min(0.1 * (i - 10), 1.0);
    if (i >= 21 && i <= 29) x = 1.004;
    if (i == 66 || i == 68) x = 1.1;
    if (i == 67) x = 1.148;
    const double y = i >= 60 ? std::min(0.1 * (i - 60), 0.5) : 0.0;
    table.append({t, x, i >= 10 ? 1.0 : 0.0, y, i >= 60 ? 0.5 : 0.0});
  }
  return table;
}

TEST(StepResponse, AStepEndsAtTheNextReferenceChangeOnAnyChannel) {
  const auto steps = analyze_steps(two_axis_table());
  ASSERT_EQ(steps.size(), 2u);
  const StepMetrics& x = steps[0];
  EXPECT_EQ(x.channel, "x");
  EXPECT_NEAR(x.t_step_s, 1.0, 1e-12);
  EXPECT_NEAR(x.t_end_s, 5.9, 1e-12);
  EXPECT_NEAR(x.overshoot_percent, 0.4, 1e-9);
  ASSERT_TRUE(x.settling_time_s);
  EXPECT_NEAR(*x.settling_time_s, 0.98, 1e-9);
  EXPECT_NEAR(x.steady_state_error, 0.0, 1e-12);
  // y's window runs to the end: linear to 0.5 at 6.5 s, no overshoot; band 0.01 left at 6.4 s (y = 0.4),
  // back in at 6.5 s: 6.4 + (0.1 - 0.01) / 0.1 * 0.1 = 6.49 s, 0.49 s after its step.
  const StepMetrics& y = steps[1];
  EXPECT_EQ(y.channel, "y");
  EXPECT_NEAR(y.t_end_s, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(y.overshoot_percent, 0.0);
  EXPECT_NEAR(*y.settling_time_s, 0.49, 1e-9);
}

TEST(StepResponse, ARampOnAnotherChannelAlsoEndsTheWindow) {
  // z's reference starts a ramp at t = 3 s: x's step at 1 s is measured up to the sample before it.
  TrajectoryTable table({"t", "x", "x_ref", "z", "z_ref"});
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.1 * i, z_ref = t > 3.0 ? 0.2 * (t - 3.0) : 0.0;
    table.append({t, i >= 11 ? 1.0 : 0.0, i >= 10 ? 1.0 : 0.0, 0.9 * z_ref, z_ref});  // z lags its ramp
  }
  const auto steps = analyze_steps(table);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_NEAR(steps[0].t_end_s, 3.0, 1e-12);  // the ramp's first moved sample is t = 3.1 s
}

TEST(StepResponse, TextReportSaysWhereEachWindowEnds) {
  const std::string text = step_report_text(analyze_steps(two_axis_table()), {"x", "y"});
  EXPECT_NE(text.find("until_s"), std::string::npos) << text;
  EXPECT_NE(text.find("next reference change on any channel"), std::string::npos) << text;
  EXPECT_NE(text.find("    5.900 "), std::string::npos) << text;
  EXPECT_NE(text.find("      0.40 "), std::string::npos) << text;
}

TEST(StepResponse, CsvAndJsonStayValidWhateverTheNamesAndNumbers) {
  StepMetrics m;
  m.run = "a \"quoted\", run\nname";
  m.channel = "x,1";
  m.unit = "m";
  m.overshoot_percent = std::nan("");
  m.steady_state_error = std::numeric_limits<double>::infinity();
  m.rise_time_s = 0.25;
  const std::vector<StepMetrics> steps = {m};
  const nlohmann::json j = nlohmann::json::parse(step_report_json(steps));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["run"], m.run);
  EXPECT_EQ(j[0]["channel"], "x,1");
  EXPECT_TRUE(j[0]["overshoot_percent"].is_null());
  EXPECT_TRUE(j[0]["steady_state_error"].is_null());
  EXPECT_DOUBLE_EQ(j[0]["rise_time_s"].get<double>(), 0.25);
  // RFC 4180: the run and channel quoted (quotes doubled), non-finite numbers left empty; 12 fields.
  const std::string csv = step_report_csv(steps);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("\"a \"\"quoted\"\", run\nname\",\"x,1\",m,", 0), 0u) << row;
  EXPECT_NE(row.find(",0.25,"), std::string::npos) << row;
  EXPECT_EQ(row.find("nan"), std::string::npos) << row;
  EXPECT_EQ(row.find("inf"), std::string::npos) << row;
}


TEST(StepResponse, AReferenceThatIsItsStateEndsNoWindow) {
  // x steps at 1 s; z is commanded by nothing, its reference logged as the state, which sways from 2 s on.
  TrajectoryTable table({"t", "x", "x_ref", "z", "z_ref"});
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.1 * i, z = t > 2.0 ? 1.0 + 0.01 * std::sin(t) : 1.0;
    table.append({t, i >= 11 ? 1.0 : 0.0, i >= 10 ? 1.0 : 0.0, z, z});
  }
  const auto steps = analyze_steps(table);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].channel, "x");
  EXPECT_NEAR(steps[0].t_end_s, 6.0, 1e-12);  // to the end of the run
}

}  // namespace
}  // namespace rotorlab
