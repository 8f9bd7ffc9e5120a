// libFuzzer target: the PLY cloud reader must never crash, and what it
// accepts must keep the cloud invariants and survive both PLY encodings.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/cloud/ply_format.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const nadir::Expected<nadir::PointCloud> cloud = nadir::parse_ply_cloud(bytes, "fuzz.ply");
  if (!cloud) {
    if (cloud.error().message.rfind("fuzz.ply: ", 0) != 0)
      nadir::fuzz::fail("message lacks the name");
    return 0;
  }
  nadir::fuzz::check_invariants(*cloud);
  if (nadir::fuzz::too_large_to_round_trip(*cloud)) return 0;
  for (nadir::PlyEncoding e : {nadir::PlyEncoding::Ascii, nadir::PlyEncoding::BinaryLittleEndian}) {
    const auto again = nadir::parse_ply_cloud(nadir::format_ply_cloud(*cloud, e), "again.ply");
    if (!again) nadir::fuzz::fail("written cloud does not read back");
    nadir::fuzz::check_same(*cloud, *again);
  }
  return 0;
}
