#include "io/exr_encoding.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cstdint>
#include <thread>

namespace shutter {

namespace {

// An OpenEXR output stream into memory. OpenEXR seeks back to fill in the scanline offsets
// once the pixels are written, so writes land at the position, growing the buffer as needed.
class MemoryStream final : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char data[], int n) override {
    const std::uint64_t end = position_ + static_cast<std::uint64_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::copy(data, data + n, bytes_.begin() + static_cast<std::ptrdiff_t>(position_));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = position; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
  std::uint64_t position_ = 0;
};

}  // namespace

std::string encode_exr(const LayeredPixels& pixels) {
  // Chunks compress on OpenEXR's threads, as OpenImageIO had it do: a frame's many pass
  // channels then encode beside the next frame's render instead of behind it. Each chunk is
  // compressed on its own, so the file is the same whatever the count.
  static const bool threads_set = [] {
    Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)threads_set;
  Imf::Header header(pixels.width, pixels.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const auto& [name, value] : pixels.attributes) {
    header.insert(name, Imf::StringAttribute(value));
  }
  const std::size_t stride = pixels.channels.size() * sizeof(float);
  Imf::FrameBuffer frame_buffer;
  // OpenEXR reads the slices, but takes them as writable memory.
  char* base = reinterpret_cast<char*>(const_cast<float*>(pixels.values.data()));
  for (std::size_t c = 0; c < pixels.channels.size(); ++c) {
    header.channels().insert(pixels.channels[c], Imf::Channel(Imf::FLOAT));
    frame_buffer.insert(pixels.channels[c],
                        Imf::Slice(Imf::FLOAT, base + c * sizeof(float), stride,
                                   stride * static_cast<std::size_t>(pixels.width)));
  }
  MemoryStream stream;
  {
    // The file's offset table is written when it closes, at the end of this scope.
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame_buffer);
    file.writePixels(pixels.height);
  }
  return stream.take();
}

}  // namespace shutter
