// ImageFolderSource: image files (engine/image), in name order.
#include "engine/camera/image_folder_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "engine/image/image_io.h"

namespace nadir {
namespace {

bool is_image_name(const std::filesystem::path& p) { return has_image_extension(p.string()); }

}  // namespace

ImageFolderSource::ImageFolderSource(std::string path, std::vector<std::string> files,
                                     ImageFolderOptions options)
    : path_(std::move(path)), files_(std::move(files)), options_(options) {}

Expected<std::unique_ptr<ImageFolderSource>> ImageFolderSource::open(
    const std::string& path, const ImageFolderOptions& options) {
  namespace fs = std::filesystem;
  if (!(options.fps > 0)) return Error{path + ": fps must be positive"};
  std::error_code ec;
  std::vector<std::string> files;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file(ec) && is_image_name(entry.path()))
        files.push_back(entry.path().string());
    if (ec) return Error{path + ": cannot list the folder: " + ec.message()};
    std::sort(files.begin(), files.end());
    if (files.empty()) return Error{path + ": no image files in the folder"};
  } else if (fs::is_regular_file(path, ec)) {
    files.push_back(path);
  } else {
    return Error{path + ": no such file or folder"};
  }
  return std::unique_ptr<ImageFolderSource>(new ImageFolderSource(path, std::move(files), options));
}

bool ImageFolderSource::alive() const { return options_.loop || next_ < files_.size(); }

Expected<Frame> ImageFolderSource::next_frame(double) {
  if (next_ >= files_.size()) {
    if (!options_.loop)
      return Error{path_ + ": end of the frames (" + std::to_string(files_.size()) + " played)"};
    next_ = 0;
  }
  const std::string& file = files_[next_++];
  auto image = read_image(file, ImageColor::Bgr);
  if (!image) return image.error();
  Frame f;
  f.bgr = image->image;
  f.sequence = sequence_++;
  f.timestamp_s = double(f.sequence) / options_.fps;
  return f;
}

}  // namespace nadir
