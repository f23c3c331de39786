// SAT over arrays of pairs (contact/sat_batch.hpp): the same results as the per-pair calls.
#include "robossis/contact/sat_batch.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "robossis/contact/sat.hpp"
#include "support/box_families.hpp"

namespace {
using robossis::Contact;
using robossis::Obb;
using robossis::test::Family;

TEST(SatBatch, EqualsPerPairResults) {
  const auto pairs = robossis::test::make_pairs(Family::kMixed, 2000, 19);
  std::vector<Obb> a, b;
  for (const auto& p : pairs) {
    a.push_back(p.a);
    b.push_back(p.b);
  }
  std::vector<Contact> out(pairs.size());
  std::unique_ptr<bool[]> flags(new bool[pairs.size()]);
  robossis::sat_contact_batch(a.data(), b.data(), a.size(), out.data());
  robossis::sat_overlap_batch(a.data(), b.data(), a.size(), flags.get());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Contact c = robossis::sat_contact(a[k], b[k]);
    EXPECT_EQ(out[k].colliding, c.colliding);
    EXPECT_EQ(out[k].depth, c.depth);
    EXPECT_EQ(out[k].normal, c.normal);
    EXPECT_EQ(out[k].axis, c.axis);
    EXPECT_EQ(flags[k], c.colliding);
  }
}

}  // namespace
