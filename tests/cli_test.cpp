#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace shutter {
namespace {

// Every command-line error is bad input, whatever CLI11 calls it: exit status 2 and a message
// that starts "shutter: ". CLI11's own codes (105, 106, 109) leaked before.
TEST(Cli, EveryCommandLineErrorExitsTwoWithOurPrefix) {
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  for (const std::string& arguments :
       {std::string(""), std::string("rendr"), "render " + scene + " --sp 16 -o x.mkv",
        "render " + scene + " --spp 0 -o x.mkv", "render " + scene + " --spp 16.5 -o x.mkv",
        "render " + scene + " --shutter-angel 360 -o x.mkv", "render " + scene}) {
    const auto r = testing::run_shutter(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("shutter: ", 0), 0u) << arguments << "\n" << r.output;
  }
}

// CLI11 said "The following arguments were not expected: 16 --sp" (its words reversed),
// "A subcommand is required" of a typo, and "not in range" of a fraction that is in range.
TEST(Cli, ErrorsNameTheProblemAndTheNearestValidName) {
  const std::string render = "render " + testing::source_path("scenes/wagon_wheel.toml") + " ";
  const std::pair<std::string, std::string> cases[] = {
      {render + "--sp 16 -o x.mkv", "render: unknown option --sp; did you mean --spp?"},
      {render + "--shutter-angel 360 -o x.mkv",
       "unknown option --shutter-angel; did you mean --shutter-angle?"},
      {"rendr", "unknown command rendr; did you mean render?"},
      {"analyze wheell x.mkv", "analyze: unknown command wheell; did you mean wheel?"},
      {"", "give a command: render, encode"},
      {render + "-o x.mkv stray", "render: unexpected argument stray"},
      {render + "--spp 16.5 -o x.mkv",
       "--spp: expected a whole number from 1 to 1048576, not 16.5"},
      {render + "--shutter-angle abc -o x.mkv", "--shutter-angle: expected a number from 0 to 360"},
      {"convergence --speeds 1 --bar-width 0.5 --bar-period 0.5",
       "--bar-period must exceed --bar-width"}};
  for (const auto& [arguments, says] : cases) {
    const auto r = testing::run_shutter(arguments);
    EXPECT_EQ(r.status, 2) << arguments;
    EXPECT_NE(r.output.find(says), std::string::npos) << arguments << "\n" << r.output;
  }
}

TEST(Cli, HelpAndVersionSucceedAndHelpShowsEveryDefault) {
  EXPECT_EQ(testing::run_shutter("--version").status, 0);
  EXPECT_EQ(testing::run_shutter("--help").status, 0);
  const auto help = testing::run_shutter("render --help");
  EXPECT_EQ(help.status, 0);
  for (const char* shown : {"--spp INT:INT in [1 - 1048576]=16", "--seed UINT=0",
                            "--crf INT:INT in [0 - 51]=18", "--threads INT:INT in [0 - 1024]=0",
                            "--integrator TEXT:{pattern,adaptive,exact,vector-blur,taa}=pattern",
                            "--taa-blend FLOAT:FLOAT in [0.01 - 1]=0.1",
                            // The pattern the commands use, not the library's default.
                            "larcher-pillichshammer,sobol,auto}=auto"}) {
    EXPECT_NE(help.output.find(shown), std::string::npos) << shown << "\n" << help.output;
  }
}

}  // namespace
}  // namespace shutter
