// Hold, then an expanding square, one leg at a time.
#include "mission/robot_search.h"

#include <cmath>

#include "mission/text_format.h"

namespace nadir {

std::vector<WorldPoint> expanding_square(WorldPoint centre, double spacing_m, double radius_m) {
  std::vector<WorldPoint> points;
  if (!(spacing_m > 0) || !(radius_m > 0)) return points;
  // North, east, south, west, ...: leg lengths 1, 1, 2, 2, 3, 3, ... spacings.
  // A corner beyond the radius is pulled onto the circle rather than ending
  // the pattern there: ending at the first such corner left the diagonals
  // unsearched past 1.1 m (a robot driven 2 m north-east was never seen
  // again, tests/mission/test_sim_lost_robot.cpp). The pattern ends at the
  // first leg that lies wholly outside the circle.
  static const double kDe[] = {0, 1, 0, -1}, kDn[] = {1, 0, -1, 0};
  double e = 0, n = 0;
  for (int leg = 0; leg < 400; ++leg) {
    const double length = spacing_m * double(leg / 2 + 1);
    e += kDe[leg % 4] * length;
    n += kDn[leg % 4] * length;
    const double along_line_m = kDe[leg % 4] != 0 ? n : e;  // the coordinate the leg keeps
    if (std::abs(along_line_m) > radius_m + 1e-9) break;
    const double r = std::hypot(e, n), pull = r > radius_m ? radius_m / r : 1.0;
    points.push_back({centre.east_m + pull * e, centre.north_m + pull * n});
  }
  points.push_back(centre);
  return points;
}

RobotSearch::Action RobotSearch::start(double t_s, WorldPoint centre) {
  phase_ = ev::SearchPhase::Holding;
  centre_ = centre;
  waypoints_ = expanding_square(centre, config_.search_leg_spacing_m, config_.search_radius_m);
  leg_ = 0;
  move_sent_ = false;
  phase_started_s_ = t_s;
  Action a;
  a.event = ev::RobotSearch{ev::SearchPhase::Holding,
                            0,
                            int(waypoints_.size()),
                            centre.east_m,
                            centre.north_m,
                            centre.east_m,
                            centre.north_m};
  a.text = format("Holding over the robot's last fix (E %.2f N %.2f m); searching after %.0f s",
                  centre.east_m, centre.north_m, config_.search_after_s);
  return a;
}

RobotSearch::Action RobotSearch::leg_action(int leg, const std::string& text) {
  const WorldPoint& p = waypoints_[std::size_t(leg - 1)];
  Action a;
  a.event = ev::RobotSearch{ev::SearchPhase::Leg,
                            leg,
                            int(waypoints_.size()),
                            centre_.east_m,
                            centre_.north_m,
                            p.east_m,
                            p.north_m};
  a.text = text;
  return a;
}

RobotSearch::Action RobotSearch::update(double t_s, const VehiclePoseRecord& uav,
                                        bool link_usable) {
  Action a;
  if (phase_ != ev::SearchPhase::Holding && phase_ != ev::SearchPhase::Leg) return a;
  if (phase_ == ev::SearchPhase::Holding && move_sent_ &&
      t_s - phase_started_s_ >= config_.search_after_s) {
    phase_ = ev::SearchPhase::Leg;
    leg_ = 1;
    move_sent_ = false;
    const WorldPoint& p = waypoints_.front();
    a = leg_action(1, format("Searching for the robot: leg 1 of %.0f, to E %.2f N %.2f m",
                             double(waypoints_.size()), p.east_m, p.north_m));
  } else if (phase_ == ev::SearchPhase::Leg && move_sent_) {
    const WorldPoint& p = waypoints_[std::size_t(leg_ - 1)];
    const bool arrived =
        std::hypot(uav.east_m - p.east_m, uav.north_m - p.north_m) <= config_.search_arrival_m;
    if (!arrived && t_s - phase_started_s_ < config_.search_leg_timeout_s) return a;
    if (std::size_t(leg_) == waypoints_.size()) {
      phase_ = ev::SearchPhase::Exhausted;
      a.event = ev::RobotSearch{ev::SearchPhase::Exhausted,
                                leg_,
                                int(waypoints_.size()),
                                centre_.east_m,
                                centre_.north_m,
                                centre_.east_m,
                                centre_.north_m};
      a.text = format(
          "Search flown within %.1f m of the last fix without finding the robot; holding over "
          "the last fix (the operator takes over)",
          config_.search_radius_m);
      return a;
    }
    ++leg_;
    move_sent_ = false;
    const WorldPoint& q = waypoints_[std::size_t(leg_ - 1)];
    a = leg_action(leg_, format("Searching for the robot: leg %.0f of %.0f, to E %.2f N %.2f m",
                                double(leg_), double(waypoints_.size()), q.east_m, q.north_m));
  }
  // The current target (the last fix while holding), once the link takes it.
  if (!move_sent_ && link_usable) {
    move_sent_ = true;
    a.move = true;
    a.target = leg_ == 0 ? centre_ : waypoints_[std::size_t(leg_ - 1)];
    if (phase_ == ev::SearchPhase::Leg) phase_started_s_ = t_s;
  }
  return a;
}

RobotSearch::Action RobotSearch::stop(const std::string& why) {
  Action a;
  if (!active()) return a;
  phase_ = ev::SearchPhase::Ended;
  a.event = ev::RobotSearch{
      ev::SearchPhase::Ended, leg_,           int(waypoints_.size()), centre_.east_m,
      centre_.north_m,        centre_.east_m, centre_.north_m};
  a.text = why;
  return a;
}

}  // namespace nadir
