// Family lookup by name over the AprilTag library's constructors.
#include "engine/tracking/tag_family.h"

#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

#include <array>

#include "engine/tracking/apriltag_family_handle.h"

namespace nadir {
namespace {

struct FamilyEntry {
  const char* name;
  apriltag_family_t* (*create)();
  detail::FamilyDestroy destroy;
};

const std::array<FamilyEntry, 9>& family_table() {
  static const std::array<FamilyEntry, 9> table = {{
      {"tag36h11", tag36h11_create, tag36h11_destroy},
      {"tag36h10", tag36h10_create, tag36h10_destroy},
      {"tag25h9", tag25h9_create, tag25h9_destroy},
      {"tag16h5", tag16h5_create, tag16h5_destroy},
      {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
      {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
      {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
      {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
      {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
  }};
  return table;
}

std::string known_names() {
  std::string names;
  for (const FamilyEntry& e : family_table())
    names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

}  // namespace

namespace detail {

Expected<FamilyHandle> create_family(const std::string& name) {
  for (const FamilyEntry& e : family_table()) {
    if (name != e.name) continue;
    FamilyHandle handle(e.create(), FamilyDeleter{e.destroy});
    if (!handle)
      return Error{"tag family '" + name + "': the AprilTag library could not create it"};
    return handle;
  }
  return Error{"unknown tag family '" + name + "'; known: " + known_names()};
}

}  // namespace detail

const std::vector<std::string>& tag_family_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const FamilyEntry& e : family_table()) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

Expected<TagFamilyInfo> tag_family_info(const std::string& name) {
  auto family = detail::create_family(name);
  if (!family) return family.error();
  const apriltag_family_t& f = **family;
  return TagFamilyInfo{name,
                       f.total_width,
                       f.width_at_border,
                       f.reversed_border,
                       static_cast<int>(f.ncodes),
                       static_cast<int>(f.h)};
}

}  // namespace nadir
