#pragma once

#include <bit>
#include <cstdint>

#include "core/dcheck.h"

namespace shutter {

// The shutter as the corner refiner's lattice points see it: a cycle of `slots` equal slots (a
// power of two), turned for each point by its own time, so that slot s of a point whose slot 0
// looks at τ looks at τ + s/slots, wrapped into [0, 1). A point's instants fill some of its
// slots; two that follow each other round the cycle bound a gap, the last and the first
// included, so that the turned grid's instants weigh alike (docs/adaptive.md, In space-time).
class SlotCycle {
 public:
  explicit SlotCycle(int slots)
      : slots_(static_cast<std::uint32_t>(slots)),
        slot_length_(1.0 / slots) {
    SHUTTER_DCHECK(slots >= 1 && std::has_single_bit(static_cast<std::uint32_t>(slots)));
  }

  int slots() const { return static_cast<int>(slots_); }

  double time(double first, std::uint32_t slot) const {
    const double t = first + static_cast<double>(slot) * slot_length_;
    return t < 1 ? t : t - 1;
  }
  // Slots from `from` on to `to`, round the cycle: a whole cycle for a point with one instant.
  std::uint32_t gap(std::uint32_t from, std::uint32_t to) const {
    const std::uint32_t g = (to - from) & (slots_ - 1);
    return g == 0 ? slots_ : g;
  }
  std::uint32_t middle(std::uint32_t from, std::uint32_t gap) const {
    return (from + gap / 2) & (slots_ - 1);
  }

  // A point's instants as the set of slots they fill, one bit a slot: the filled slot after
  // `slot` round the cycle, and the one before it.
  std::uint32_t next(std::uint64_t filled, std::uint32_t slot) const {
    const std::uint64_t above = filled & ~((std::uint64_t{2} << slot) - 1);
    return static_cast<std::uint32_t>(std::countr_zero(above ? above : filled));
  }
  std::uint32_t previous(std::uint64_t filled, std::uint32_t slot) const {
    const std::uint64_t below = filled & ((std::uint64_t{1} << slot) - 1);
    return static_cast<std::uint32_t>(63 - std::countl_zero(below ? below : filled));
  }
  // The filled slots whose gap to the next is two slots or more.
  std::uint64_t open_starts(std::uint64_t filled) const {
    const std::uint64_t next_filled = (filled >> 1) | ((filled & 1) << (slots_ - 1));
    return filled & ~next_filled;
  }
  // The filled slots whose gaps hold one of `slots`.
  std::uint64_t starts_meeting(std::uint64_t filled, std::uint64_t slots) const {
    // Carried back through unfilled slots, doubling the reach each step (a Kogge-Stone scan),
    // to the slot after the gap's start.
    std::uint64_t reached = slots & ~filled, open = all() & ~filled;
    for (std::uint32_t step = 1; step < slots_; step <<= 1) {
      reached |= open & down(reached, step);
      open &= down(open, step);
    }
    return filled & (slots | down(reached, 1));
  }

  // The parts of the shutter, of 64 equal ones, not turned, that a point's `slots` touch, its
  // slot 0 looking at `first`: what lets points with differently turned cycles compare the
  // times at which they saw something change.
  std::uint64_t parts_of(double first, std::uint64_t slots) const {
    const Turn turn(first);
    // Each slot spans 64/slots parts from the turn's, and one more if the turn is within one.
    std::uint64_t parts = slots;
    for (std::uint32_t width = slots_; width < 64; width <<= 1) parts = widened(parts);
    if (turn.within) parts |= std::rotl(parts, 1);
    return std::rotl(parts, turn.part);
  }
  // The slots that touch one of `parts`, of a point whose slot 0 looks at `first`.
  std::uint64_t slots_meeting(double first, std::uint64_t parts) const {
    const Turn turn(first);
    std::uint64_t met = std::rotr(parts, turn.part);
    if (turn.within) met |= std::rotr(met, 1);
    for (std::uint32_t width = slots_; width < 64; width <<= 1) met = narrowed(met);
    return met;
  }

 private:
  // Slots as bits, round the cycle: moved `step` slots later (up) or earlier (down).
  std::uint64_t all() const {
    return slots_ == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << slots_) - 1;
  }
  std::uint64_t up(std::uint64_t slots, std::uint32_t step) const {
    return slots_ == 64 ? std::rotl(slots, static_cast<int>(step))
                        : ((slots << step) | (slots >> (slots_ - step))) & all();
  }
  std::uint64_t down(std::uint64_t slots, std::uint32_t step) const {
    return slots_ == 64 ? std::rotr(slots, static_cast<int>(step))
                        : ((slots >> step) | (slots << (slots_ - step))) & all();
  }
  // Each of the low 32 bits made two, and each pair of bits one (their or): the slots' bits
  // in parts twice as fine, and back.
  static std::uint64_t widened(std::uint64_t bits) {
    bits = (bits | bits << 16) & 0x0000ffff0000ffffu;
    bits = (bits | bits << 8) & 0x00ff00ff00ff00ffu;
    bits = (bits | bits << 4) & 0x0f0f0f0f0f0f0f0fu;
    bits = (bits | bits << 2) & 0x3333333333333333u;
    bits = (bits | bits << 1) & 0x5555555555555555u;
    return bits | bits << 1;
  }
  static std::uint64_t narrowed(std::uint64_t bits) {
    bits = (bits | bits >> 1) & 0x5555555555555555u;
    bits = (bits | bits >> 1) & 0x3333333333333333u;
    bits = (bits | bits >> 2) & 0x0f0f0f0f0f0f0f0fu;
    bits = (bits | bits >> 4) & 0x00ff00ff00ff00ffu;
    bits = (bits | bits >> 8) & 0x0000ffff0000ffffu;
    return (bits | bits >> 16) & 0x00000000ffffffffu;
  }
  // A point's slot 0 in parts of the shutter: the part it starts in, and whether it starts
  // within it rather than at its start.
  struct Turn {
    explicit Turn(double first) {
      const auto fraction = static_cast<std::uint32_t>(first * 0x1.0p32);
      part = static_cast<int>(fraction >> 26);
      within = (fraction & ((1u << 26) - 1)) != 0;
    }
    int part;
    bool within;
  };

  std::uint32_t slots_;
  double slot_length_;  // exact, the slots being a power of two
};

}  // namespace shutter
