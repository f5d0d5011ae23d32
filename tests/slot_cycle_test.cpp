#include "render/slot_cycle.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

namespace shutter {
namespace {

// A point's slots, turned by its own time, fall one in each of as many equal strata of the
// shutter, and so do the instants of every halving of its gaps: the slots at multiples of
// slots/2^j fill 2^j.
TEST(SlotCycle, APointsSlotsAtEveryHalvingFillAsManyStrataOfTheShutter) {
  const SlotCycle cycle(64);
  for (double first : {0.0, 0.3, 0.999}) {
    EXPECT_EQ(cycle.time(first, 0), first);
    for (int j = 0; j <= 6; ++j) {
      std::set<long> strata;
      const std::uint32_t step = 64u >> j;
      for (std::uint32_t slot = 0; slot < 64; slot += step) {
        const double t = cycle.time(first, slot);
        ASSERT_GE(t, 0.0);
        ASSERT_LT(t, 1.0);
        strata.insert(static_cast<long>(std::floor(t * (1 << j))));
      }
      EXPECT_EQ(strata.size(), std::size_t{1} << j) << "first " << first << ", 2^" << j;
    }
  }
}

TEST(SlotCycle, GapsRunRoundTheCycleAndTheMiddleHalvesThem) {
  const SlotCycle cycle(16);
  EXPECT_EQ(cycle.gap(3, 7), 4u);
  EXPECT_EQ(cycle.gap(12, 2), 6u);  // past the last slot
  EXPECT_EQ(cycle.gap(5, 5), 16u);  // one instant: the whole cycle
  EXPECT_EQ(cycle.middle(12, 6), 15u);
  EXPECT_EQ(cycle.middle(14, 4), 0u);
  EXPECT_EQ(cycle.middle(0, 16), 8u);
}

// A point's filled slots, by a small deterministic generator: slot 0 always, as for the
// refiner's points, and about half the others.
std::uint64_t some_filled(int slots, std::uint64_t& state) {
  std::uint64_t filled = 1;
  for (int s = 1; s < slots; ++s) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    if ((state >> 40) & 1) filled |= std::uint64_t{1} << s;
  }
  return filled;
}

// The gap that starts at filled slot `start`, as its slots, one by one.
std::set<std::uint32_t> gap_slots(const SlotCycle& cycle, std::uint64_t filled,
                                  std::uint32_t start) {
  std::set<std::uint32_t> slots;
  const std::uint32_t length = cycle.gap(start, cycle.next(filled, start));
  for (std::uint32_t k = 0; k < length; ++k) slots.insert((start + k) % cycle.slots());
  return slots;
}

// The mask the refiner decides with, against its definition slot by slot: a gap holds its
// slots up to the next filled one, round the cycle.
TEST(SlotCycle, AGapHoldsItsSlotsUpToTheNextFilledOneRoundTheCycle) {
  std::uint64_t state = 7;
  for (int slots : {2, 4, 16, 32, 64}) {
    const SlotCycle cycle(slots);
    for (int trial = 0; trial < 50; ++trial) {
      const std::uint64_t filled = some_filled(slots, state);
      const std::uint64_t probe = some_filled(slots, state) & some_filled(slots, state);
      std::uint64_t meeting = 0;
      for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(slots); ++s) {
        if (!((filled >> s) & 1)) continue;
        for (std::uint32_t g : gap_slots(cycle, filled, s)) {
          if ((probe >> g) & 1) meeting |= std::uint64_t{1} << s;
        }
      }
      EXPECT_EQ(cycle.starts_meeting(filled, probe), meeting)
          << slots << " slots, trial " << trial;
    }
  }
}

// The parts are of the shutter itself, not of the turned cycle: slots mark exactly the 64ths
// of the shutter their spans touch, wrapping past the end, and a slot meets exactly the parts
// it would mark.
TEST(SlotCycle, SlotsMarkThePartsOfTheShutterTheirSpansTouch) {
  std::uint64_t state = 11;
  for (int slots : {1, 2, 8, 32, 64}) {
    const SlotCycle cycle(slots);
    const double width = 64.0 / slots;  // a slot's span, in parts
    for (double first : {0.0, 0.2, 0.61, 0.97, 1.0 / 16}) {
      std::uint64_t each[64] = {};
      for (int s = 0; s < slots; ++s) {
        const double start = first * 64 + s * width, end = start + width;
        for (long part = static_cast<long>(std::floor(start)); part < std::ceil(end); ++part) {
          each[s] |= std::uint64_t{1} << (part % 64);
        }
        EXPECT_EQ(cycle.parts_of(first, std::uint64_t{1} << s), each[s])
            << slots << " slots, first " << first << ", slot " << s;
      }
      for (int trial = 0; trial < 20; ++trial) {
        const std::uint64_t some = some_filled(slots, state) & some_filled(slots, state);
        const std::uint64_t parts = some_filled(64, state) & some_filled(64, state);
        std::uint64_t marked = 0, meeting = 0;
        for (int s = 0; s < slots; ++s) {
          if ((some >> s) & 1) marked |= each[s];
          if (each[s] & parts) meeting |= std::uint64_t{1} << s;
        }
        EXPECT_EQ(cycle.parts_of(first, some), marked) << slots << " slots, first " << first;
        EXPECT_EQ(cycle.slots_meeting(first, parts), meeting)
            << slots << " slots, first " << first;
      }
    }
  }
}

}  // namespace
}  // namespace shutter
