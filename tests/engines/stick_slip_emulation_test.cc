// The static/kinetic emulation's state machine on its own (engines/physics/stick_slip_emulation.h).
#include "engines/physics/stick_slip_emulation.h"

#include <gtest/gtest.h>

namespace slidelab {
namespace {

constexpr double kNormal = 10.0;  // N

TEST(StickSlipEmulation, StartsStickingWithTheStaticCoefficient) {
  StickSlipEmulation emulation(0.4, 0.3);
  EXPECT_TRUE(emulation.sticking());
  EXPECT_DOUBLE_EQ(emulation.coefficient(), 0.4);
}

TEST(StickSlipEmulation, AnUnsaturatedFrictionKeepsSticking) {
  StickSlipEmulation emulation(0.4, 0.3);
  // 3.9 N < mu_s N = 4 N, even with a creeping base.
  EXPECT_FALSE(emulation.Update(0.1, 3.9, kNormal, -1e-9));
  EXPECT_TRUE(emulation.sticking());
}

TEST(StickSlipEmulation, ASaturatedFrictionWithoutMotionAgainstItKeepsSticking) {
  StickSlipEmulation emulation(0.4, 0.3);
  EXPECT_FALSE(emulation.Update(0.1, 4.0, kNormal, 0.0));
  EXPECT_FALSE(emulation.Update(0.2, 4.0, kNormal, 1e-6));  // moving with the friction, not against it
  EXPECT_TRUE(emulation.sticking());
}

TEST(StickSlipEmulation, SaturationAndMotionSwitchToKineticThenZeroCrossingBack) {
  StickSlipEmulation emulation(0.4, 0.3);
  // The table pushes +x on the base at mu_s N while the base moves -x relative to it: slip starts.
  const auto start = emulation.Update(0.1, 4.0, kNormal, -1e-5);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->kind, EventKind::kSlipStart);
  EXPECT_EQ(start->direction, -1);
  EXPECT_DOUBLE_EQ(emulation.coefficient(), 0.3);
  // Still sliding however slowly: no velocity threshold ends the slip.
  EXPECT_FALSE(emulation.Update(0.2, 3.0, kNormal, -1e-12));
  EXPECT_FALSE(emulation.sticking());
  // The sliding velocity crosses zero: back to mu_s.
  const auto end = emulation.Update(0.3, 3.0, kNormal, 2e-6);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->kind, EventKind::kSlipEnd);
  EXPECT_EQ(end->direction, -1);
  EXPECT_DOUBLE_EQ(end->time, 0.3);
  EXPECT_DOUBLE_EQ(emulation.coefficient(), 0.4);
}

}  // namespace
}  // namespace slidelab
