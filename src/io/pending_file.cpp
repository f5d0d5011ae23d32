#include "io/pending_file.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace shutter {

namespace {

// The temporaries a signal handler may have to remove: fixed storage, since a handler may
// neither allocate nor lock. A slot is read only while `ready`, after its path is complete.
// Commands keep a few files pending at once (a video, its statistics, a map); a file beyond
// the table is still removed by its destructor, only not by a second signal.
struct PendingSlot {
  enum State : int { free, filling, ready };
  std::atomic<int> state{free};
  std::array<char, 4096> path{};
};
std::array<PendingSlot, 16> pending_slots;
static_assert(std::atomic<int>::is_always_lock_free, "read from a signal handler");

int claim_slot(const std::string& path) {
  if (path.size() >= PendingSlot{}.path.size()) return -1;
  for (std::size_t i = 0; i < pending_slots.size(); ++i) {
    int expected = PendingSlot::free;
    if (pending_slots[i].state.compare_exchange_strong(expected, PendingSlot::filling)) {
      std::memcpy(pending_slots[i].path.data(), path.c_str(), path.size() + 1);
      pending_slots[i].state.store(PendingSlot::ready);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void release_slot(int slot) {
  if (slot >= 0) pending_slots[static_cast<std::size_t>(slot)].state.store(PendingSlot::free);
}

}  // namespace

PendingFile::PendingFile(std::string final_path)
    : final_(std::move(final_path)),
      temp_(final_ + ".partial-" + std::to_string(::getpid())),
      slot_(claim_slot(temp_)) {}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(temp_.c_str());
  release_slot(slot_);
}

void PendingFile::commit() {
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
    throw InputError("cannot write " + final_ + ": " + std::strerror(errno));
  }
  committed_ = true;
  release_slot(slot_);
  slot_ = -1;
}

void remove_pending_files_now() {
  for (PendingSlot& slot : pending_slots) {
    if (slot.state.load() == PendingSlot::ready) ::unlink(slot.path.data());
  }
}

}  // namespace shutter
