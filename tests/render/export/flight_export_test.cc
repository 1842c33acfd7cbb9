// export_flight on a flight known in closed form: a circle of radius 2 m at 0.5 rad/s climbing 0.1 m/s,
// yawing with the circle, rotors at a constant 400 rad/s, an arm joint q_a = 0.3 sin t. The GLB is read
// back with nlohmann/json (not through the writer) and its channels are compared with those formulas.
#include "render/export/flight_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/angles.h"
#include "render/mesh/mesh.h"
#include "sim/model/airframe.h"

namespace rotorlab {
namespace {

using nlohmann::json;

constexpr double kRotorSpeed_rad_s = 400.0;
constexpr double kFps = 10.0;

TrajectoryTable circle_flight() {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "w1", "w2", "w3", "w4", "q_a"});
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.01 * i, yaw = 0.5 * t;
    table.append({t, 2 * std::cos(yaw), 2 * std::sin(yaw), 1.5 + 0.1 * t, std::cos(yaw / 2), 0, 0, std::sin(yaw / 2),
                  kRotorSpeed_rad_s, kRotorSpeed_rad_s, kRotorSpeed_rad_s, kRotorSpeed_rad_s, 0.3 * std::sin(t)});
  }
  return table;
}

// The GLB's JSON chunk and its binary chunk (glTF 2.0, "GLB File Format Specification").
struct Glb {
  json doc;
  std::string bin;
  explicit Glb(const std::string& bytes) {
    uint32_t magic = 0, json_length = 0, bin_length = 0;
    std::memcpy(&magic, bytes.data(), 4);
    EXPECT_EQ(magic, 0x46546C67u);  // "glTF"
    std::memcpy(&json_length, bytes.data() + 12, 4);
    doc = json::parse(bytes.substr(20, json_length));
    std::memcpy(&bin_length, bytes.data() + 20 + json_length, 4);
    bin = bytes.substr(28 + json_length, bin_length);
  }
  int node(const std::string& name) const {
    for (size_t i = 0; i < doc["nodes"].size(); ++i) {
      if (doc["nodes"][i].value("name", "") == name) return int(i);
    }
    return -1;
  }
  std::vector<float> floats(int accessor) const {
    const json& a = doc["accessors"][size_t(accessor)];
    const json& v = doc["bufferViews"][a["bufferView"].get<size_t>()];
    const std::map<std::string, size_t> width = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
    std::vector<float> out(a["count"].get<size_t>() * width.at(a["type"]));
    std::memcpy(out.data(), bin.data() + v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)), out.size() * 4);
    return out;
  }
  // The sampler's output values of the channel moving `node`'s `path`, and its input times.
  std::vector<float> channel(int node, const std::string& path, std::vector<float>* times = nullptr) const {
    const json& animation = doc["animations"][0];
    for (const json& c : animation["channels"]) {
      if (c["target"]["node"] == node && c["target"]["path"] == path) {
        const json& s = animation["samplers"][c["sampler"].get<size_t>()];
        EXPECT_EQ(s.value("interpolation", "LINEAR"), "LINEAR");
        if (times) *times = floats(s["input"]);
        return floats(s["output"]);
      }
    }
    ADD_FAILURE() << "no " << path << " channel on node " << node;
    return {};
  }
};

FlightExport export_circle(RenderSettings settings = {}) {
  const TrajectorySampler trajectory(circle_flight(), "circle");
  Airframe airframe;
  airframe.rotors = preset_rotors("quad_x", 0.17, RotorDefaults{});
  settings.fps = kFps;
  PartSettings arm;
  arm.name = "link_a";
  arm.mesh_file = part_mesh_path("box.obj");
  arm.position_m = Eigen::Vector3d(0, 0, -0.1);
  arm.joint_column = "q_a";
  arm.joint_axis = Eigen::Vector3d::UnitY();
  settings.parts.push_back(arm);
  return export_flight(settings, airframe, trajectory, "Circle", true);
}

TEST(SpinScale, SlowsTheFastestRotorToAnEighthTurnPerKey) {
  // 600 rad/s over 1/30 s is 20 rad per key: shown at (pi/4) / 20 = 0.0392699 of its speed.
  EXPECT_NEAR(spin_scale(600.0, 1.0 / 30.0), 0.0392699, 1e-6);
  EXPECT_DOUBLE_EQ(spin_scale(5.0, 1.0 / 30.0), 1.0);  // 0.17 rad per key: shown as flown
}

// The replay holds the whole trail, up to where the flight ends: the video leaves the stretch near the
// airframe out (it would run into the body), the replay, turned around freely, does not.
TEST(FlightExport, TheTrailReachesTheEndOfTheFlight) {
  const Glb glb(export_circle().bytes);
  int trail = -1;
  for (size_t i = 0; i < glb.doc["nodes"].size(); ++i) {
    if (glb.doc["nodes"][i].value("name", "").rfind("trail", 0) == 0) {
      EXPECT_LT(trail, 0) << "one trail node";
      trail = int(i);
    }
  }
  ASSERT_GE(trail, 0);
  const json& primitive = glb.doc["meshes"][glb.doc["nodes"][size_t(trail)]["mesh"].get<size_t>()]["primitives"][0];
  const std::vector<float> p = glb.floats(primitive["attributes"]["POSITION"]);
  const json& a = glb.doc["accessors"][primitive["indices"].get<size_t>()];
  ASSERT_EQ(a["componentType"], 5123);  // unsigned short
  const json& v = glb.doc["bufferViews"][a["bufferView"].get<size_t>()];
  std::vector<uint16_t> indices(a["count"].get<size_t>());
  std::memcpy(indices.data(), glb.bin.data() + v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0)), indices.size() * 2);
  // The last logged point, t = 4 s: (2 cos 2, 2 sin 2, 1.9) m, in the mesh's own z-up frame.
  const Eigen::Vector3f end(float(2 * std::cos(2.0)), float(2 * std::sin(2.0)), 1.9f);
  float nearest = 1e9f;
  for (uint16_t i : indices) nearest = std::min(nearest, (Eigen::Vector3f(p[3 * i], p[3 * i + 1], p[3 * i + 2]) - end).norm());
  EXPECT_LT(nearest, 0.05f);
}

TEST(FlightExport, BodyFollowsTheCircleAtEveryKey) {
  const FlightExport out = export_circle();
  EXPECT_EQ(out.keys, 41u);  // 0 .. 4 s at 10 keys per second
  const Glb glb(out.bytes);
  const int body = glb.node("body");
  ASSERT_GE(body, 0);
  std::vector<float> times;
  const std::vector<float> p = glb.channel(body, "translation", &times);
  const std::vector<float> q = glb.channel(body, "rotation");
  ASSERT_EQ(times.size(), 41u);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = 0.1 * double(k), yaw = 0.5 * t;
    EXPECT_NEAR(times[k], t, 1e-6);
    EXPECT_NEAR(p[3 * k], 2 * std::cos(yaw), 1e-5) << "key " << k;
    EXPECT_NEAR(p[3 * k + 1], 2 * std::sin(yaw), 1e-5) << "key " << k;
    EXPECT_NEAR(p[3 * k + 2], 1.5 + 0.1 * t, 1e-5) << "key " << k;
    // glTF's x, y, z, w: a turn about z by the yaw (the sign may flip as a whole: the same rotation).
    const double sign = q[4 * k + 3] < 0 ? -1.0 : 1.0;
    EXPECT_NEAR(sign * q[4 * k + 2], std::sin(yaw / 2), 1e-5);
    EXPECT_NEAR(sign * q[4 * k + 3], std::cos(yaw / 2), 1e-5);
  }
}

TEST(FlightExport, WorldRootTurnsZUpIntoYUp) {
  const Glb glb(export_circle().bytes);
  const int world = glb.node("rotorlab_world");
  ASSERT_GE(world, 0);
  const json& r = glb.doc["nodes"][size_t(world)]["rotation"];  // -90 degrees about x: (x, y, z) -> (x, z, -y)
  EXPECT_NEAR(r[0].get<double>(), -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r[1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(r[2].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(r[3].get<double>(), std::sqrt(0.5), 1e-9);
  EXPECT_EQ(glb.doc["scenes"][0]["nodes"], json::array({world}));
}

TEST(FlightExport, RotorsTurnAnEighthTurnPerKeyInTheirSpinDirection) {
  const FlightExport out = export_circle();
  // 400 rad/s over 0.1 s per key is 40 rad: shown at (pi/4) / 40 of its speed, so pi/4 more each key.
  EXPECT_NEAR(out.spin_scale, (kPi / 4) / 40.0, 1e-9);
  const Glb glb(out.bytes);
  for (int rotor = 1; rotor <= 4; ++rotor) {
    const int spin = glb.node("rotor_" + std::to_string(rotor) + "_spin");
    ASSERT_GE(spin, 0);
    const std::vector<float> q = glb.channel(spin, "rotation");
    const double direction = rotor % 2 == 1 ? 1.0 : -1.0;  // odd rotors CCW (about +z), even CW
    for (size_t k = 0; k + 1 < q.size() / 4; ++k) {
      // The turn from key k to k + 1, about the hub's z: pi/4 in the rotor's direction.
      const Eigen::Quaterniond a(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]);
      const Eigen::Quaterniond b(q[4 * k + 7], q[4 * k + 4], q[4 * k + 5], q[4 * k + 6]);
      const Eigen::AngleAxisd step(a.conjugate() * b);
      EXPECT_NEAR(step.angle(), kPi / 4, 1e-4) << "rotor " << rotor << " key " << k;
      EXPECT_NEAR(step.axis().z() * direction, 1.0, 1e-4) << "rotor " << rotor << " key " << k;
      EXPECT_GT(a.dot(b), 0.0) << "slerp must take the short way";
    }
  }
}

TEST(FlightExport, JointNodeTurnsByTheLoggedAngle) {
  const Glb glb(export_circle().bytes);
  const int link = glb.node("link_a");
  ASSERT_GE(link, 0);
  EXPECT_EQ(glb.doc["nodes"][size_t(link)]["translation"], json::array({0.0, 0.0, -0.1}));
  const std::vector<float> q = glb.channel(link, "rotation");
  for (size_t k = 0; k < q.size() / 4; ++k) {
    const double angle = 0.3 * std::sin(0.1 * double(k));  // about y: (0, sin(a/2), 0, cos(a/2))
    EXPECT_NEAR(q[4 * k + 1], std::sin(angle / 2), 1e-5) << "key " << k;
    EXPECT_NEAR(q[4 * k + 3], std::cos(angle / 2), 1e-5) << "key " << k;
  }
}

TEST(FlightExport, ThrustArrowsAreAsLongAsTheThrustAtTheHub) {
  const TrajectorySampler trajectory(circle_flight(), "circle");
  RotorDefaults defaults;
  defaults.thrust_factor_N_s2 = 8e-6;  // 8e-6 * 400^2 = 1.28 N: at 0.05 m/N an arrow of 0.064 m
  Airframe airframe;
  airframe.rotors = preset_rotors("quad_x", 0.17, defaults);
  RenderSettings settings;
  settings.fps = kFps;
  settings.forces.rotors = true;
  settings.forces.scale_m_per_N = 0.05;
  const Glb glb(export_flight(settings, airframe, trajectory, "Circle", true).bytes);
  const int arrow = glb.node("thrust_1");
  ASSERT_GE(arrow, 0);
  const std::vector<float> scale = glb.channel(arrow, "scale"), p = glb.channel(arrow, "translation");
  const Eigen::Vector3d hub = airframe.rotors[0].position_m;
  for (size_t k = 0; k < scale.size() / 3; ++k) {
    const double t = 0.1 * double(k), yaw = 0.5 * t;
    EXPECT_NEAR(scale[3 * k + 2], 0.064, 1e-6) << "key " << k;
    // The hub in the world: the body's position plus the hub turned by the yaw.
    EXPECT_NEAR(p[3 * k], 2 * std::cos(yaw) + std::cos(yaw) * hub.x() - std::sin(yaw) * hub.y(), 1e-5) << "key " << k;
    EXPECT_NEAR(p[3 * k + 2], 1.5 + 0.1 * t + hub.z(), 1e-5) << "key " << k;
  }
}

TEST(FlightExport, SpanAndSpeedSetTheKeysAndTheClock) {
  RenderSettings settings;
  settings.start_s = 1.0;
  settings.end_s = 3.0;
  settings.playback_speed = 0.5;  // two seconds of flight play in four
  const FlightExport out = export_circle(settings);
  EXPECT_DOUBLE_EQ(out.start_s, 1.0);
  EXPECT_NEAR(out.duration_s, 4.0, 1e-6);
  EXPECT_EQ(out.keys, 41u);  // a key every 0.05 s of flight
  const Glb glb(out.bytes);
  std::vector<float> times;
  const std::vector<float> p = glb.channel(glb.node("body"), "translation", &times);
  EXPECT_NEAR(times.back(), 4.0, 1e-6);
  EXPECT_NEAR(p[0], 2 * std::cos(0.5), 1e-5);  // the first key is t = 1 s
  EXPECT_NEAR(p[3 * 40 + 2], 1.5 + 0.1 * 3.0, 1e-5);
}

}  // namespace
}  // namespace rotorlab
