// Fixture for the bad-input tests: runs nadir-cli under a time limit (a hang
// on a FIFO fails the test instead of stalling the suite) and makes the
// special files and damaged images the tests feed it.
#pragma once

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/support/cli_test.h"

namespace nadir::testing {

inline int count_lines(const std::string& text) {
  return int(std::count(text.begin(), text.end(), '\n'));
}

class BadInputTest : public CliTest {
 protected:
  // Exit status 124 means the time limit struck: the command hung. HOME and
  // XDG_DATA_HOME point into the test's directory: a command that slips
  // through its checks must not write the user's default archive.
  CliRun run_limited(const std::string& args) {
    const auto out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "HOME=" + dir_.string() + " XDG_DATA_HOME=" + dir_.string() +
                                " timeout -k 2 20 " + std::string(NADIR_BIN_DIR) + "/nadir-cli " +
                                args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int raw = std::system(command.c_str());
    CliRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::string fifo(const std::string& name) {
    const std::string p = (dir_ / name).string();
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0) << p;
    return p;
  }

  static bool is_fifo(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
  }
  static bool is_char_device(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
  }

  std::string write_bytes(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return p.string();
  }
};

// PNG chunk surgery: the IHDR's size fields, and a chunk with a bad CRC.
inline void put_be32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + std::size_t(k)] = std::uint8_t(v >> (24 - 8 * k));
}

inline std::vector<std::uint8_t> png_with_size(std::vector<std::uint8_t> png, std::uint32_t w,
                                               std::uint32_t h) {
  // Signature (8), IHDR length (4), "IHDR" (4), width, height, ..., CRC at 29.
  put_be32(png, 16, w);
  put_be32(png, 20, h);
  put_be32(png, 29, std::uint32_t(crc32(0, png.data() + 12, 17)));
  return png;
}

inline std::vector<std::uint8_t> png_with_bad_text_chunk(std::vector<std::uint8_t> png) {
  const std::string text("Comment\0damaged", 15);
  std::vector<std::uint8_t> chunk(12 + text.size());
  put_be32(chunk, 0, std::uint32_t(text.size()));
  std::copy_n("tEXt", 4, chunk.begin() + 4);
  std::copy(text.begin(), text.end(), chunk.begin() + 8);
  put_be32(chunk, 8 + text.size(), 0xDEADBEEF);              // wrong on purpose
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());  // right after IHDR
  return png;
}

}  // namespace nadir::testing
