#include <malloc.h>

#include "app/cli.h"

int main(int argc, char** argv) {
  // A render allocates the same few large buffers every frame (the beauty, its passes, their
  // encoded file). glibc would map each afresh and unmap it when freed, and the next frame
  // would fault every page back in: freed, they stay in the heap for the next frame instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return shutter::run_cli(argc, argv);
}
