// Glob expansion (POSIX glob(3)) and OpenCV image lists for calibrate-stereo.
#include "app/cli/calibration_inputs.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>

#include "engine/common/file_bytes.h"

namespace nadir::cli {
namespace {

constexpr std::uint64_t kMaxListBytes = 1u << 20;

// The part of `path` the wildcards of `pattern` matched: the path without
// the pattern's literal text before the first and after the last wildcard.
std::string wildcard_part(const std::string& pattern, const std::string& path) {
  const std::size_t first = pattern.find_first_of("*?[");
  const std::size_t last = pattern.find_last_of("*?]");
  if (first == std::string::npos) return "";
  const std::size_t prefix = first, suffix = pattern.size() - last - 1;
  if (path.size() < prefix + suffix) return path;
  return path.substr(prefix, path.size() - prefix - suffix);
}

// "2" before "10": runs of digits compare as numbers.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit((unsigned char)a[i]) && std::isdigit((unsigned char)b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit((unsigned char)a[ie])) ++ie;
      while (je < b.size() && std::isdigit((unsigned char)b[je])) ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const std::size_t za = na.find_first_not_of('0'), zb = nb.find_first_not_of('0');
      const std::string ta = za == std::string::npos ? "" : na.substr(za);
      const std::string tb = zb == std::string::npos ? "" : nb.substr(zb);
      if (ta.size() != tb.size()) return ta.size() < tb.size();
      if (ta != tb) return ta < tb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

Expected<std::vector<std::string>> expand(const std::string& pattern, const char* which) {
  glob_t g{};
  const int rc = glob(pattern.c_str(), GLOB_ERR, nullptr, &g);
  std::vector<std::string> files;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(g.gl_pathv[i], ec)) files.emplace_back(g.gl_pathv[i]);
    }
  globfree(&g);
  if (rc == GLOB_ABORTED)
    return Error{"--" + std::string(which) + " '" + pattern + "': cannot read the folder"};
  if (files.empty())
    return Error{"--" + std::string(which) + " '" + pattern + "': no file matches the pattern"};
  return files;
}

}  // namespace

Expected<PairedImages> pair_glob_patterns(const std::string& left_pattern,
                                          const std::string& right_pattern) {
  auto left = expand(left_pattern, "left");
  if (!left) return left.error();
  auto right = expand(right_pattern, "right");
  if (!right) return right.error();
  std::map<std::string, std::string> right_by_key;
  for (const std::string& r : *right) right_by_key[wildcard_part(right_pattern, r)] = r;
  std::vector<std::pair<std::string, ImagePair>> keyed;
  PairedImages out;
  for (const std::string& l : *left) {
    const std::string key = wildcard_part(left_pattern, l);
    auto it = right_by_key.find(key);
    if (it == right_by_key.end()) {
      out.unpaired.push_back(l);
      continue;
    }
    keyed.push_back({key, {l, it->second}});
    right_by_key.erase(it);
  }
  for (const auto& [key, path] : right_by_key) out.unpaired.push_back(path);
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return natural_less(a.first, b.first); });
  for (auto& [key, pair] : keyed) out.pairs.push_back(std::move(pair));
  if (out.pairs.empty())
    return Error{"--left '" + left_pattern + "' and --right '" + right_pattern +
                 "': no left file has a right file with the same wildcard part"};
  return out;
}

Expected<PairedImages> read_image_list(const std::string& list_path) {
  Expected<std::string> bytes = read_file_bytes(list_path, kMaxListBytes);
  if (!bytes) return bytes.error();
  std::vector<std::string> names;
  try {
    cv::FileStorage fs(*bytes, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return Error{list_path + ": not an OpenCV XML/YAML/JSON file"};
    const cv::FileNode list = fs["imagelist"];
    if (list.isString()) {  // a list of one name reads as a plain string
      names.push_back(static_cast<std::string>(list));
    } else {
      if (list.empty() || !list.isSeq())
        return Error{list_path + ": no 'imagelist' sequence of file names"};
      for (const cv::FileNode& n : list) {
        if (!n.isString())
          return Error{list_path + ": 'imagelist' holds a value that is not a file name"};
        names.push_back(static_cast<std::string>(n));
      }
    }
  } catch (const cv::Exception& e) {
    return Error{list_path + ": cannot parse: " + e.err};
  }
  if (names.empty()) return Error{list_path + ": 'imagelist' is empty"};
  if (names.size() % 2 != 0)
    return Error{list_path + ": 'imagelist' has " + std::to_string(names.size()) +
                 " names; it must alternate left and right images"};
  const std::filesystem::path dir = std::filesystem::path(list_path).parent_path();
  auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return (p.is_absolute() || dir.empty() ? p : dir / p).string();
  };
  PairedImages out;
  for (std::size_t i = 0; i + 1 < names.size(); i += 2)
    out.pairs.push_back({resolve(names[i]), resolve(names[i + 1])});
  return out;
}

}  // namespace nadir::cli
