// Scene JSON: parsing with errors that name the file and the field, writing
// back, and drawing the seeded random cables.
#include "engine/sim/scene.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "engine/common/file_bytes.h"
#include "engine/sim/asset_dir.h"

namespace nadir::sim {
namespace {

using nlohmann::json;

struct ParseFail {
  std::string message;
};

// Reads one JSON object, remembering its path for messages and rejecting
// keys nobody read (typos).
class Obj {
 public:
  Obj(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail("", "expected an object");
  }
  ~Obj() = default;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ParseFail{at(key) + ": " + what};
  }
  std::string at(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(top level)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  const json* find(const std::string& key) {
    seen_.insert(key);
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  void num(const std::string& key, double& out) {
    if (const json* v = find(key)) {
      if (!v->is_number()) fail(key, "expected a number");
      out = v->get<double>();
      if (!std::isfinite(out)) fail(key, "expected a finite number");
    }
  }
  void positive(const std::string& key, double& out) {
    num(key, out);
    if (!(out > 0)) fail(key, "must be positive");
  }
  void non_negative(const std::string& key, double& out) {
    num(key, out);
    if (!(out >= 0)) fail(key, "must not be negative");
  }
  template <typename Int>
  void integer(const std::string& key, Int& out, long long lo, long long hi) {
    if (const json* v = find(key)) {
      if (!v->is_number_integer()) fail(key, "expected an integer");
      const long long x = v->get<long long>();
      if (x < lo || x > hi)
        fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
      out = Int(x);
    }
  }
  void boolean(const std::string& key, bool& out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) fail(key, "expected true or false");
      out = v->get<bool>();
    }
  }
  void string(const std::string& key, std::string& out) {
    if (const json* v = find(key)) {
      if (!v->is_string()) fail(key, "expected a string");
      out = v->get<std::string>();
    }
  }
  template <typename Vec>
  void vec(const std::string& key, Vec& out) {
    if (const json* v = find(key)) {
      const int n = int(out.size());
      if (!v->is_array() || int(v->size()) != n)
        fail(key, "expected an array of " + std::to_string(n) + " numbers");
      for (int k = 0; k < n; ++k) {
        if (!(*v)[size_t(k)].is_number())
          fail(key + "[" + std::to_string(k) + "]", "expected a number");
        out[k] = typename Vec::Scalar((*v)[size_t(k)].get<double>());
      }
    }
  }
  template <typename T, typename F>
  void list(const std::string& key, std::vector<T>& out, F&& parse_one) {
    if (const json* v = find(key)) {
      if (!v->is_array()) fail(key, "expected an array");
      out.clear();
      for (size_t k = 0; k < v->size(); ++k) {
        T item;
        Obj o((*v)[k], at(key) + "[" + std::to_string(k) + "]");
        parse_one(o, item);
        o.done();
        out.push_back(item);
      }
    }
  }
  template <typename F>
  void child(const std::string& key, F&& parse) {
    if (const json* v = find(key)) {
      Obj o(*v, at(key));
      parse(o);
      o.done();
    }
  }
  void done() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) fail(it.key(), "unknown key");
  }

 private:
  const json& j_;
  std::string path_;
  std::set<std::string> seen_;
};

const char* state_name(RobotState s) {
  switch (s) {
    case RobotState::kStowed:
      return "stowed";
    case RobotState::kHanging:
      return "hanging";
    case RobotState::kOnGround:
      return "ground";
  }
  return "stowed";
}

json vec_json(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }
json vec_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec_json(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }

void parse_uav(Obj& o, UavSpec& u) {
  o.vec("position_m", u.position_m);
  o.positive("altitude_m", u.altitude_m);
  o.num("yaw_deg", u.yaw_deg);
  o.positive("max_yaw_rate_deg_s", u.max_yaw_rate_deg_s);
  o.positive("yaw_accel_deg_s2", u.yaw_accel_deg_s2);
  o.positive("max_speed_m_s", u.max_speed_m_s);
  o.boolean("sway_enabled", u.sway_enabled);
  o.non_negative("sway_amplitude_deg", u.sway_amplitude_deg);
  o.positive("sway_period_s", u.sway_period_s);
  o.boolean("vibration_enabled", u.vibration_enabled);
  o.non_negative("vibration_amplitude_deg", u.vibration_amplitude_deg);
  o.positive("vibration_frequency_hz", u.vibration_frequency_hz);
  o.non_negative("tether_m", u.tether_m);
  o.positive("winch_speed_m_s", u.winch_speed_m_s);
  o.boolean("swing_enabled", u.swing_enabled);
  o.non_negative("swing_amplitude_deg", u.swing_amplitude_deg);
}

void parse_terrain(Obj& t, TerrainSpec& ts) {
  t.vec("size_m", ts.size_m);
  if (!(ts.size_m.minCoeff() > 0) || ts.size_m.maxCoeff() > 40)
    t.fail("size_m", "must be in (0, 40] metres");
  t.positive("cell_m", ts.cell_m);
  t.positive("texel_m", ts.texel_m);
  if (ts.cell_m < 0.002) t.fail("cell_m", "must be at least 0.002");
  if (ts.texel_m < 0.001) t.fail("texel_m", "must be at least 0.001");
  if (ts.size_m.maxCoeff() / ts.texel_m > 8000) t.fail("texel_m", "too fine for size_m");
  if (ts.size_m.maxCoeff() / ts.cell_m > 4000) t.fail("cell_m", "too fine for size_m");
  t.non_negative("noise_amplitude_m", ts.noise_amplitude_m);
  t.list("ditches", ts.ditches, [](Obj& e, DitchSpec& d) {
    e.vec("from_m", d.from_m);
    e.vec("to_m", d.to_m);
    e.positive("width_m", d.width_m);
    e.num("depth_m", d.depth_m);
  });
  t.list("mounds", ts.mounds, [](Obj& e, MoundSpec& m) {
    e.vec("center_m", m.center_m);
    e.positive("radius_m", m.radius_m);
    e.num("height_m", m.height_m);
  });
  t.list("blocks", ts.blocks, [](Obj& e, BlockSpec& b) {
    e.vec("center_m", b.center_m);
    e.vec("size_m", b.size_m);
    if (!(b.size_m.minCoeff() > 0)) e.fail("size_m", "must be positive");
    e.num("yaw_deg", b.yaw_deg);
  });
  t.list("pallets", ts.pallets, [](Obj& e, PalletSpec& p) {
    e.vec("center_m", p.center_m);
    e.vec("size_m", p.size_m);
    if (!(p.size_m.minCoeff() > 0)) e.fail("size_m", "must be positive");
    e.positive("height_m", p.height_m);
    e.num("yaw_deg", p.yaw_deg);
  });
  t.list("slopes", ts.slopes, [](Obj& e, SlopeSpec& sl) {
    e.vec("center_m", sl.center_m);
    e.vec("size_m", sl.size_m);
    if (!(sl.size_m.minCoeff() > 0)) e.fail("size_m", "must be positive");
    e.num("uphill_bearing_deg", sl.uphill_bearing_deg);
    e.num("angle_deg", sl.angle_deg);
    if (std::abs(sl.angle_deg) >= 60) e.fail("angle_deg", "must be within +-60");
  });
}

void parse_cable(Obj& e, CableSpec& c, double uav_yaw_deg) {
  e.vec("center_m", c.center_m);
  if (e.find("bearing_deg") && e.find("image_orientation_deg"))
    e.fail("image_orientation_deg", "give bearing_deg or image_orientation_deg, not both");
  e.num("bearing_deg", c.bearing_deg);
  if (e.find("image_orientation_deg")) {
    double orientation = 0;
    e.num("image_orientation_deg", orientation);
    c.bearing_deg = bearing_of_orientation_deg(orientation, uav_yaw_deg);
  }
  e.non_negative("height_m", c.height_m);
  e.non_negative("sag_m", c.sag_m);
  e.positive("length_m", c.length_m);
  e.positive("diameter_m", c.diameter_m);
  e.vec("albedo", c.albedo);
}

void parse_random_cables(Obj& r, std::optional<RandomCablesSpec>& out) {
  RandomCablesSpec rc;
  r.integer("count_min", rc.count_min, 0, 16);
  r.integer("count_max", rc.count_max, 0, 16);
  if (rc.count_max < rc.count_min) r.fail("count_max", "must be >= count_min");
  r.vec("cross_center_m", rc.cross_center_m);
  r.non_negative("cross_radius_m", rc.cross_radius_m);
  r.non_negative("spread_radius_m", rc.spread_radius_m);
  r.non_negative("height_min_m", rc.height_min_m);
  r.non_negative("height_max_m", rc.height_max_m);
  if (rc.height_max_m < rc.height_min_m) r.fail("height_max_m", "must be >= height_min_m");
  r.non_negative("sag_min_m", rc.sag_min_m);
  r.non_negative("sag_max_m", rc.sag_max_m);
  if (rc.sag_max_m < rc.sag_min_m) r.fail("sag_max_m", "must be >= sag_min_m");
  r.num("ground_probability", rc.ground_probability);
  out = rc;
}

void parse_robot(Obj& r, SceneSpec& s) {
  r.vec("size_m", s.robot.size_m);
  if (!(s.robot.size_m.minCoeff() > 0)) r.fail("size_m", "must be positive");
  r.string("tag_family", s.robot.tag_family);
  r.integer("tag_id", s.robot.tag_id, 0, 100000);
  r.positive("tag_size_m", s.robot.tag_size_m);
  std::string state = state_name(s.robot_placement.state);
  r.string("state", state);
  if (state == "stowed")
    s.robot_placement.state = RobotState::kStowed;
  else if (state == "hanging")
    s.robot_placement.state = RobotState::kHanging;
  else if (state == "ground")
    s.robot_placement.state = RobotState::kOnGround;
  else
    r.fail("state", "expected \"stowed\", \"hanging\" or \"ground\"");
  r.vec("position_m", s.robot_placement.position_m);
  r.num("heading_deg", s.robot_placement.heading_deg);
}

void parse_lighting(Obj& l, LightingSpec& light) {
  l.num("sun_azimuth_deg", light.sun_azimuth_deg);
  l.num("sun_elevation_deg", light.sun_elevation_deg);
  if (light.sun_elevation_deg <= 0 || light.sun_elevation_deg > 90)
    l.fail("sun_elevation_deg", "must be in (0, 90]");
  l.non_negative("ambient", light.ambient);
  l.non_negative("diffuse", light.diffuse);
  l.positive("gain", light.gain);
  l.boolean("shadows", light.shadows);
  l.non_negative("noise_sigma_dn", light.noise_sigma_dn);
}

SceneSpec parse_root(const json& root) {
  SceneSpec s;
  Obj o(root, "");
  o.string("name", s.name);
  o.integer("seed", s.seed, 0, 0xFFFFFFFFll);
  o.child("uav", [&](Obj& u) { parse_uav(u, s.uav); });
  o.child("terrain", [&](Obj& t) { parse_terrain(t, s.terrain); });
  const double yaw = s.uav.yaw_deg;
  o.list("cables", s.cables, [yaw](Obj& e, CableSpec& c) { parse_cable(e, c, yaw); });
  o.child("random_cables", [&](Obj& r) { parse_random_cables(r, s.random_cables); });
  o.child("robot", [&](Obj& r) { parse_robot(r, s); });
  o.child("stereo", [&](Obj& c) {
    c.integer("width_px", s.stereo.width_px, 16, 8192);
    c.integer("height_px", s.stereo.height_px, 16, 8192);
    c.positive("hfov_deg", s.stereo.hfov_deg);
    if (s.stereo.hfov_deg >= 170) c.fail("hfov_deg", "must be below 170");
    c.positive("baseline_m", s.stereo.baseline_m);
  });
  o.child("nadir", [&](Obj& c) {
    c.integer("width_px", s.nadir.width_px, 16, 8192);
    c.integer("height_px", s.nadir.height_px, 16, 8192);
    c.positive("hfov_deg", s.nadir.hfov_deg);
    if (s.nadir.hfov_deg >= 170) c.fail("hfov_deg", "must be below 170");
    c.non_negative("exposure_ms", s.nadir.exposure_ms);
    c.integer("blur_samples", s.nadir.blur_samples, 1, 32);
  });
  o.child("lighting", [&](Obj& l) { parse_lighting(l, s.lighting); });
  o.done();
  return s;
}

}  // namespace

Expected<SceneSpec> parse_scene(const std::string& json_text, const std::string& where) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    if (const auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != what.npos)
      what = what.substr(p + 2);
    return Error{where + ": " + what};
  }
  try {
    return parse_root(root);
  } catch (const ParseFail& f) {
    return Error{where + ": " + f.message};
  } catch (const json::exception& e) {
    return Error{where + ": " + e.what()};
  }
}

Expected<SceneSpec> load_scene(const std::string& name_or_path) {
  std::string path = name_or_path;
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".json") == 0);
  if (!is_path) {
    const std::string assets = nadir_asset_dir();
    if (assets.empty())
      return Error{"scene '" + name_or_path + "': no assets directory found (set NADIR_ASSET_DIR)"};
    path = assets + "/scenes/" + name_or_path + ".json";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
      return Error{"scene '" + name_or_path + "': unknown scene (no " + path + ")"};
  }
  Expected<std::string> text = read_file_bytes(path, 16u << 20);
  if (!text) return text.error();
  return parse_scene(*text, path);
}

json scene_to_json(const SceneSpec& s) {
  json j;
  j["name"] = s.name;
  j["seed"] = s.seed;
  const TerrainSpec& t = s.terrain;
  json terrain{{"size_m", vec_json(t.size_m)},
               {"cell_m", t.cell_m},
               {"texel_m", t.texel_m},
               {"noise_amplitude_m", t.noise_amplitude_m}};
  terrain["ditches"] = json::array();
  for (const DitchSpec& d : t.ditches)
    terrain["ditches"].push_back({{"from_m", vec_json(d.from_m)},
                                  {"to_m", vec_json(d.to_m)},
                                  {"width_m", d.width_m},
                                  {"depth_m", d.depth_m}});
  terrain["mounds"] = json::array();
  for (const MoundSpec& m : t.mounds)
    terrain["mounds"].push_back(
        {{"center_m", vec_json(m.center_m)}, {"radius_m", m.radius_m}, {"height_m", m.height_m}});
  terrain["blocks"] = json::array();
  for (const BlockSpec& b : t.blocks)
    terrain["blocks"].push_back({{"center_m", vec_json(b.center_m)},
                                 {"size_m", vec_json(b.size_m)},
                                 {"yaw_deg", b.yaw_deg}});
  terrain["pallets"] = json::array();
  for (const PalletSpec& p : t.pallets)
    terrain["pallets"].push_back({{"center_m", vec_json(p.center_m)},
                                  {"size_m", vec_json(p.size_m)},
                                  {"height_m", p.height_m},
                                  {"yaw_deg", p.yaw_deg}});
  terrain["slopes"] = json::array();
  for (const SlopeSpec& sl : t.slopes)
    terrain["slopes"].push_back({{"center_m", vec_json(sl.center_m)},
                                 {"size_m", vec_json(sl.size_m)},
                                 {"uphill_bearing_deg", sl.uphill_bearing_deg},
                                 {"angle_deg", sl.angle_deg}});
  j["terrain"] = terrain;
  j["cables"] = json::array();
  for (const CableSpec& c : s.cables)
    j["cables"].push_back({{"center_m", vec_json(c.center_m)},
                           {"bearing_deg", c.bearing_deg},
                           {"height_m", c.height_m},
                           {"sag_m", c.sag_m},
                           {"length_m", c.length_m},
                           {"diameter_m", c.diameter_m},
                           {"albedo", vec_json(c.albedo)}});
  if (s.random_cables) {
    const RandomCablesSpec& r = *s.random_cables;
    j["random_cables"] = {{"count_min", r.count_min},
                          {"count_max", r.count_max},
                          {"cross_center_m", vec_json(r.cross_center_m)},
                          {"cross_radius_m", r.cross_radius_m},
                          {"spread_radius_m", r.spread_radius_m},
                          {"height_min_m", r.height_min_m},
                          {"height_max_m", r.height_max_m},
                          {"sag_min_m", r.sag_min_m},
                          {"sag_max_m", r.sag_max_m},
                          {"ground_probability", r.ground_probability}};
  }
  j["robot"] = {{"size_m", vec_json(s.robot.size_m)},
                {"tag_family", s.robot.tag_family},
                {"tag_id", s.robot.tag_id},
                {"tag_size_m", s.robot.tag_size_m},
                {"state", state_name(s.robot_placement.state)},
                {"position_m", vec_json(s.robot_placement.position_m)},
                {"heading_deg", s.robot_placement.heading_deg}};
  const UavSpec& u = s.uav;
  j["uav"] = {{"position_m", vec_json(u.position_m)},
              {"altitude_m", u.altitude_m},
              {"yaw_deg", u.yaw_deg},
              {"max_yaw_rate_deg_s", u.max_yaw_rate_deg_s},
              {"yaw_accel_deg_s2", u.yaw_accel_deg_s2},
              {"max_speed_m_s", u.max_speed_m_s},
              {"sway_enabled", u.sway_enabled},
              {"sway_amplitude_deg", u.sway_amplitude_deg},
              {"sway_period_s", u.sway_period_s},
              {"vibration_enabled", u.vibration_enabled},
              {"vibration_amplitude_deg", u.vibration_amplitude_deg},
              {"vibration_frequency_hz", u.vibration_frequency_hz},
              {"tether_m", u.tether_m},
              {"winch_speed_m_s", u.winch_speed_m_s},
              {"swing_enabled", u.swing_enabled},
              {"swing_amplitude_deg", u.swing_amplitude_deg}};
  j["stereo"] = {{"width_px", s.stereo.width_px},
                 {"height_px", s.stereo.height_px},
                 {"hfov_deg", s.stereo.hfov_deg},
                 {"baseline_m", s.stereo.baseline_m}};
  j["nadir"] = {{"width_px", s.nadir.width_px},
                {"height_px", s.nadir.height_px},
                {"hfov_deg", s.nadir.hfov_deg},
                {"exposure_ms", s.nadir.exposure_ms},
                {"blur_samples", s.nadir.blur_samples}};
  const LightingSpec& l = s.lighting;
  j["lighting"] = {{"sun_azimuth_deg", l.sun_azimuth_deg},
                   {"sun_elevation_deg", l.sun_elevation_deg},
                   {"ambient", l.ambient},
                   {"diffuse", l.diffuse},
                   {"gain", l.gain},
                   {"shadows", l.shadows},
                   {"noise_sigma_dn", l.noise_sigma_dn}};
  return j;
}

SceneSpec resolve_scene(const SceneSpec& spec) {
  SceneSpec s = spec;
  if (!s.random_cables) return s;
  const RandomCablesSpec r = *s.random_cables;
  s.random_cables.reset();
  std::mt19937 rng(spec.seed * 7919u + 101u);
  auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto in_disc = [&](const Eigen::Vector2d& c, double radius) {
    const double rr = radius * std::sqrt(uni(0, 1)), a = uni(0, 2 * M_PI);
    return Eigen::Vector2d(c + rr * Eigen::Vector2d(std::cos(a), std::sin(a)));
  };
  const int count = std::uniform_int_distribution<int>(r.count_min, r.count_max)(rng);
  for (int k = 0; k < count; ++k) {
    CableSpec c;
    c.center_m = k == 0 ? in_disc(r.cross_center_m, r.cross_radius_m)
                        : in_disc(s.uav.position_m, r.spread_radius_m);
    c.bearing_deg = uni(0, 180);
    c.height_m = uni(r.height_min_m, r.height_max_m);
    c.sag_m = uni(r.sag_min_m, r.sag_max_m);
    if (k > 0 && uni(0, 1) < r.ground_probability) c.height_m = 0;
    s.cables.push_back(c);
  }
  return s;
}

}  // namespace nadir::sim
