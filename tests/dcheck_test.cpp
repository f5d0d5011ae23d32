#include <gtest/gtest.h>

#include "core/image.h"
#include "render/tile_grid.h"

namespace shutter {
namespace {

// In a checked build (debug, sanitizers) a broken precondition aborts with its condition named;
// in a release build the checks cost nothing and this test says so.
TEST(Dcheck, ABrokenPreconditionAbortsInACheckedBuild) {
#if defined(SHUTTER_DCHECKS)
  Image image(4, 4);
  EXPECT_DEATH(image.at(4, 0), "internal check failed.*x < width_");
  const TileGrid grid(40, 20);
  EXPECT_DEATH(grid.tile(grid.count()), "internal check failed.*index < count");
#else
  GTEST_SKIP() << "a release build: SHUTTER_DCHECK compiles away";
#endif
}

}  // namespace
}  // namespace shutter
