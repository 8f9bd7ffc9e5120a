// libFuzzer target: the PNG/JPEG decoder must never crash, never decode past
// the megapixel cap, name its source in every error, and what it accepts must
// be an 8-bit image of the size its header declared, which re-encodes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "engine/image/image_io.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  nadir::ImageLimits limits;
  limits.max_megapixels = 4;  // the cap, small enough to keep runs fast
  for (nadir::ImageColor color : {nadir::ImageColor::Bgr, nadir::ImageColor::Gray}) {
    const auto decoded = nadir::decode_image(bytes, color, "fuzz.img", limits);
    if (!decoded) {
      if (decoded.error().message.rfind("fuzz.img: ", 0) != 0) fail("message lacks the name");
      continue;
    }
    const cv::Mat& m = decoded->image;
    if (m.empty() || m.depth() != CV_8U) fail("accepted image is empty or not 8-bit");
    if (m.channels() != (color == nadir::ImageColor::Gray ? 1 : 3)) fail("wrong channel count");
    if (double(m.cols) * m.rows > 4e6) fail("decoded past the megapixel cap");
    const auto header = nadir::probe_image(bytes, "fuzz.img");
    if (!header || header->width != m.cols || header->height != m.rows)
      fail("probe disagrees with the decoded size");
    if (!nadir::encode_png(m)) fail("accepted image does not re-encode");
  }
  return 0;
}
