// Internal helpers shared by the cloud file readers and writers: size limits,
// line and token scanning, pixel checks and the quoting used in messages.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"

namespace nadir::cloud_io {

// Limits that keep a hostile or corrupt file from making us allocate
// gigabytes: larger than any camera Nadir uses, small enough to be safe.
inline constexpr int kMaxImageSidePx = 20000;
inline constexpr std::uint64_t kMaxImagePixels = 100'000'000;

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Walks text line by line without copying; lines exclude the '\n' but keep
// any '\r' (callers decide whether a '\r' matters).
class LineReader {
 public:
  explicit LineReader(std::string_view bytes, std::size_t start = 0) : bytes_(bytes), pos_(start) {}
  bool next(std::string_view& line);
  std::size_t line_number() const { return line_number_; }  // 1-based, of the last line read
  std::size_t offset() const { return pos_; }               // first byte not yet read
  bool last_had_newline() const { return last_had_newline_; }
  bool at_end() const { return pos_ >= bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
  bool last_had_newline_ = false;
};

// The next blank-separated token of line from pos (empty at the end).
std::string_view next_token(std::string_view line, std::size_t& pos);
std::size_t count_tokens(std::string_view line);

// std::from_chars for a float, but about twice as fast with GCC 12: parses
// a double and narrows it, falling back to the float parse whenever
// narrowing could round differently (the double is exactly halfway between
// two floats, or outside the normal float range). Same results, same errors.
std::from_chars_result parse_float(const char* first, const char* last, float& value);
// parse_float's fast path alone: "[-]digits[.digits]" read exactly as
// parse_float reads it, returning the end of the number; nullptr for
// anything else (which parse_float may still accept).
const char* parse_simple_float(const char* first, const char* last, float& value);

// Whole-token integer parse; false if the token is not entirely an integer
// or does not fit.
bool parse_uint64(std::string_view token, std::uint64_t& value);
bool parse_int(std::string_view token, long long& value);

// A token or line as it should appear in a message: quoted, cut to a few
// dozen characters, with non-printable bytes as \xNN (files can be binary).
std::string quote(std::string_view text);

// The first point that breaks PointCloud's pixel invariant, if any.
struct PixelProblem {
  std::size_t index = 0;        // the offending point
  bool duplicate = false;       // false: outside the image
  std::size_t first_index = 0;  // for a duplicate: the earlier point on that pixel
};
// With `image`, the same pass also draws the point colours into it (as
// image_from_point_colours does): one pass over the points instead of two.
// The image is complete only when no problem is returned.
std::optional<PixelProblem> find_pixel_problem(const PointCloud& cloud, RgbImage* image = nullptr);
// "pixel (row 3, column 9) is outside the 8 x 4 image" and the like;
// noun is "point" or "vertex", numbered from 1 in the message.
std::string describe_pixel_problem(const PointCloud& cloud, const PixelProblem& problem,
                                   std::string_view noun);

// Image of the point colours, black where no point; empty if the cloud's
// size is out of limits.
RgbImage image_from_point_colours(const PointCloud& cloud);
// cloud.image if it matches the cloud's size, otherwise the point colours.
RgbImage image_for_writing(const PointCloud& cloud);

// A capture time as files carry it: one non-empty token without blanks or
// control bytes, so that it reads back exactly.
bool is_valid_time_token(std::string_view time);
// The time as such a token for a file ("0" if empty; bad bytes -> '_').
std::string time_token_for_writing(std::string_view time);

// Checks everything a writer needs so that its output reads back: sizes in
// limits, a single-token time, points inside the image and one per pixel.
Status check_cloud_for_writing(const PointCloud& cloud, std::string_view what);

// Appends numbers in their shortest exact text form (std::to_chars).
void append_float(std::string& out, float value);
void append_uint(std::string& out, std::uint64_t value);

}  // namespace nadir::cloud_io
