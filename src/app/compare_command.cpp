#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "analysis/image_metrics.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "core/error.h"
#include "io/frame_source.h"

namespace shutter {

namespace {

struct CompareOptions {
  std::string a, b;
  bool json = false;
  double max_rmse = -1;
};

// JSON has no infinity or NaN: identical frames report a PSNR of null, and frames with a
// non-finite pixel (counted beside) an RMSE of null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json error_json(const FrameError& e) {
  return {{"rmse", number(e.rmse)},
          {"psnr", number(e.psnr)},
          {"relmse", number(e.relmse)},
          {"nonfinite_a", e.nonfinite_a},
          {"nonfinite_b", e.nonfinite_b}};
}

std::string table_row(const std::string& frame, const FrameError& e) {
  char row[128];
  std::snprintf(row, sizeof row, "%6s %12.6g %9.3f %12.6g %11llu %11llu", frame.c_str(), e.rmse,
                e.psnr, e.relmse, static_cast<unsigned long long>(e.nonfinite_a),
                static_cast<unsigned long long>(e.nonfinite_b));
  return row;
}

// A NaN or infinite pixel has no error to measure, so it fails the comparison whatever the
// thresholds: a renderer that writes NaN must never be "verified".
void check_finite(const CompareOptions& o, const FrameError& all,
                  std::optional<std::size_t> first_bad) {
  if (!first_bad) return;
  throw CheckFailed(o.a + " has " + std::to_string(all.nonfinite_a) + " and " + o.b + " " +
                    std::to_string(all.nonfinite_b) +
                    " pixels with a NaN or infinite channel, the first in frame " +
                    std::to_string(*first_bad) + ": no error can be measured");
}

void run_compare(const CompareOptions& o) {
  auto a = open_frames(o.a);
  auto b = open_frames(o.b);
  SequenceError sequence;
  // Printed once every frame has compared, so that an input that fails part-way leaves the
  // error alone rather than half a table.
  nlohmann::json frames = nlohmann::json::array();
  std::string table;
  std::optional<std::size_t> first_bad;
  for (std::size_t frame = 0;; ++frame) {
    auto fa = a->next();
    auto fb = b->next();
    if (!fa && !fb) break;
    if (!fa || !fb) {
      throw InputError("compare: " + (fa ? o.b : o.a) + " ends after " + std::to_string(frame) +
                       " frames, the other does not");
    }
    FrameError e;
    try {
      e = sequence.add(*fa, *fb);
    } catch (const std::invalid_argument& size) {
      throw InputError("compare: frame " + std::to_string(frame) + ": " + size.what());
    }
    if (!e.finite() && !first_bad) first_bad = frame;
    if (o.json) {
      nlohmann::json row = error_json(e);
      row["frame"] = frame;
      frames.push_back(row);
    } else {
      table += table_row(std::to_string(frame), e) + "\n";
    }
  }
  if (sequence.frames() == 0) throw InputError("compare: no frames");
  const FrameError all = sequence.overall();
  if (o.json) {
    nlohmann::json out = {{"a", o.a}, {"b", o.b}, {"frames", frames}, {"overall", error_json(all)}};
    out["overall"]["flicker"] = number(sequence.flicker());
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%6s %12s %9s %12s %11s %11s\n%s%s   flicker %.6g\n", "frame", "rmse", "psnr",
                "relmse", "nonfinite_a", "nonfinite_b", table.c_str(),
                table_row("all", all).c_str(), sequence.flicker());
  }
  check_finite(o, all, first_bad);
  if (o.max_rmse >= 0 && all.rmse > o.max_rmse) {
    throw CheckFailed("RMSE " + std::to_string(all.rmse) + " exceeds --max-rmse " +
                      std::to_string(o.max_rmse));
  }
}

}  // namespace

void add_compare_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "RMSE, PSNR, relMSE and flicker of A against a reference B, frame by frame");
  cmd->add_option("a", o->a, "Image, frame_%04d sequence or video")->required();
  cmd->add_option("b", o->b, "The reference, of the same kind or another")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->add_option("--max-rmse", o->max_rmse,
                  "Exit with status 3 if the overall RMSE is larger (a NaN or infinite pixel in "
                  "either input always does)")
      ->check(number_in(0.0, 1e9));
  cmd->callback([&action, o] { action = [o] { run_compare(*o); }; });
}

}  // namespace shutter
