// The report's files: everything built in memory from the replayed end
// state, then each file written atomically, index.html last (it links the
// others).
#include "report/report_export.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "engine/analysis/site_overlay.h"
#include "engine/common/file_bytes.h"
#include "engine/image/image_io.h"
#include "report/report_html.h"
#include "report/report_tables.h"

namespace nadir {
namespace {

std::string png_bytes(const cv::Mat& image) {
  if (image.empty()) return {};
  auto png = encode_png(image);
  return png ? std::string(png->begin(), png->end()) : std::string();
}

// The site capture's overlay with the robot's track: a blue polyline through
// the centres of the cells it was seen in, start and end marked.
cv::Mat track_map(const MissionModel& m) {
  const CaptureOutcome* c = m.site_capture();
  if (!c) return {};
  cv::Mat map = draw_site_overlay(c->capture.cloud, c->analysis);
  const PlaneGrid& g = c->analysis.grid;
  std::vector<cv::Point> points;
  for (const TrackSampleRecord& s : m.track) {
    if (!s.detected || s.cell_row < 0 || s.cell_col < 0 || s.cell_row >= g.rows ||
        s.cell_col >= g.cols)
      continue;
    const CellPlane& cell = g.at(s.cell_row, s.cell_col);
    const cv::Point p((cell.col0 + cell.col1) / 2, (cell.row0 + cell.row1) / 2);
    if (points.empty() || points.back() != p) points.push_back(p);
  }
  if (m.site.row >= 0 && m.site.row < g.rows && m.site.col >= 0 && m.site.col < g.cols) {
    const CellPlane& cell = g.at(m.site.row, m.site.col);
    cv::rectangle(map, cv::Rect(cell.col0, cell.row0, cell.col1 - cell.col0, cell.row1 - cell.row0),
                  overlay_colors::kSite, 2);
  }
  const cv::Scalar blue(255, 0, 0);
  if (points.size() > 1) cv::polylines(map, points, false, blue, 2, cv::LINE_AA);
  if (!points.empty()) {
    cv::circle(map, points.front(), 5, blue, cv::FILLED, cv::LINE_AA);
    cv::circle(map, points.back(), 6, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
  return map;
}

Status check_writable_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) return Error{dir + ": cannot create the report directory (" + ec.message() + ")"};
  } else if (!fs::is_directory(dir, ec)) {
    return Error{dir + ": not a directory"};
  }
  // Permissions alone do not tell (root, read-only mounts): try it.
  const std::string probe =
      (fs::path(dir) / (".nadir-probe-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return Error{dir + ": cannot write the report there (" + std::strerror(errno) + ")"};
  ::close(fd);
  ::unlink(probe.c_str());
  return Ok{};
}

// The PNG files of the report: each capture and its overlay, the track map.
std::vector<std::pair<std::string, std::string>> report_images(const MissionModel& m) {
  std::vector<std::pair<std::string, std::string>> files;
  for (int i = 1; i <= 2; ++i) {
    const CaptureOutcome* c = m.capture(i);
    if (!c) continue;
    if (!c->capture.left_bgr.empty())
      files.emplace_back(report_fmt("capture%d_left.png", i), png_bytes(c->capture.left_bgr));
    files.emplace_back(report_fmt("capture%d_overlay.png", i),
                       png_bytes(draw_site_overlay(c->capture.cloud, c->analysis)));
  }
  if (const cv::Mat map = track_map(m); !map.empty())
    files.emplace_back("track_map.png", png_bytes(map));
  return files;
}

}  // namespace

Expected<std::vector<std::string>> export_report(const ReplayTimeline& timeline,
                                                 const std::string& dir) {
  if (Status s = check_writable_directory(dir); !s) return s.error();
  const MissionModel m = timeline.model_at(timeline.duration_s());
  std::vector<std::pair<std::string, std::string>> files = report_images(m);
  std::vector<std::string> images;
  for (const auto& f : files) images.push_back(f.first);
  files.emplace_back("events.csv", events_csv(timeline.mission()));
  files.emplace_back("track_samples.csv", track_samples_csv(timeline.mission()));
  files.emplace_back("telemetry.csv", telemetry_csv(timeline.mission()));
  files.emplace_back("index.html", report_index_html(timeline, m, images));

  std::error_code ec;
  const std::filesystem::path base = std::filesystem::absolute(dir, ec);
  std::vector<std::string> written;
  for (const auto& [name, bytes] : files) {
    const std::string path = ((ec ? std::filesystem::path(dir) : base) / name).string();
    if (Status s = write_file_atomically(path, bytes); !s) return s.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace nadir
