// The SAT's shared vocabulary (contact/contact_types.hpp): axis numbering and the result's defaults.
#include "robossis/contact/contact_types.hpp"

#include <gtest/gtest.h>

namespace {
using robossis::Contact;
using robossis::SatAxisKind;

TEST(ContactTypes, AxisNumberingFollowsBoxBox2) {
  EXPECT_EQ(robossis::sat_axis_kind(-1), SatAxisKind::kNone);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(robossis::sat_axis_kind(k), SatAxisKind::kFaceA) << k;
  for (int k = 3; k < 6; ++k) EXPECT_EQ(robossis::sat_axis_kind(k), SatAxisKind::kFaceB) << k;
  for (int k = 6; k < robossis::kSatAxisCount; ++k) EXPECT_EQ(robossis::sat_axis_kind(k), SatAxisKind::kEdge) << k;
  EXPECT_EQ(robossis::kSatAxisCount, 15);
  // Edge a_i x b_j is axis 6 + 3 i + j: a_0 x b_0 first, a_2 x b_2 last.
  EXPECT_EQ(robossis::sat_edge_axis(0, 0), 6);
  EXPECT_EQ(robossis::sat_edge_axis(1, 2), 11);
  EXPECT_EQ(robossis::sat_edge_axis(2, 2), robossis::kSatAxisCount - 1);
}

TEST(ContactTypes, DefaultContactIsAnEmptyValidResult) {
  const Contact c;
  EXPECT_FALSE(c.colliding);
  EXPECT_EQ(c.depth, 0.0);
  EXPECT_EQ(c.separation, 0.0);
  EXPECT_TRUE(c.normal.isZero(0.0));
  EXPECT_TRUE(c.point.isZero(0.0));
  EXPECT_EQ(c.axis, -1);
  EXPECT_EQ(c.axis_kind(), SatAxisKind::kNone);
  EXPECT_EQ(c.status, robossis::ContactStatus::kOk);
}

}  // namespace
