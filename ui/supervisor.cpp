// Archive reads run on workers with their own readers; the frame only polls.
#include "ui/supervisor.h"

#include <GLFW/glfw3.h>

#include <chrono>

#include "db/archive_reader.h"
#include "db/mission_loader.h"

namespace nadir::ui {
namespace {

template <class T>
bool ready(const std::future<T>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

Supervisor::Supervisor(SupervisorSetup setup) : setup_(std::move(setup)) {
  listing_ = std::async(std::launch::async, [path = setup_.archive_path] {
    Listed out;
    auto reader = ArchiveReader::open(path);
    if (!reader) return Listed{{}, reader.error().message};
    auto missions = reader->list_missions();
    if (!missions) return Listed{{}, missions.error().message};
    out.missions = std::move(*missions);
    return out;
  });
  status_ = "Reading the archive...";
  if (setup_.mission_id) open_mission(*setup_.mission_id);
}

Supervisor::~Supervisor() = default;

void Supervisor::open_mission(std::int64_t id) {
  status_ = "Loading mission " + std::to_string(id) + " (re-analysing its captures)...";
  loading_ = std::async(std::launch::async, [path = setup_.archive_path, id] {
    Loaded out;
    auto reader = ArchiveReader::open(path);
    if (!reader) return Loaded{nullptr, reader.error().message};
    auto mission = load_recorded_mission(*reader, id);
    if (!mission) return Loaded{nullptr, mission.error().message};
    out.player = std::make_unique<ReplayPlayer>(ReplayTimeline(std::move(*mission)));
    return out;
  });
}

void Supervisor::poll_workers() {
  if (ready(listing_)) {
    Listed listed = listing_.get();
    missions_ = std::move(listed.missions);
    status_ = listed.error.empty() ? (missions_.empty() ? "The archive holds no mission yet." : "")
                                   : listed.error;
  }
  if (ready(loading_)) {
    Loaded loaded = loading_.get();
    if (!loaded.player) {
      status_ = "Cannot replay: " + loaded.error;
      return;
    }
    status_.clear();
    player_ = std::move(loaded.player);
    player_->set_time(setup_.start_at_s);
    console_ =
        std::make_unique<Console>(*player_, ConsoleSetup{setup_.archive_path, {}, player_.get()});
  }
}

void Supervisor::frame(double now_s, std::span<const Console::KeyPress> keys) {
  fps_.frame(now_s);
  poll_workers();
  if (console_) {
    console_->frame(now_s, keys);
    if (console_->back_to_list_requested()) {
      console_.reset();
      player_.reset();
    }
    return;
  }
  bool enter = false;
  for (const Console::KeyPress& k : keys) {
    if (k.key == GLFW_KEY_Q && (k.mods & GLFW_MOD_CONTROL)) quit_ = true;
    enter |= k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER;
  }
  if (auto id = list_.draw(setup_.archive_path, missions_, status_, enter); id && !loading_.valid())
    open_mission(*id);
}

bool Supervisor::quit_requested() const {
  return quit_ || (console_ && console_->quit_requested());
}

std::string Supervisor::window_title() const {
  return console_ ? console_->window_title() : "Nadir replay - missions";
}

double Supervisor::fps() const { return console_ ? console_->fps() : fps_.fps(); }

}  // namespace nadir::ui
