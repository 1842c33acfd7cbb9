// The smallest span of an axis comes from the quantity's display unit; other units keep the caller's.
#include "plot/axis_min_span.h"

#include <gtest/gtest.h>

namespace rotorlab {
namespace {

TEST(AxisMinSpan, EachUnitHasASpanAStudentReadsAsMotion) {
  EXPECT_DOUBLE_EQ(min_axis_span("deg", 1e-3), 10.0);
  EXPECT_DOUBLE_EQ(min_axis_span("deg/s", 1e-3), 20.0);
  EXPECT_DOUBLE_EQ(min_axis_span("m", 1e-3), 0.1);
  EXPECT_DOUBLE_EQ(min_axis_span("m/s", 1e-3), 0.2);
  EXPECT_DOUBLE_EQ(min_axis_span("rad/s", 1e-3), 50.0);
  // A fifth of the default airframe's weight, 0.5 kg * 9.81 m/s^2 = 4.905 N.
  EXPECT_NEAR(min_axis_span("N", 1e-3), 0.2 * 0.5 * 9.81, 0.02);
  EXPECT_DOUBLE_EQ(min_axis_span("N\u00b7m", 1e-3), 0.01);
}

TEST(AxisMinSpan, OtherUnitsKeepTheFallback) {
  EXPECT_DOUBLE_EQ(min_axis_span("", 1e-3), 1e-3);      // a thrust ratio
  EXPECT_DOUBLE_EQ(min_axis_span("V", 0.5), 0.5);       // a student's own channel
  EXPECT_DOUBLE_EQ(min_axis_span("N m", 1e-3), 1e-3);  // the CSV's spelling is not a display unit
}

}  // namespace
}  // namespace rotorlab
