#include "trajectory/trajectory_schema.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/run/arm_channels.h"
#include "sim/run/multirotor_channels.h"
#include "sim/run/simulator.h"

namespace rotorlab {
namespace {

TEST(TrajectorySchema, MultirotorChannelsAreTheCsvContractInOrder) {
  TrajectorySchema s;
  const MultirotorChannels channels(s, 2);
  const std::vector<std::string> contract = {"t",  "x",  "y",  "z",    "vx",    "vy",    "vz",    "qw",     "qx",
                                             "qy", "qz", "roll", "pitch", "yaw", "p",  "q",  "r",  "w1",
                                             "w2", "w1_cmd", "w2_cmd", "x_ref", "y_ref", "z_ref", "yaw_ref",
                                             "thrust", "tau_x", "tau_y", "tau_z"};
  EXPECT_EQ(s.column_names(), contract);
}

TEST(TrajectorySchema, RegisteredChannelsCarryKindAndUnit) {
  TrajectorySchema s;
  const MultirotorChannels channels(s, 4);
  EXPECT_EQ(s.channel("yaw")->kind, ChannelKind::kAngle);
  EXPECT_EQ(s.channel("yaw")->unit, "rad");
  EXPECT_EQ(s.channel("q")->kind, ChannelKind::kRate);  // the pitch rate, not a quaternion part
  EXPECT_EQ(s.channel("qy")->kind, ChannelKind::kQuaternion);
  EXPECT_EQ(s.channel("w3_cmd")->kind, ChannelKind::kRotorSpeed);
  EXPECT_EQ(s.channel("tau_z")->unit, "N m");
  EXPECT_EQ(s.channel("missing"), nullptr);
}

TEST(TrajectorySchema, KnownChannelsOfAnyCsvAgreeWithWhatTheLoggersRegister) {
  // A CSV read back carries only names: the kinds it gets must be the ones the loggers registered.
  TrajectorySchema logged;
  const MultirotorChannels channels(logged, 8);
  for (const Channel& c : logged.channels()) {
    const Channel k = known_channel(c.name);
    EXPECT_EQ(k.kind, c.kind) << c.name;
    EXPECT_EQ(k.unit, c.unit) << c.name;
  }
  EXPECT_EQ(known_channel("theta").kind, ChannelKind::kAngle);
  EXPECT_EQ(known_channel("joint2_q").kind, ChannelKind::kAngle);
  EXPECT_EQ(known_channel("brush_force").kind, ChannelKind::kScalar);
}

TEST(TrajectorySchema, ArmChannelsReadBackWithTheKindsTheyWereLoggedWith) {
  ArmConfig arm;
  arm.links.resize(2);
  arm.links[0].name = "shoulder";
  arm.links[1].name = "elbow_2";
  TrajectorySchema logged;
  const MultirotorChannels contract(logged, 4);
  const ArmChannels channels(logged, arm);
  for (const Channel& c : logged.channels()) {
    const Channel k = known_channel(c.name);
    EXPECT_EQ(k.kind, c.kind) << c.name;
    EXPECT_EQ(k.unit, c.unit) << c.name;
    EXPECT_EQ(k.group, c.group) << c.name;
  }
  EXPECT_EQ(known_channel("tau_x").group, "control");  // the contract's torques stay the vehicle's
}

TEST(TrajectorySchema, AChannelRegisteredTwiceIsALoggerBug) {
  TrajectorySchema s;
  s.add({"x", "m", ChannelKind::kPosition, "state"});
  EXPECT_THROW(s.add({"x", "m", ChannelKind::kPosition, "state"}), std::invalid_argument);
}

TEST(RowWriter, WritesThroughHandlesInAnyOrder) {
  TrajectorySchema s;
  const auto a = s.add({"a", "", ChannelKind::kScalar, ""});
  const auto xyz = s.add3({"x", "y", "z"}, "m", ChannelKind::kPosition, "state");
  RowWriter row(s);
  row.set_vector(xyz, Eigen::Vector3d(1, 2, 3));
  row.set(a, 9);
  EXPECT_EQ(row.row(), (std::vector<double>{9, 1, 2, 3}));
}

TEST(TrajectorySchema, NumberedNamesNeedDigitsAndNothingElse) {
  EXPECT_EQ(known_channel("w12").kind, ChannelKind::kRotorSpeed);
  EXPECT_EQ(known_channel("w3_cmd").kind, ChannelKind::kRotorSpeed);
  EXPECT_EQ(known_channel("w").kind, ChannelKind::kScalar);
  EXPECT_EQ(known_channel("w3x").kind, ChannelKind::kScalar);
  EXPECT_EQ(known_channel("wx_cmd").kind, ChannelKind::kScalar);
  EXPECT_EQ(known_channel("y_ref").group, "reference");
  EXPECT_EQ(known_channel("joint10_qd").kind, ChannelKind::kRate);
  EXPECT_EQ(numbered_column("w12_cmd", "w", "_cmd"), 12);
  EXPECT_EQ(numbered_column("w12_cmd", "w", ""), std::nullopt);
  // A header with a number no int holds is a name like any other, not a crash (std::stoi threw here).
  EXPECT_EQ(numbered_column("w99999999999999999999", "w", ""), std::nullopt);
  EXPECT_EQ(known_channel("w99999999999999999999").kind, ChannelKind::kRotorSpeed);
}

}  // namespace
}  // namespace rotorlab
