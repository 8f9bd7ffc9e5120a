// The keys of the mission's alarms: what each alarm is about. Repeats of an
// open alarm share its key; keys with a suffix name the thing ("hidden
// cable 2 of view 1"). Every producer and reader uses these, never literals.
#pragma once

#include <string>

namespace nadir::alarm_key {

inline constexpr const char* kCaptureFailed = "capture-failed";
inline constexpr const char* kYawTimeout = "yaw-timeout";
inline constexpr const char* kNoSite = "no-site";
inline constexpr const char* kLowerTimeout = "lower-timeout";
inline constexpr const char* kRepositionTimeout = "reposition-timeout";
inline constexpr const char* kCameraLost = "camera-lost";
inline constexpr const char* kArchiveFailing = "archive-failing";
inline constexpr const char* kTrackLost = "track-lost";      // ROBOT LOST
inline constexpr const char* kHiddenCable = "hidden-cable";  // :view:cable
inline constexpr const char* kUnsafeMove = "unsafe-move";    // :cell (old) or :hazard
inline constexpr const char* kVehicleLink = "link";  // :what the link reported ("link:link lost")

// "prefix:a:b"
inline std::string with(const char* prefix, int a) {
  return std::string(prefix) + ":" + std::to_string(a);
}
inline std::string with(const char* prefix, int a, int b) {
  return with(prefix, a) + ":" + std::to_string(b);
}

// Whether `key` is `prefix` or `prefix:...`.
inline bool is(const std::string& key, const char* prefix) {
  const std::string p(prefix);
  return key == p ||
         (key.size() > p.size() && key.compare(0, p.size(), p) == 0 && key[p.size()] == ':');
}

// The link's loss, as its alarm key (cleared when the link is back).
inline constexpr const char* kVehicleLinkLost = "link:link lost";

// Alarms whose condition the mission keeps watching and clears when it goes
// away (alarm_cleared events); the others are latched findings (a hidden
// cable, a timeout) that an acknowledgement settles.
inline bool condition_watched(const std::string& key) {
  return is(key, kUnsafeMove) || key == kTrackLost || key == kCameraLost || key == kVehicleLinkLost;
}

}  // namespace nadir::alarm_key
