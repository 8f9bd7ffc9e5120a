// CloudView3D: the point cloud (GL_POINTS) and its best-fit planes (B),
// coloured F1-F5, with the cables (P), rendered into a framebuffer shown as
// an ImGui image, with labelled markers (site, robot, UAV, cables), axes
// and a legend drawn over it. Steep cells are drawn no taller than they are
// wide, so they do not hide their neighbours. Re-renders only when the view or the data changes,
// which keeps the console fast under software OpenGL.
#pragma once

#include <cstddef>

#include "mission/mission_model.h"
#include "ui/gl.h"
#include "ui/orbit_camera.h"
#include "ui/view_settings.h"

namespace nadir::ui {

class CloudView3D {
 public:
  CloudView3D() = default;
  ~CloudView3D();
  CloudView3D(const CloudView3D&) = delete;
  CloudView3D& operator=(const CloudView3D&) = delete;

  // Draws into the current ImGui window at the cursor, `size` pixels;
  // handles the mouse (orbit, pan, wheel zoom) over it.
  // site_cell, robot_cell: grid indices (-1: none) marked and labelled.
  void draw(const CaptureOutcome* capture, int site_cell, int robot_cell, float width, float height,
            const ViewSettings& settings);
  OrbitCamera& camera() { return camera_; }
  void reset_view();  // key 0
  bool hovered() const { return hovered_; }

 private:
  struct Vertex {
    float x, y, z, r, g, b;
  };
  bool init_gl();
  void upload_cloud(const CaptureOutcome& capture);
  void upload_planes(const CaptureOutcome& capture, CellColoring coloring, int robot_cell);
  void render(int width, int height, const ViewSettings& settings);
  void ensure_target(int width, int height);
  // Labelled markers over the rendered image: site, robot, UAV, cables,
  // axes, and the legend (cloud_markers.cpp).
  void draw_markers(const CaptureOutcome& capture, int site_cell, int robot_cell, float x0,
                    float y0, float width, float height, const ViewSettings& settings);

  OrbitCamera camera_;
  bool hovered_ = false;
  bool gl_failed_ = false;
  GLuint program_ = 0, mvp_loc_ = 0, size_loc_ = 0;
  GLuint vao_[3] = {0, 0, 0}, vbo_[3] = {0, 0, 0};  // points, planes, cables
  std::size_t counts_[3] = {0, 0, 0};
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int target_w_ = 0, target_h_ = 0;

  // What the buffers and the image hold, to redo only what changed.
  const CaptureOutcome* cloud_of_ = nullptr;
  const CaptureOutcome* planes_of_ = nullptr;
  CellColoring planes_coloring_ = CellColoring::Traversability;
  int planes_robot_ = -2;
  unsigned rendered_version_ = ~0u;
  bool rendered_planes_ = false, rendered_cables_ = false;
  int rendered_w_ = 0, rendered_h_ = 0;
  bool dirty_ = true;
};

}  // namespace nadir::ui
