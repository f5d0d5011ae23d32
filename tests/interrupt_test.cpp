#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "io/image_file.h"
#include "test_support.h"

extern char** environ;

namespace shutter {
namespace {

// Starts the shutter binary with these arguments and returns its process id.
pid_t start_shutter(const std::vector<std::string>& arguments) {
  std::vector<std::string> words{SHUTTER_BINARY};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, SHUTTER_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

int exit_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  return files;
}

std::size_t count_frames(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& f : files_in(dir)) n += f.extension() == ".exr";
  return n;
}

// About 0.1 s a frame on two cores: long enough to be caught between frames.
std::vector<std::string> render_arguments(const std::string& output,
                                          const std::string& frames = "20-31") {
  return {"render",
          testing::source_path("scenes/wagon_wheel.toml"),
          "--resolution",
          "96x54",
          "--spp",
          "512",
          "--shutter-angle",
          "360",
          "--frames",
          frames,
          "--seed",
          "4",
          "-q",
          "-o",
          output};
}

// SIGINT halfway: the finished frames stay complete, nothing partial is left, the exit status
// says so, and --resume renders the rest into frames bit-identical to an uninterrupted run.
TEST(Interrupt, SigintKeepsFinishedFramesAndResumeCompletesThemIdentically) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir.path() / "cut");
  std::filesystem::create_directories(dir.path() / "whole");
  const std::string cut = (dir.path() / "cut" / "f_%04d.exr").string();
  const pid_t pid = start_shutter(render_arguments(cut));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_frames(dir.path() / "cut") < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  EXPECT_EQ(exit_status(pid), 128 + SIGINT);
  const std::size_t done = count_frames(dir.path() / "cut");
  EXPECT_GE(done, 3u);
  EXPECT_LT(done, 12u) << "the render finished before it could be interrupted";
  for (const auto& f : files_in(dir.path() / "cut")) {
    EXPECT_EQ(f.string().find(".partial"), std::string::npos) << f;
  }

  auto resume = render_arguments(cut);
  resume.push_back("--resume");
  EXPECT_EQ(exit_status(start_shutter(resume)), 0);
  EXPECT_EQ(count_frames(dir.path() / "cut"), 12u);
  EXPECT_EQ(
      exit_status(start_shutter(render_arguments((dir.path() / "whole" / "f_%04d.exr").string()))),
      0);
  for (int f = 20; f < 32; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, "f_%04d.exr", f);
    EXPECT_TRUE(read_image((dir.path() / "cut" / name).string()) ==
                read_image((dir.path() / "whole" / name).string()))
        << name;
  }
}

TEST(Interrupt, SigtermRemovesAnUnfinishedVideo) {
  testing::TempDir dir;
  // 120 frames: long enough to be caught in the middle.
  const pid_t pid = start_shutter(render_arguments(dir / "out.mkv", "0-119"));
  // Signalled only once the partial file exists, so the test shows that it is removed; a
  // render that has not opened its output yet would pass without removing anything.
  for (int wait = 0; wait < 600 && files_in(dir.path()).empty(); ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const bool opened = !files_in(dir.path()).empty();
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_status(pid), 128 + SIGTERM);
  EXPECT_TRUE(opened) << "no partial output after 6 s";
  EXPECT_TRUE(files_in(dir.path()).empty()) << "left behind: " << files_in(dir.path()).front();
}

// A frame that would take minutes (the exact integrator on 1024 thin spokes speeding up from 30
// rev/s, which it cannot integrate period by period) once made SIGTERM wait for it; the stop
// now reaches inside the frame.
TEST(Interrupt, SigtermStopsWithinAFrameInProgress) {
  testing::TempDir dir;
  std::ofstream(dir / "slow.toml") << "[[wheel]]\nspokes = 1024\nspoke_width = 0.00098\nhub_radius "
                                      "= 0.2\nspeed_ramp = [30, 31]\n";
  const pid_t pid =
      start_shutter({"render", dir / "slow.toml", "--integrator", "exact", "--resolution", "64x36",
                     "--shutter-angle", "360", "--frames", "0", "-q", "-o", dir / "slow_%04d.png"});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_status(pid), 128 + SIGTERM);
  EXPECT_LT(std::chrono::steady_clock::now() - signalled, std::chrono::seconds(5));
  EXPECT_EQ(files_in(dir.path()).size(), 1u) << "only the scene should be left";
}

// Two SIGINTs 0.3 s apart once left the partial video: the first asked for a stop, the second
// killed before the stop removed it. Now the first stops within a moment, and a second that
// still finds the process alive removes the partial files before it kills.
TEST(Interrupt, TwoSignalsInQuickSuccessionLeaveNoPartialFile) {
  testing::TempDir dir;
  const pid_t pid = start_shutter(render_arguments(dir / "out.mp4", "0-119"));
  for (int wait = 0; wait < 600 && files_in(dir.path()).empty(); ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(files_in(dir.path()).empty()) << "no partial output after 6 s";
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) ? WTERMSIG(status) == SIGINT
                                  : WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT)
      << status;
  EXPECT_TRUE(files_in(dir.path()).empty()) << "left behind: " << files_in(dir.path()).front();
}

// encode and montage caught no signal and left their partial files.
TEST(Interrupt, EncodeAndMontageRemoveTheirPartialFilesOnSigterm) {
  testing::TempDir dir;
  ASSERT_EQ(exit_status(start_shutter({"render", testing::source_path("scenes/wagon_wheel.toml"),
                                       "--resolution", "640x360", "--spp", "1", "--frames", "0-47",
                                       "-q", "-o", dir / "in.mkv"})),
            0);
  const std::vector<std::vector<std::string>> commands = {
      {"encode", dir / "in.mkv", "--x264-preset", "veryslow", "-o", dir / "out.mp4"},
      {"montage", dir / "in.mkv", dir / "in.mkv", "--x264-preset", "veryslow", "-o",
       dir / "out.mp4"}};
  for (const auto& command : commands) {
    const pid_t pid = start_shutter(command);
    for (int wait = 0; wait < 600 && files_in(dir.path()).size() < 2; ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid, SIGTERM);
    EXPECT_EQ(exit_status(pid), 128 + SIGTERM) << command.front();
    EXPECT_EQ(files_in(dir.path()).size(), 1u) << command.front() << " left a partial file";
  }
}

TEST(Interrupt, ResumeNeedsAnImageSequence) {
  testing::TempDir dir;
  auto arguments = render_arguments(dir / "out.mkv");
  arguments.push_back("--resume");
  EXPECT_EQ(exit_status(start_shutter(arguments)), 2);
}

}  // namespace
}  // namespace shutter
