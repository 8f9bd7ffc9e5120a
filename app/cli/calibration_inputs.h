// The image pairs a stereo calibration reads: two glob patterns paired by
// the part the wildcards matched, or an OpenCV image list (stereo_calib.xml).
#pragma once

#include <string>
#include <vector>

#include "engine/common/expected.h"

namespace nadir::cli {

struct ImagePair {
  std::string left_path, right_path;
};

struct PairedImages {
  std::vector<ImagePair> pairs;
  // Files that matched one pattern with no partner in the other: reported,
  // never silently left out.
  std::vector<std::string> unpaired;
};

// 'DIR/left*.jpg' and 'DIR/right*.jpg': each left file is paired with the
// right file whose wildcard part is the same ("01" in left01.jpg and
// right01.jpg). Pairs come sorted by that part, numbers in numeric order.
Expected<PairedImages> pair_glob_patterns(const std::string& left_pattern,
                                          const std::string& right_pattern);

// An OpenCV FileStorage file (XML, YAML or JSON) with a sequence `imagelist`
// of file names, left and right alternating, as OpenCV's stereo_calib sample
// reads; relative names are relative to the list file's folder.
Expected<PairedImages> read_image_list(const std::string& list_path);

}  // namespace nadir::cli
