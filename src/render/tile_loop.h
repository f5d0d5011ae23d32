#pragma once

#include <tbb/parallel_for.h>

#include "core/stop_request.h"
#include "render/embree_device.h"
#include "render/frame_meter.h"
#include "render/tile_grid.h"

namespace shutter {

// The frame loop of every integrator: body(tile, counters) for each tile of the grid, in
// parallel, on threads that flush denormals, each tile timed and counted into the meter. A
// stop request abandons the frame (core/stop_request.h): the tiles not begun are skipped, and
// FrameAbandoned leaves the loop.
template <class Body>
void for_each_tile(const TileGrid& grid, FrameMeter& meter, Body&& body) {
  tbb::parallel_for(0, grid.count(), [&](int index) {
    abandon_frame_if_stop_requested();
    const auto start = FrameMeter::Clock::now();
    enable_flush_denormals();
    TileCounters counters;
    body(grid.tile(index), counters);
    meter.add_tile(counters, FrameMeter::Clock::now() - start);
  });
}

}  // namespace shutter
