// nadir: the operator console. Opens the GLFW window, runs the plain frame
// loop (poll events, update the mission, draw the views, render) over the
// simulated devices and the mission archive, or replays an archived mission.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "db/sqlite_mission_store.h"
#include "mission/camera/camera_stereo_source.h"
#include "mission/camera/camera_track_source.h"
#include "mission/clock.h"
#include "mission/mission.h"
#include "mission/sim/linked_sim.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"
#include "ui/console.h"
#include "ui/console_options.h"
#include "ui/style.h"
#include "ui/supervisor.h"

namespace {

// The frame loop sleeps to this rate: the captures' stereo and analysis run
// on worker threads and need the CPU more than a faster screen does.
constexpr double kFrameRateCap = 60;

// GLFW's own complaint ("X11: Failed to open display :99"), kept for the one
// line no_display prints: a callback that printed it would make two lines.
std::string g_glfw_error;

int no_display(const char* why) {
  const std::string detail = g_glfw_error.empty() ? "" : ": " + g_glfw_error;
  std::fprintf(stderr,
               "nadir: no display available (%s%s). Run the mission headless with: "
               "nadir-cli mission --sim --auto\n",
               why, detail.c_str());
  return 2;
}

// Key presses since the last frame (see Console::KeyPress for why).
std::vector<nadir::ui::Console::KeyPress> g_key_presses;

void on_key(GLFWwindow*, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT)
    g_key_presses.push_back({key, mods, action == GLFW_REPEAT});
}

void glfw_error(int code, const char* text) {
  if (g_glfw_error.empty())
    g_glfw_error = "GLFW " + std::to_string(code) + ": " + (text ? text : "");
}

// The window with its ImGui context; torn down in reverse order.
class Window {
 public:
  // Null (and the reason printed) when no OpenGL 3.3 window can be opened.
  static std::unique_ptr<Window> open(int width, int height) {
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit()) return nullptr;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(width, height, "Nadir", nullptr, nullptr);
    if (!w) {
      glfwTerminate();
      return nullptr;
    }
    glfwMakeContextCurrent(w);
    glfwSwapInterval(0);  // paced by the loop itself (no vsync under Xvfb)
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
    nadir::ui::apply_console_style(16);
    // Installed first: ImGui's backend chains to it.
    glfwSetKeyCallback(w, on_key);
    ImGui_ImplGlfw_InitForOpenGL(w, true);
    ImGui_ImplOpenGL3_Init("#version 330");
    return std::unique_ptr<Window>(new Window(w));
  }
  ~Window() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  // The plain frame loop: poll, update, draw, render, sleep to the cap.
  // `screen` has frame(now_s, keys), window_title(), request_quit() and
  // quit_requested().
  template <class Screen, class Update>
  void run(Screen& screen, Update update, int max_frames) {
    std::string title;
    long frame = 0;
    auto next_frame = std::chrono::steady_clock::now();
    while (!screen.quit_requested()) {
      glfwPollEvents();
      // The window's close button asks as Ctrl+Q does (a mission in progress).
      if (glfwWindowShouldClose(window_)) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);
        screen.request_quit();
      }
      update();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      screen.frame(glfwGetTime(), g_key_presses);
      g_key_presses.clear();
      ImGui::Render();
      if (const std::string t = screen.window_title(); t != title) {
        title = t;
        glfwSetWindowTitle(window_, title.c_str());
      }
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      glViewport(0, 0, w, h);
      glClearColor(0.1f, 0.1f, 0.12f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(window_);
      if (max_frames > 0 && ++frame >= max_frames) break;
      next_frame += std::chrono::microseconds(long(1e6 / kFrameRateCap));
      const auto now = std::chrono::steady_clock::now();
      if (next_frame > now)
        std::this_thread::sleep_until(next_frame);
      else
        next_frame = now;  // late: do not try to catch up
    }
  }

 private:
  explicit Window(GLFWwindow* w) : window_(w) {}
  GLFWwindow* window_;
};

bool has_display() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (display && *display) || (wayland && *wayland);
}

int run_supervisor(const nadir::ui::ConsoleOptions& options) {
  auto window = Window::open(options.width, options.height);
  if (!window) return no_display("no OpenGL 3.3 window could be created");
  nadir::ui::SupervisorSetup setup{options.replay_db, std::nullopt, options.replay_at_s};
  if (options.replay_mission > 0) setup.mission_id = options.replay_mission;
  auto supervisor = std::make_unique<nadir::ui::Supervisor>(setup);
  window->run(
      *supervisor, [] {}, options.frames);
  std::fprintf(stderr, "nadir: %s, %.0f FPS; archive %s\n", supervisor->window_title().c_str(),
               supervisor->fps(), options.replay_db.c_str());
  supervisor.reset();  // GL objects go before the context
  return 0;
}

// The simulated devices, or with --vehicle the MAVLink link (kept in `link`)
// and the simulator's cameras posed from it. Never waits for the vehicle:
// the vehicle panel shows the link coming up (or not).
nadir::Expected<std::unique_ptr<nadir::SimDevices>> open_devices(
    const nadir::ui::ConsoleOptions& options,
    std::unique_ptr<nadir::mavlink::MavlinkVehicleLink>& link) {
  using namespace nadir;
  const SimDevicesOptions scene{options.scene, options.seed, false};
  if (options.vehicle.empty()) return SimDevices::create(scene);
  mavlink::MavlinkLinkOptions link_options;
  const double opened_s = mavlink::MavlinkVehicleLink::now_s();
  link_options.on_event = [opened_s](const VehicleLinkEvent& e) {
    std::fprintf(stderr, "nadir: %s\n", link_event_line(e, opened_s).c_str());
  };
  auto linked = open_linked_sim(options.vehicle, scene, link_options, /*wait_s=*/0);
  if (!linked) return linked.error();
  link = std::move(linked->link);
  return std::move(linked->devices);
}

int run_operator(const nadir::ui::ConsoleOptions& options) {
  using namespace nadir;
  // The devices (the scene, or the vehicle link: it never waits), then the
  // window, then the archive: without a display nothing is created on disk.
  std::unique_ptr<mavlink::MavlinkVehicleLink> link;  // outlives the devices that use it
  auto sim = open_devices(options, link);
  if (!sim) {
    if (options.vehicle.empty())
      std::fprintf(stderr, "nadir: scene %s: %s\n", options.scene.c_str(),
                   sim.error().message.c_str());
    else
      std::fprintf(stderr, "nadir: %s\n", sim.error().message.c_str());
    return 2;
  }
  auto window = Window::open(options.width, options.height);
  if (!window) return no_display("no OpenGL 3.3 window could be created");
  const std::string archive =
      options.db_path.empty()
          ? ui::default_archive_path(std::getenv("XDG_DATA_HOME"), std::getenv("HOME"))
          : options.db_path;
  std::error_code ec;
  if (const auto dir = std::filesystem::path(archive).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir, ec);
  auto store = SqliteMissionStore::open(archive, recorder_store_options());
  if (!store) {
    std::fprintf(stderr, "nadir: %s\n", store.error().message.c_str());
    return 2;
  }

  SteadyClock clock;
  MissionConfig config;
  config.operator_name = options.operator_name;
  MissionDevices devices = (*sim)->devices();
  std::unique_ptr<TrackSource> camera;
  if (!options.nadir_camera.empty()) {
    CameraTrackOptions camera_options;
    camera_options.hfov_deg = options.nadir_hfov_deg;
    auto opened = open_nadir_camera(options.nadir_camera, camera_options);
    if (!opened) {
      std::fprintf(stderr, "nadir: %s\n", opened.error().message.c_str());
      return 2;
    }
    camera = std::move(*opened);
    devices.tracker = camera.get();
  }
  std::unique_ptr<StereoSource> stereo;
  if (!options.stereo_calib.empty()) {
    auto opened = open_stereo_cameras(
        options.stereo_calib, options.left_camera, options.right_camera,
        camera_stereo_options(
            *parse_stereo_settings(options.stereo_settings)));  // checked by the parser
    if (!opened) {
      std::fprintf(stderr, "nadir: %s\n", opened.error().message.c_str());
      return 2;
    }
    stereo = std::move(*opened);
    devices.stereo = stereo.get();
  }
  auto mission = std::make_unique<Mission>(devices, **store, clock, config,
                                           /*synchronous_work=*/false);
  const MissionInfo info = sim_mission_info("console", options.scene, options.seed, config, **sim);
  if (Status s = mission->open(info); !s) {
    std::fprintf(stderr, "nadir: %s: %s\n", archive.c_str(), s.error().message.c_str());
    return 2;
  }
  std::fprintf(stderr, "nadir: recording mission %lld in %s\n",
               static_cast<long long>(mission->mission_id()), archive.c_str());
  SimDevices* sim_world = sim->get();
  auto console = std::make_unique<ui::Console>(
      *mission, ui::ConsoleSetup{archive,
                                 [sim_world](double forward_m_s, double turn_deg_s) {
                                   sim_world->drive_robot(forward_m_s, turn_deg_s);
                                 },
                                 nullptr});
  window->run(
      *console, [&] { mission->update(); }, options.frames);
  std::fprintf(stderr, "nadir: %s at %s, %.0f FPS; archive %s\n", console->window_title().c_str(),
               mission_state_name(mission->model().state), console->fps(), archive.c_str());

  console.reset();  // GL objects go before the context
  mission.reset();  // waits for background work
  const bool failing = !(*store)->last_error().empty();
  if (Status s = (*store)->flush_for(failing ? 2.0 : 30.0); !s) {
    std::fprintf(stderr,
                 "nadir: the archive %s could not be written (%s); it holds the mission up to "
                 "record %llu\n",
                 archive.c_str(), s.error().message.c_str(),
                 static_cast<unsigned long long>((*store)->durable_sequence()));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = nadir::ui::parse_console_options(argc, argv, exit_code);
  if (!options) return exit_code;
  if (!has_display()) return no_display("DISPLAY is not set");
  return options->replay_db.empty() ? run_operator(*options) : run_supervisor(*options);
}
