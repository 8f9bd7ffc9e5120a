// PNG through libpng: header first (limits), then rows straight into the
// cv::Mat; errors and warnings are collected, never printed. libpng reports
// errors by longjmp, so each libpng call sequence runs in a function that
// keeps all its state in a job object outside its own frame.
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>

#include "engine/common/printable_text.h"
#include "engine/image/codecs.h"

namespace nadir::image_detail {
namespace {

struct PngJob {
  std::span<const std::uint8_t> bytes;
  std::size_t pos = 0;
  ImageColor color = ImageColor::Bgr;
  ImageLimits limits;
  bool header_only = false;
  // Results.
  int width = 0, height = 0;
  cv::Mat image;
  std::vector<std::string> warnings;
  std::string error;
  // libpng state.
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::vector<png_bytep> rows;
  std::vector<std::uint8_t>* out = nullptr;  // encoding
  std::jmp_buf jump;
};

PngJob& job_of(png_structp png) { return *static_cast<PngJob*>(png_get_error_ptr(png)); }

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  PngJob& job = job_of(png);
  job.error = message ? message : "unknown libpng error";
  std::longjmp(job.jump, 1);
}

// No C++ exception may cross libpng's C frames: allocation failures in the
// callbacks become libpng errors.
void on_warning(png_structp png, png_const_charp message) {
  PngJob& job = job_of(png);
  bool failed = false;
  try {
    if (job.warnings.size() < 16) job.warnings.emplace_back(message ? message : "");
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
}

void on_read(png_structp png, png_bytep into, png_size_t n) {
  PngJob& job = *static_cast<PngJob*>(png_get_io_ptr(png));
  if (job.bytes.size() - job.pos < n) png_error(png, "truncated: the file ends early");
  std::memcpy(into, job.bytes.data() + job.pos, n);
  job.pos += n;
}

void on_write(png_structp png, png_bytep data, png_size_t n) {
  PngJob& job = *static_cast<PngJob*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    job.out->insert(job.out->end(), data, data + n);
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// Asks libpng for 8-bit rows of the wanted channels, whatever the file holds
// (16-bit grey rows in host order for GrayKeepDepth of a 16-bit file).
void set_transforms(PngJob& j, int depth, int color_type) {
  if (depth == 16 && j.color != ImageColor::GrayKeepDepth) png_set_strip_16(j.png);
  if (depth == 16 && j.color == ImageColor::GrayKeepDepth) png_set_swap(j.png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(j.png);
  if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(j.png);
  if (color_type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(j.png);
  const bool colour = (color_type & PNG_COLOR_MASK_COLOR) != 0;
  if (j.color != ImageColor::Bgr && colour)
    png_set_rgb_to_gray_fixed(j.png, PNG_ERROR_ACTION_NONE, 29900, 58700);  // ITU-R BT.601
  if (j.color == ImageColor::Bgr) {
    if (!colour) png_set_gray_to_rgb(j.png);
    png_set_bgr(j.png);
  }
  png_set_interlace_handling(j.png);
}

// Every chunk up to IEND fits in the bytes there are. libpng allocates a
// text chunk's declared length before reading it (this build ignores the
// chunk malloc limit for them), so a 500-byte file could ask for 2 GB.
bool chunks_fit(const PngJob& j, std::string& error) {
  constexpr std::size_t kSignature = 8, kHeader = 8, kFrame = 12;  // length, type ... CRC
  const std::span<const std::uint8_t> b = j.bytes;
  // A header libpng can read (length and type) is enough for it to allocate,
  // even when the file ends before the chunk's CRC.
  for (std::size_t at = kSignature; at + kHeader <= b.size();) {
    const std::size_t length = (std::size_t(b[at]) << 24) | (std::size_t(b[at + 1]) << 16) |
                               (std::size_t(b[at + 2]) << 8) | std::size_t(b[at + 3]);
    const std::string type(reinterpret_cast<const char*>(b.data() + at + 4), 4);
    const std::size_t follow = b.size() - at < kFrame ? 0 : b.size() - at - kFrame;
    if (b.size() - at < kFrame || length > follow) {
      error = "chunk '" + printable_text(type) + "' at byte " + std::to_string(at) + " claims " +
              std::to_string(length) + " bytes; only " + std::to_string(follow) +
              " follow (truncated or corrupt file)";
      return false;
    }
    if (type == "IEND") break;
    at += kFrame + length;
  }
  return true;
}

bool run_decode(PngJob& j) {
  if (!chunks_fit(j, j.error)) return false;
  j.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &j, on_error, on_warning);
  if (!j.png || !(j.info = png_create_info_struct(j.png))) {
    j.error = "out of memory";
    return false;
  }
  if (setjmp(j.jump)) return false;
  png_set_read_fn(j.png, &j, on_read);
  png_set_chunk_malloc_max(j.png, 8u << 20);  // ancillary chunks cannot claim more
  png_read_info(j.png, j.info);
  png_uint_32 w = 0, h = 0;
  int depth = 0, color_type = 0;
  png_get_IHDR(j.png, j.info, &w, &h, &depth, &color_type, nullptr, nullptr, nullptr);
  j.width = int(w);
  j.height = int(h);
  if (!size_within_limits(w, h, j.limits, j.error)) return false;
  if (j.header_only) return true;
  set_transforms(j, depth, color_type);
  png_read_update_info(j.png, j.info);
  const int channels = j.color == ImageColor::Bgr ? 3 : 1;
  const bool wide = depth == 16 && j.color == ImageColor::GrayKeepDepth;
  if (png_get_channels(j.png, j.info) != channels ||
      png_get_rowbytes(j.png, j.info) != w * channels * (wide ? 2 : 1)) {
    j.error = "unsupported pixel layout";
    return false;
  }
  j.image.create(int(h), int(w), wide ? CV_16UC1 : CV_8UC(channels));
  j.rows.resize(h);
  for (png_uint_32 r = 0; r < h; ++r) j.rows[r] = j.image.ptr(int(r));
  png_read_image(j.png, j.rows.data());
  png_read_end(j.png, nullptr);  // a file cut after the pixels still lacks its end
  return true;
}

Expected<PngJob*> decode_into(PngJob& job, const std::string& what) {
  bool ok = false;
  try {
    ok = run_decode(job);
  } catch (const std::exception& e) {  // cv::Mat or std::vector allocation
    job.error = e.what();
  }
  png_destroy_read_struct(&job.png, &job.info, nullptr);
  if (!ok) return Error{what + ": not a readable PNG image: " + job.error};
  return &job;
}

bool run_encode(PngJob& j, const cv::Mat& image) {
  j.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &j, on_error, on_warning);
  if (!j.png || !(j.info = png_create_info_struct(j.png))) {
    j.error = "out of memory";
    return false;
  }
  if (setjmp(j.jump)) return false;
  png_set_write_fn(j.png, &j, on_write, on_flush);
  const int channels = image.channels();
  const int depth = image.depth() == CV_16U ? 16 : 8;
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  // Fast settings, as OpenCV's defaults: frames are encoded while a mission runs.
  png_set_compression_level(j.png, Z_BEST_SPEED);
  png_set_compression_strategy(j.png, Z_RLE);
  png_set_filter(j.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(j.png, j.info, png_uint_32(image.cols), png_uint_32(image.rows), depth, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(j.png, j.info);
  if (channels >= 3) png_set_bgr(j.png);
  if (depth == 16) png_set_swap(j.png);  // PNG is big-endian; cv::Mat holds host order
  j.rows.resize(std::size_t(image.rows));
  for (int r = 0; r < image.rows; ++r) j.rows[std::size_t(r)] = const_cast<png_bytep>(image.ptr(r));
  png_write_image(j.png, j.rows.data());
  png_write_end(j.png, nullptr);
  return true;
}

}  // namespace

bool is_png(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0;
}

Expected<ImageHeader> probe_png(std::span<const std::uint8_t> bytes, const std::string& what) {
  PngJob job;
  job.bytes = bytes;
  job.header_only = true;
  job.limits.max_megapixels = 1e18;  // probing reports the size, whatever it is
  auto done = decode_into(job, what);
  if (!done) return done.error();
  return ImageHeader{"PNG", job.width, job.height};
}

Expected<DecodedImage> decode_png(std::span<const std::uint8_t> bytes, ImageColor color,
                                  const std::string& what, const ImageLimits& limits) {
  PngJob job;
  job.bytes = bytes;
  job.color = color;
  job.limits = limits;
  auto done = decode_into(job, what);
  if (!done) return done.error();
  return DecodedImage{job.image, std::move(job.warnings)};
}

Expected<std::vector<std::uint8_t>> encode_png(const cv::Mat& image) {
  const int channels = image.channels();
  const bool depth_ok = image.depth() == CV_8U || (image.depth() == CV_16U && channels == 1);
  if (image.empty() || !depth_ok || (channels != 1 && channels != 3 && channels != 4))
    return Error{"PNG encoding: unsupported image (" + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + ", type " + std::to_string(image.type()) + ")"};
  std::vector<std::uint8_t> out;
  out.reserve(image.total() * image.elemSize() / 2 + 1024);
  PngJob job;
  job.out = &out;
  bool ok = false;
  try {
    ok = run_encode(job, image);
  } catch (const std::exception& e) {
    job.error = e.what();
  }
  png_destroy_write_struct(&job.png, &job.info);
  if (!ok) return Error{"PNG encoding failed: " + job.error};
  return out;
}

}  // namespace nadir::image_detail
