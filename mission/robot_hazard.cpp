// Hazard wording: which unsafe move matters most, and where it is.
#include "mission/robot_hazard.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/common/angles.h"
#include "mission/robot_cell.h"

namespace nadir {
namespace {

// Worst first: the order an operator must act on them.
enum class Hazard { DropOff, Unacceptable, SlopeChange, Edge };

struct Found {
  Hazard hazard;
  double bearing_deg;  // of the move, from the robot
};

const char* hazard_noun(Hazard h) {
  switch (h) {
    case Hazard::DropOff:
      return "drop-off";
    case Hazard::Unacceptable:
      return "unacceptable terrain";
    case Hazard::SlopeChange:
      return "sharp change of slope";
    case Hazard::Edge:
      return "edge of the analysed area";
  }
  return "hazard";
}

// "Robot entering unacceptable terrain ahead": the robot is moving into it.
std::string ahead_sentence(Hazard h) {
  switch (h) {
    case Hazard::DropOff:
      return "Robot heading for a drop-off ahead";
    case Hazard::Unacceptable:
      return "Robot entering unacceptable terrain ahead";
    case Hazard::SlopeChange:
      return "Robot heading for a sharp change of slope ahead";
    case Hazard::Edge:
      return "Robot leaving the analysed area ahead";
  }
  return "Robot near a hazard ahead";
}

std::string compass_point(double bearing_deg) {
  static const char* const kPoints[] = {"north", "north-east", "east", "south-east",
                                        "south", "south-west", "west", "north-west"};
  const double b = std::fmod(std::fmod(bearing_deg, 360.0) + 360.0 + 22.5, 360.0);
  return kPoints[int(b / 45.0) % 8];
}

// Where the hazard is from the robot: relative to its travel when known.
std::string where(double bearing_deg, std::optional<double> heading_deg) {
  if (!heading_deg) return "to the " + compass_point(bearing_deg) + " of the robot";
  const double rel = wrap_heading_deg(bearing_deg - *heading_deg);
  if (std::abs(rel) <= 45) return "ahead of the robot";
  if (std::abs(rel) >= 135) return "behind the robot";
  return rel > 0 ? "to the right of the robot" : "to the left of the robot";
}

bool has_dropoff(const Traversability& t, int a, int b) {
  const int lo = std::min(a, b), hi = std::max(a, b);
  return std::any_of(t.dropoffs.begin(), t.dropoffs.end(),
                     [&](const DropOff& d) { return d.cell_a == lo && d.cell_b == hi; });
}

std::vector<Found> unsafe_moves(const CaptureOutcome& capture, int row, int col) {
  const PlaneGrid& g = capture.analysis.grid;
  const Traversability& t = capture.analysis.traversability;
  const int i = row * g.cols + col;
  const SafeMoves& safe = t.safe[std::size_t(i)];
  // Grid directions on the ground: columns run along the camera's x (the
  // vehicle's right), rows along its y (towards the tail).
  const CaptureGroundFrame f = capture_ground_frame(capture);
  const auto bearing = [](double e, double n) { return std::atan2(e, n) * 180 / std::numbers::pi; };
  struct Move {
    bool ok;
    int dr, dc;
    double bearing_deg;
  };
  const Move moves[] = {{safe.right, 0, 1, bearing(f.right_e, f.right_n)},
                        {safe.down, 1, 0, bearing(-f.fwd_e, -f.fwd_n)},
                        {safe.left, 0, -1, bearing(-f.right_e, -f.right_n)},
                        {safe.up, -1, 0, bearing(f.fwd_e, f.fwd_n)}};
  std::vector<Found> found;
  for (const Move& m : moves) {
    if (m.ok) continue;
    const int r = row + m.dr, c = col + m.dc, j = r * g.cols + c;
    Hazard h = Hazard::SlopeChange;
    if (r < 0 || c < 0 || r >= g.rows || c >= g.cols)
      h = Hazard::Edge;
    else if (!t.acceptable[std::size_t(j)])
      h = Hazard::Unacceptable;
    else if (has_dropoff(t, i, j))
      h = Hazard::DropOff;
    found.push_back({h, m.bearing_deg});
  }
  return found;
}

}  // namespace

std::string robot_hazard_text(const CaptureOutcome& capture, int row, int col,
                              std::optional<double> heading_deg) {
  const PlaneGrid& g = capture.analysis.grid;
  if (row < 0 || col < 0 || row >= g.rows || col >= g.cols)
    return "Robot outside the analysed area";
  if (!capture.analysis.traversability.acceptable[std::size_t(row * g.cols + col)])
    return "Robot on unacceptable terrain";
  std::vector<Found> found = unsafe_moves(capture, row, col);
  if (found.empty()) return "";
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& a, const Found& b) { return a.hazard < b.hazard; });
  std::string text;
  const auto ahead = std::find_if(found.begin(), found.end(), [&](const Found& f) {
    return heading_deg && std::abs(wrap_heading_deg(f.bearing_deg - *heading_deg)) <= 45;
  });
  if (ahead != found.end()) {
    text = ahead_sentence(ahead->hazard);
  } else {
    text = hazard_noun(found.front().hazard);
    text[0] = char(std::toupper(static_cast<unsigned char>(text[0])));
    text += " " + where(found.front().bearing_deg, heading_deg);
  }
  if (found.size() > 1) text += " (+" + std::to_string(found.size() - 1) + " more)";
  return text;
}

}  // namespace nadir
