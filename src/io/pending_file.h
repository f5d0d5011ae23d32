#pragma once

#include <string>

namespace shutter {

// An output written under a temporary name beside its final path and renamed into place by
// commit(), so a reader never sees a half-written file. Destroyed uncommitted (an error, a
// cancelled render), it removes what was written.
class PendingFile {
 public:
  explicit PendingFile(std::string final_path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  // Renames the temporary file to the final path; throws InputError if that fails.
  void commit();

 private:
  std::string final_;
  std::string temp_;
  int slot_;  // in the table remove_pending_files_now() reads, or -1
  bool committed_ = false;
};

// Removes every pending file's temporary now, with nothing but unlink(): for a signal handler
// about to kill the process, which no destructor will then clean up after.
void remove_pending_files_now();

}  // namespace shutter
