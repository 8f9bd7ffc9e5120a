// AprilTag families Nadir knows by name, and their geometry: how many cells
// the printed tag has and how many lie between the detection corners.
#pragma once

#include <string>
#include <vector>

#include "engine/common/expected.h"

namespace nadir {

struct TagFamilyInfo {
  std::string name;        // "tag36h11"
  int total_width_cells;   // the whole bitmap, including the outer white ring if any
  int border_width_cells;  // cells between the detection corners ("tagsize" edge)
  bool reversed_border;    // true when the detection square is inside the data ring
  int code_count;          // number of ids
  int min_hamming;         // minimum distance between codes
  // Printed outer edge / detection edge: 10/8 for tag36h11, 9/5 for
  // tagStandard41h12. Measuring a tag at its outer edge and calling that the
  // tag size scales every range by this factor.
  double outer_to_detection_ratio() const {
    return static_cast<double>(total_width_cells) / border_width_cells;
  }
};

// The families of the AprilTag library (tag36h11, tag36h10, tag25h9, tag16h5,
// tagStandard41h12, tagStandard52h13, tagCircle21h7, tagCircle49h12,
// tagCustom48h12).
const std::vector<std::string>& tag_family_names();

// Error for an unknown name ("unknown tag family 'tag99'; known: ...").
Expected<TagFamilyInfo> tag_family_info(const std::string& name);

}  // namespace nadir
