#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scene/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replays the fuzzer's seeds and past findings (fuzz/corpus/, scenes/): each loads or is
// refused with an InputError, in bounded time; under the sanitizer build, with no report.
TEST(FuzzCorpus, EveryInputLoadsOrIsRefusedCleanly) {
  int replayed = 0;
  for (const char* folder : {"fuzz/corpus", "scenes"}) {
    for (const auto& entry : std::filesystem::directory_iterator(testing::source_path(folder))) {
      const std::string text = read_bytes(entry.path());
      const auto start = std::chrono::steady_clock::now();
      try {
        parse_scene(text, entry.path().filename().string());
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": not an input error: " << e.what();
      }
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      EXPECT_LT(took.count(), 5.0) << entry.path() << " (a hang guard, not a speed goal)";
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 8);
}

TEST(FuzzCorpus, NonAsciiIsRefusedOutsideCommentsWithItsPosition) {
  EXPECT_NO_THROW(parse_scene("# moir\xc3\xa9, with a '\"' quote\nbackground = [0, 0, 0]\n", "a"));
  const auto refusal = [](const std::string& text) {
    try {
      parse_scene(text, "s.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("fps = 1\n\xcc\xaa"), "s.toml:2:1: a non-ASCII character outside a comment "
                                          "(scene files are ASCII)");
  EXPECT_EQ(refusal("[camera]\ntype = \"# \xc3\xa9\"\n").substr(0, 11), "s.toml:2:11");
  EXPECT_EQ(refusal("s = \"\"\"\\\n\xc2\xa7\"\"\"\n").substr(0, 10), "s.toml:2:1");
  EXPECT_EQ(refusal("s = '''\n# \xc2\xa7'''\n").substr(0, 10), "s.toml:2:3");
}

}  // namespace
}  // namespace shutter
