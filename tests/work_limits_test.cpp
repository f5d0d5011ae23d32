// Inputs inside the documented limits that once ran for minutes or overflowed the stack: each
// is now refused, naming its limit, or bounded.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "objects/scene_loader.h"
#include "sampling/designed_patterns.h"
#include "sampling/pattern_factory.h"
#include "scene/scene_text_guard.h"
#include "test_support.h"

namespace shutter {
namespace {

std::string dotted(const std::string& part, int parts) {
  std::string key = part;
  for (int i = 1; i < parts; ++i) key += " . " + part;
  return key;
}

std::string dotted_key(int parts) {
  return dotted("a", parts) + " = 1\n";
}

// The text with `before` and `after` around it; appended, since GCC 12 warns wrongly
// (-Wrestrict) about a literal + string + literal chain here.
std::string around(const std::string& before, const std::string& text, const std::string& after) {
  std::string out = before;
  out.append(text).append(after);
  return out;
}

// 40,000 parts overflowed the stack inside toml++ (exit 139).
TEST(WorkLimits, ADeeplyDottedKeyIsRefusedBeforeTomlReadsIt) {
  for (const std::string& text : {dotted_key(40000), around("[", dotted("a", 40000), "]\n"),
                                  around("", dotted("\"a\"", 40000), " = 1\n"),
                                  around("x = { ", dotted_key(40000), " }\n")}) {
    try {
      check_scene_text(text, "deep.toml");
      ADD_FAILURE() << "accepted " << text.substr(0, 40);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("dotted key of more than"), std::string::npos)
          << e.what();
    }
  }
  // At the limit it reaches toml++, which reads it (and the loader names the unknown key);
  // numbers, dates and dotted strings are not keys.
  EXPECT_NO_THROW(check_scene_text(dotted_key(max_key_depth), "deep.toml"));
  std::string numbers = "x = [1.5";
  for (int i = 0; i < 2 * max_key_depth; ++i) numbers += ", 2.5";
  numbers += "]\ny = '";
  numbers.append(100, '.');
  numbers += "' # ";
  numbers.append(100, '.');
  EXPECT_NO_THROW(check_scene_text(numbers + "\n", "numbers.toml"));
  try {
    parse_scene(dotted_key(max_key_depth), "deep.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

// Best candidate's design grows as q·n² and dart throwing's faster than n: at n = 4096 the
// first took over a minute, and the CLI allowed 1,048,576.
TEST(WorkLimits, DesignedPatternsRefuseSetsTheyCannotDesignInReasonableTime) {
  PatternSpec spec;
  spec.name = "best-candidate";
  auto pattern = make_pattern(spec);
  EXPECT_EQ(pattern->traits().max_points, 1024u);
  EXPECT_NO_THROW(check_point_count(*pattern, 1024, "--spp"));
  EXPECT_THROW(check_point_count(*pattern, 1025, "--spp"), InputError);
  spec.best_candidate_quality = 1000;
  EXPECT_EQ(make_pattern(spec)->traits().max_points, 102u);
  spec.name = "poisson-disk";
  spec.space_time = SpaceTime::Padded;  // the padded pattern designs its spatial set, so it keeps the cap
  EXPECT_EQ(make_pattern(spec)->traits().max_points, poisson_disk_max_points);
  spec = PatternSpec{};
  spec.name = "sobol";
  EXPECT_EQ(make_pattern(spec)->traits().max_points, max_pattern_points);

  const testing::TempDir dir;
  for (const std::string& arguments :
       {"samples --pattern best-candidate --n 2048 -o " + (dir / "s.csv"),
        "render " + testing::source_path("scenes/wagon_wheel.toml") +
            " --pattern poisson-disk --spp 65537 -q -o " + (dir / "w.mkv"),
        "render " + testing::source_path("scenes/wagon_wheel.toml") +
            " --integrator adaptive --refiner progressive --pattern best-candidate --quality 1000"
            " --max-spp 128 -q -o " +
            (dir / "w.mkv"),
        std::string("convergence --pattern best-candidate --n-max 2048")}) {
    const auto r = testing::run_shutter(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find("designs at most"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace shutter
