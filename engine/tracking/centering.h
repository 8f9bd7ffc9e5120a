// Centering: the horizontal correction (north/east, m) that keeps the robot
// under the UAV, calm by design -- spike rejection, low-pass, deadband, rate limit.
#pragma once

namespace nadir {

struct CenteringParams {
  // Offsets (after filtering) closer than this to the centre ask for no
  // correction: the thesis' 2 % offset errors at 2 m are ~0.05 m and a hover
  // wanders by ~0.1 m, so 0.15 m keeps the vehicle from chasing either.
  // Once a correction is under way it continues until the offset is back
  // under release_fraction x deadband (hysteresis: no chatter at the edge).
  double deadband_m = 0.15;
  double release_fraction = 0.5;
  // First-order low-pass on the offset (after a median of the last 3
  // samples, which removes any single outlier entirely).
  double filter_time_constant_s = 0.8;
  // The command moves towards the filtered offset by at most this per second.
  double max_rate_m_s = 0.3;
  // The command never exceeds this (per axis, m).
  double max_command_m = 2.0;
};

struct CenteringCommand {
  double north_m = 0.0, east_m = 0.0;                    // the correction to fly
  double filtered_north_m = 0.0, filtered_east_m = 0.0;  // the smoothed offset
  bool correcting = false;  // outside the deadband (or not yet back inside the release)
};

class CenteringController {
 public:
  explicit CenteringController(const CenteringParams& params = {});

  // One robot offset (level frame, robot relative to the UAV) at time_s.
  CenteringCommand update(double north_m, double east_m, double time_s);
  // No robot this frame: the command winds down to zero at the rate limit,
  // the filter keeps its state.
  CenteringCommand update_lost(double time_s);
  void reset();

  const CenteringParams& params() const { return params_; }
  const CenteringCommand& last() const { return last_; }

 private:
  CenteringCommand ramp_towards(double target_n, double target_e, double time_s);

  CenteringParams params_;
  CenteringCommand last_;
  double history_n_[3] = {}, history_e_[3] = {};
  int samples_ = 0;
  bool have_filter_ = false;
  double time_s_ = 0.0;
  bool have_time_ = false;
};

}  // namespace nadir
