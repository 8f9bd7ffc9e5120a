// Internal to engine/tracking (not a public header): owns one AprilTag family
// object created by name, for the detector and the tag renderer.
#pragma once

#include <apriltag/apriltag.h>

#include <memory>
#include <string>

#include "engine/common/expected.h"

namespace nadir::detail {

using FamilyDestroy = void (*)(apriltag_family_t*);

struct FamilyDeleter {
  FamilyDestroy destroy = nullptr;
  void operator()(apriltag_family_t* family) const {
    if (family && destroy) destroy(family);
  }
};

using FamilyHandle = std::unique_ptr<apriltag_family_t, FamilyDeleter>;

Expected<FamilyHandle> create_family(const std::string& name);

}  // namespace nadir::detail
