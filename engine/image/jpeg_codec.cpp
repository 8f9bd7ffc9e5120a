// JPEG through libjpeg-turbo: header first (limits), scanlines straight into
// the cv::Mat (BGR or grey by libjpeg-turbo's own colour conversion). A
// stream that ends early is an error, not a grey-filled image; other
// warnings are collected, never printed. libjpeg reports errors by longjmp,
// so each call sequence keeps its state in a job object outside its frame.
// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

#include <csetjmp>
#include <cstdlib>

#include "engine/image/codecs.h"

namespace nadir::image_detail {
namespace {

struct JpegJob;

struct ErrorManager {
  jpeg_error_mgr base;  // first: libjpeg sees a jpeg_error_mgr*
  JpegJob* job;
};

struct JpegJob {
  std::span<const std::uint8_t> bytes;
  ImageColor color = ImageColor::Bgr;
  ImageLimits limits;
  bool header_only = false;
  int width = 0, height = 0;
  cv::Mat image;
  std::vector<std::string> warnings;
  std::string error;
  ErrorManager err{};
  jpeg_decompress_struct in{};
  jpeg_compress_struct out{};
  bool created = false;
  std::jmp_buf jump;
};

std::string message_of(j_common_ptr cinfo) {
  char text[JMSG_LENGTH_MAX] = {};
  (*cinfo->err->format_message)(cinfo, text);
  return text;
}

[[noreturn]] void fail(j_common_ptr cinfo, const char* message) {
  JpegJob& job = *reinterpret_cast<ErrorManager*>(cinfo->err)->job;
  job.error = message;
  std::longjmp(job.jump, 1);
}

[[noreturn]] void on_error_exit(j_common_ptr cinfo) {
  // The message is built before the jump: nothing with a destructor is live at it.
  JpegJob& job = *reinterpret_cast<ErrorManager*>(cinfo->err)->job;
  job.error = message_of(cinfo);
  std::longjmp(job.jump, 1);
}

// level -1: a warning (corrupt data); higher levels are traces.
void on_emit_message(j_common_ptr cinfo, int level) {
  if (level >= 0) return;
  if (cinfo->err->msg_code == JWRN_JPEG_EOF) fail(cinfo, "truncated: the file ends early");
  JpegJob& job = *reinterpret_cast<ErrorManager*>(cinfo->err)->job;
  bool failed = false;
  try {
    if (job.warnings.size() < 16) job.warnings.push_back(message_of(cinfo));
  } catch (...) {
    failed = true;
  }
  if (failed) fail(cinfo, "out of memory");
}

void on_output_message(j_common_ptr) {}  // never on stderr

void install_errors(JpegJob& j) {
  jpeg_std_error(&j.err.base);
  j.err.base.error_exit = on_error_exit;
  j.err.base.emit_message = on_emit_message;
  j.err.base.output_message = on_output_message;
  j.err.job = &j;
}

bool run_decode(JpegJob& j) {
  install_errors(j);
  j.in.err = &j.err.base;
  if (setjmp(j.jump)) return false;
  jpeg_create_decompress(&j.in);
  j.created = true;
  jpeg_mem_src(&j.in, j.bytes.data(), static_cast<unsigned long>(j.bytes.size()));
  jpeg_read_header(&j.in, TRUE);
  j.width = int(j.in.image_width);
  j.height = int(j.in.image_height);
  if (!size_within_limits(j.in.image_width, j.in.image_height, j.limits, j.error)) return false;
  if (j.header_only) return true;
  j.in.out_color_space = j.color == ImageColor::Bgr ? JCS_EXT_BGR : JCS_GRAYSCALE;
  jpeg_start_decompress(&j.in);
  const int channels = j.color == ImageColor::Bgr ? 3 : 1;
  if (j.in.output_components != channels) {
    j.error = "unsupported colour space";
    return false;
  }
  j.image.create(int(j.in.output_height), int(j.in.output_width), CV_8UC(channels));
  while (j.in.output_scanline < j.in.output_height) {
    JSAMPROW row = j.image.ptr(int(j.in.output_scanline));
    jpeg_read_scanlines(&j.in, &row, 1);
  }
  jpeg_finish_decompress(&j.in);  // reads up to the end marker: a cut file fails here
  return true;
}

Expected<JpegJob*> decode_into(JpegJob& job, const std::string& what) {
  bool ok = false;
  try {
    ok = run_decode(job);
  } catch (const std::exception& e) {  // the cv::Mat allocation
    job.error = e.what();
  }
  if (job.created) jpeg_destroy_decompress(&job.in);
  if (!ok) return Error{what + ": not a readable JPEG image: " + job.error};
  return &job;
}

bool run_encode(JpegJob& j, const cv::Mat& image, int quality, unsigned char** buffer,
                unsigned long* size) {
  install_errors(j);
  j.out.err = &j.err.base;
  if (setjmp(j.jump)) return false;
  jpeg_create_compress(&j.out);
  j.created = true;
  jpeg_mem_dest(&j.out, buffer, size);
  j.out.image_width = JDIMENSION(image.cols);
  j.out.image_height = JDIMENSION(image.rows);
  j.out.input_components = image.channels();
  j.out.in_color_space = image.channels() == 1 ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_set_defaults(&j.out);
  jpeg_set_quality(&j.out, quality, TRUE);
  jpeg_start_compress(&j.out, TRUE);
  while (j.out.next_scanline < j.out.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr(int(j.out.next_scanline)));
    jpeg_write_scanlines(&j.out, &row, 1);
  }
  jpeg_finish_compress(&j.out);
  return true;
}

}  // namespace

bool is_jpeg(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

Expected<ImageHeader> probe_jpeg(std::span<const std::uint8_t> bytes, const std::string& what) {
  JpegJob job;
  job.bytes = bytes;
  job.header_only = true;
  job.limits.max_megapixels = 1e18;
  auto done = decode_into(job, what);
  if (!done) return done.error();
  return ImageHeader{"JPEG", job.width, job.height};
}

Expected<DecodedImage> decode_jpeg(std::span<const std::uint8_t> bytes, ImageColor color,
                                   const std::string& what, const ImageLimits& limits) {
  JpegJob job;
  job.bytes = bytes;
  job.color = color;
  job.limits = limits;
  auto done = decode_into(job, what);
  if (!done) return done.error();
  return DecodedImage{job.image, std::move(job.warnings)};
}

Expected<std::vector<std::uint8_t>> encode_jpeg(const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    return Error{"JPEG encoding: unsupported image (8-bit grey or BGR only)"};
  if (quality < 1 || quality > 100) return Error{"JPEG encoding: quality must be 1..100"};
  JpegJob job;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool ok = run_encode(job, image, quality, &buffer, &size);
  if (job.created) jpeg_destroy_compress(&job.out);
  std::vector<std::uint8_t> out;
  if (ok && buffer) out.assign(buffer, buffer + size);
  std::free(buffer);
  if (!ok) return Error{"JPEG encoding failed: " + job.error};
  return out;
}

}  // namespace nadir::image_detail
