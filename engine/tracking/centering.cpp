// Centering controller: median-of-3, exponential low-pass, deadband with
// hysteresis, then a rate- and magnitude-limited command.
#include "engine/tracking/centering.h"

#include <algorithm>
#include <cmath>

namespace nadir {
namespace {

double median3(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

}  // namespace

CenteringController::CenteringController(const CenteringParams& params) : params_(params) {}

void CenteringController::reset() { *this = CenteringController(params_); }

CenteringCommand CenteringController::update(double north_m, double east_m, double time_s) {
  if (!std::isfinite(north_m) || !std::isfinite(east_m)) return update_lost(time_s);
  history_n_[samples_ % 3] = north_m;
  history_e_[samples_ % 3] = east_m;
  ++samples_;
  // Until three samples exist the median is the latest of them that is
  // nearest zero: a first outlier cannot start a correction either.
  double n = north_m, e = east_m;
  if (samples_ >= 3) {
    n = median3(history_n_[0], history_n_[1], history_n_[2]);
    e = median3(history_e_[0], history_e_[1], history_e_[2]);
  } else if (samples_ == 2) {
    n = std::abs(history_n_[0]) < std::abs(history_n_[1]) ? history_n_[0] : history_n_[1];
    e = std::abs(history_e_[0]) < std::abs(history_e_[1]) ? history_e_[0] : history_e_[1];
  } else {
    n = e = 0.0;
  }
  const double dt = have_time_ ? std::max(0.0, time_s - time_s_) : 0.0;
  if (!have_filter_) {
    last_.filtered_north_m = n;
    last_.filtered_east_m = e;
    have_filter_ = true;
  } else {
    const double tau = std::max(1e-6, params_.filter_time_constant_s);
    const double a = dt / (tau + dt);
    last_.filtered_north_m += a * (n - last_.filtered_north_m);
    last_.filtered_east_m += a * (e - last_.filtered_east_m);
  }
  const double off = std::hypot(last_.filtered_north_m, last_.filtered_east_m);
  if (off > params_.deadband_m)
    last_.correcting = true;
  else if (off < params_.deadband_m * params_.release_fraction)
    last_.correcting = false;
  return last_.correcting ? ramp_towards(last_.filtered_north_m, last_.filtered_east_m, time_s)
                          : ramp_towards(0.0, 0.0, time_s);
}

CenteringCommand CenteringController::update_lost(double time_s) {
  last_.correcting = false;
  return ramp_towards(0.0, 0.0, time_s);
}

CenteringCommand CenteringController::ramp_towards(double target_n, double target_e,
                                                   double time_s) {
  const double dt = have_time_ ? std::max(0.0, time_s - time_s_) : 0.0;
  time_s_ = time_s;
  have_time_ = true;
  const double lim = params_.max_command_m;
  target_n = std::clamp(target_n, -lim, lim);
  target_e = std::clamp(target_e, -lim, lim);
  const double dn = target_n - last_.north_m, de = target_e - last_.east_m;
  const double step = std::hypot(dn, de), max_step = params_.max_rate_m_s * dt;
  const double k = step > max_step ? max_step / step : 1.0;
  last_.north_m += k * dn;
  last_.east_m += k * de;
  return last_;
}

}  // namespace nadir
