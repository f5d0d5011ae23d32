#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "core/error.h"
#include "objects/object_kinds.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

// Replays the fuzzer's seeds and past findings (fuzz/corpus/, scenes/): each loads or is
// refused with an InputError, in bounded time; under the sanitizer build, with no report.
TEST(FuzzCorpus, EveryInputLoadsOrIsRefusedCleanly) {
  int replayed = 0;
  for (const char* folder : {"fuzz/corpus", "scenes"}) {
    for (const auto& entry : std::filesystem::directory_iterator(testing::source_path(folder))) {
      const std::string text = testing::read_file(entry.path());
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

// The fuzzer's dictionary knows every object kind's table and every key its reader asks for,
// so that a new kind or key is fuzzed from the day it exists.
TEST(FuzzCorpus, TheDictionaryHasEveryObjectKindAndKey) {
  const std::string dictionary = testing::read_file(testing::source_path("fuzz/scene.dict"));
  for (const ObjectKind& kind : object_kinds()) {
    EXPECT_NE(dictionary.find("\"[[" + kind.name + "]]\""), std::string::npos) << kind.name;
    const toml::table empty;
    TomlReader reader(empty, "dictionary", kind.name);
    kind.read(reader);
    EXPECT_GE(reader.asked().size(), 4u) << kind.name;
    for (const std::string& key : reader.asked()) {
      EXPECT_NE(dictionary.find("\"" + key + "\""), std::string::npos) << kind.name << "." << key;
    }
  }
}

TEST(FuzzCorpus, NonAsciiIsRefusedOutsideCommentsWithItsPosition) {
  EXPECT_NO_THROW(
      parse_scene("# moir\xc3\xa9, with a '\"' quote\nbackground = [0, 0, 0]\n[[wheel]]\n", "a"));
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
