// libFuzzer target: the thesis PPM cloud reader must never crash, and what it
// accepts must keep the cloud invariants and write back identically.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/cloud/thesis_format.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const nadir::Expected<nadir::PointCloud> cloud = nadir::parse_thesis_cloud(bytes, "fuzz.ppm");
  if (!cloud) {
    if (cloud.error().message.rfind("fuzz.ppm: ", 0) != 0)
      nadir::fuzz::fail("message lacks the name");
    return 0;
  }
  nadir::fuzz::check_invariants(*cloud);
  if (nadir::fuzz::too_large_to_round_trip(*cloud)) return 0;
  const std::string written = nadir::format_thesis_cloud(*cloud);
  const auto again = nadir::parse_thesis_cloud(written, "again.ppm");
  if (!again) nadir::fuzz::fail("written cloud does not read back");
  nadir::fuzz::check_same(*cloud, *again);
  if (again->image.rgb != cloud->image.rgb || again->time != cloud->time)
    nadir::fuzz::fail("round trip changed the image or time");
  // Our own output is canonical: writing it again gives the same bytes.
  if (nadir::format_thesis_cloud(*again) != written) nadir::fuzz::fail("writer not canonical");
  return 0;
}
