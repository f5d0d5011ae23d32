#pragma once

#include "core/dcheck.h"

namespace shutter {

// A tile's pixels: [x0, x1) x [y0, y1).
struct TileRect {
  int x0, y0, x1, y1;
};

// The frame cut into square tiles, the unit of parallel work of every integrator. A tile writes
// only its own pixels, so no frame depends on which thread takes which tile.
class TileGrid {
 public:
  static constexpr int tile_size = 16;

  TileGrid(int width, int height)
      : width_(width),
        height_(height),
        columns_((width + tile_size - 1) / tile_size),
        rows_((height + tile_size - 1) / tile_size) {}

  int width() const { return width_; }
  int height() const { return height_; }
  int count() const { return columns_ * rows_; }

  // Tile `index`, row by row; tiles on the right and bottom edges may be smaller.
  TileRect tile(int index) const {
    SHUTTER_DCHECK(index >= 0 && index < count());
    const int x0 = (index % columns_) * tile_size, y0 = (index / columns_) * tile_size;
    return {x0, y0, x0 + tile_size < width_ ? x0 + tile_size : width_,
            y0 + tile_size < height_ ? y0 + tile_size : height_};
  }

 private:
  int width_, height_, columns_, rows_;
};

}  // namespace shutter
