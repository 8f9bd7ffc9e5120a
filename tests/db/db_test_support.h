// Helpers for the archive tests: temporary directories, sample records and
// raw SQLite access (to build old or foreign files and to tamper with rows).
#pragma once

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "mission/mission_records.h"

namespace nadir::test {

// A fresh directory under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("nadir-db-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A raw read-write connection, for setting up and tampering in tests.
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    sqlite3_busy_timeout(db_, 5000);
  }
  ~RawDb() { sqlite3_close_v2(db_); }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;

  // Returns "" on success, else SQLite's message.
  std::string exec(const std::string& sql) {
    char* message = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
    std::string out = rc == SQLITE_OK ? "" : (message ? message : sqlite3_errstr(rc));
    sqlite3_free(message);
    return out;
  }
  // First column of the first row, as text ("" when no row).
  std::string text(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    std::string out;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK &&
        sqlite3_step(stmt) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(stmt, 0);
      if (t) out = reinterpret_cast<const char*>(t);
    }
    sqlite3_finalize(stmt);
    return out;
  }
  std::int64_t integer(const std::string& sql) {
    const std::string t = text(sql);
    return t.empty() ? 0 : std::stoll(t);
  }
  double number(const std::string& sql) {
    const std::string t = text(sql);
    return t.empty() ? 0 : std::stod(t);
  }

 private:
  sqlite3* db_ = nullptr;
};

inline std::vector<std::uint8_t> random_bytes(std::size_t size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> bytes(size);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() & 0xffu);
  return bytes;
}

inline MissionInfo sample_info(const std::string& name = "survey 1") {
  MissionInfo info;
  info.name = name;
  info.operator_name = "Ana Pérez";
  info.scene = "cables_valley";
  info.seed = 0xfedcba9876543210ull;
  info.config_json = R"({"yaw_step_deg":45,"grid":30})";
  info.wall_time_utc = "2026-12-13T02:21:47.123Z";
  return info;
}

// A raw events-table row (the store does not interpret rows).
inline EventRecord sample_event(double t_s, EventKind kind, const std::string& state,
                                const std::string& text) {
  EventRecord e;
  e.t_s = t_s;
  e.wall_time_utc = "2026-12-13T02:21:48.000Z";
  e.kind = event_kind_name(kind);
  e.state = state;
  e.text = text;
  e.data_json = "{\"t\":" + std::to_string(t_s) + "}";
  return e;
}

inline CaptureRecord sample_capture(int index, std::uint32_t seed, std::size_t png_bytes) {
  CaptureRecord c;
  c.capture_index = index;
  c.t_s = 1.25 * index;
  c.wall_time_utc = "2026-12-13T02:22:00.500Z";
  c.pose = {1.5, -2.25, 12.125, 45.0 * index, 0.5, -0.75, 3.0};
  c.left_png = random_bytes(png_bytes, seed);
  c.right_png = random_bytes(png_bytes + 7, seed + 1);
  c.cloud_blob = random_bytes(3 * png_bytes + 1, seed + 2);
  return c;
}

inline TrackSampleRecord sample_track(double t_s) {
  TrackSampleRecord s;
  s.t_s = t_s;
  s.detected = static_cast<int>(t_s * 10) % 3 != 0;
  s.range_m = 10.0 + t_s;
  s.offset_x_m = 0.1 * t_s;
  s.offset_y_m = -0.2 * t_s;
  s.north_m = 0.3;
  s.east_m = -0.4;
  s.cell_row = 12;
  s.cell_col = -1;
  s.command_north_m = 0.05;
  s.command_east_m = -0.05;
  if (s.detected) s.heading_deg = 30 + t_s;  // unknown (NaN) without the tag
  return s;
}

}  // namespace nadir::test
