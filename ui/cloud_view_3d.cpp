// The 3D view's GL: one tiny shader for points, triangles and cables.
#include "ui/cloud_view_3d.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/analysis/site_overlay.h"
#include "ui/cell_colors.h"

namespace nadir::ui {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 mvp;
uniform float point_size;
out vec3 v_color;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  gl_PointSize = point_size;
  v_color = color;
})";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_color;
out vec4 frag;
void main() { frag = vec4(v_color, 1.0); })";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    std::fprintf(stderr, "nadir: 3D view shader: %s\n", log);
    glDeleteShader(s);
    return 0;
  }
  return s;
}

enum { kPoints = 0, kPlanes = 1, kCables = 2 };

}  // namespace

CloudView3D::~CloudView3D() {
  if (program_) glDeleteProgram(program_);
  glDeleteVertexArrays(3, vao_);
  glDeleteBuffers(3, vbo_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteTextures(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

bool CloudView3D::init_gl() {
  if (program_ || gl_failed_) return program_ != 0;
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  if (!vs || !fs) {
    gl_failed_ = true;
    return false;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    glDeleteProgram(program_);
    program_ = 0;
    gl_failed_ = true;
    return false;
  }
  mvp_loc_ = GLuint(glGetUniformLocation(program_, "mvp"));
  size_loc_ = GLuint(glGetUniformLocation(program_, "point_size"));
  glGenVertexArrays(3, vao_);
  glGenBuffers(3, vbo_);
  for (int i = 0; i < 3; ++i) {
    glBindVertexArray(vao_[i]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[i]);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
  }
  glBindVertexArray(0);
  return true;
}

void CloudView3D::reset_view() {
  cloud_of_ = nullptr;  // the next draw re-centres on the cloud
  dirty_ = true;
}

void CloudView3D::upload_cloud(const CaptureOutcome& capture) {
  const PointCloud& cloud = capture.capture.cloud;
  std::vector<Vertex> points;
  points.reserve(cloud.points.size());
  double sx = 0, sy = 0, sz = 0;
  for (const CloudPoint& p : cloud.points) {
    points.push_back({p.x_m, p.y_m, p.z_m, p.r / 255.0f, p.g / 255.0f, p.b / 255.0f});
    sx += p.x_m;
    sy += p.y_m;
    sz += p.z_m;
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kPoints]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(Vertex)), points.data(),
               GL_STATIC_DRAW);
  counts_[kPoints] = points.size();

  // Cables: their edge pixels at the cloud's points there.
  std::vector<int> point_at(std::size_t(cloud.width) * std::size_t(cloud.height), -1);
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    point_at[std::size_t(cloud.points[i].row) * std::size_t(cloud.width) + cloud.points[i].col] =
        int(i);
  std::vector<Vertex> cables;
  for (const Cable& c : capture.analysis.cables.cables) {
    const Rgb color = rgb_from_bgr(c.cls == CableClass::Primary ? overlay_colors::kPrimaryCable
                                                                : overlay_colors::kSecondaryCable);
    for (const PixelRC& px : c.pixels) {
      const std::size_t at = std::size_t(px.row) * std::size_t(cloud.width) + px.col;
      if (at >= point_at.size() || point_at[at] < 0) continue;
      const CloudPoint& p = cloud.points[std::size_t(point_at[at])];
      cables.push_back({p.x_m, p.y_m, p.z_m, color.r / 255.0f, color.g / 255.0f, color.b / 255.0f});
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kCables]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(cables.size() * sizeof(Vertex)), cables.data(),
               GL_STATIC_DRAW);
  counts_[kCables] = cables.size();

  const double n = std::max<double>(1, double(cloud.points.size()));
  camera_.reset(sx / n, sy / n, sz / n, std::max(0.5, sz / n));
  cloud_of_ = &capture;
  dirty_ = true;
}

void CloudView3D::upload_planes(const CaptureOutcome& capture, CellColoring coloring,
                                int robot_cell) {
  std::vector<Vertex> tris;
  const PlaneGrid& g = capture.analysis.grid;
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    const CellPlane& c = g.cells[i];
    if (!c.valid) continue;
    const Rgb color =
        int(i) == robot_cell ? kRobotCell : cell_color(capture.analysis, int(i), coloring);
    const float r = color.r / 255.0f, gr = color.g / 255.0f, b = color.b / 255.0f;
    // A steep plane over its bounding box would stand as a tall shard over
    // its neighbours: its corners stay within half the cell's size in depth
    // of the points' centroid.
    const double half = 0.5 * std::max(c.x_max_m - c.x_min_m, c.y_max_m - c.y_min_m);
    auto corner = [&](double x, double y) {
      const double z =
          std::clamp(c.a * x + c.b * y + c.c, c.centroid_z_m - half, c.centroid_z_m + half);
      return Vertex{float(x), float(y), float(z), r, gr, b};
    };
    const Vertex v00 = corner(c.x_min_m, c.y_min_m), v10 = corner(c.x_max_m, c.y_min_m);
    const Vertex v01 = corner(c.x_min_m, c.y_max_m), v11 = corner(c.x_max_m, c.y_max_m);
    tris.insert(tris.end(), {v00, v10, v11, v00, v11, v01});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kPlanes]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tris.size() * sizeof(Vertex)), tris.data(),
               GL_STATIC_DRAW);
  counts_[kPlanes] = tris.size();
  planes_of_ = &capture;
  planes_coloring_ = coloring;
  planes_robot_ = robot_cell;
  dirty_ = true;
}

void CloudView3D::ensure_target(int w, int h) {
  if (fbo_ && w == target_w_ && h == target_h_) return;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenTextures(1, &color_);
    glGenRenderbuffers(1, &depth_);
  }
  glBindTexture(GL_TEXTURE_2D, color_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  target_w_ = w;
  target_h_ = h;
  dirty_ = true;
}

void CloudView3D::render(int w, int h, const ViewSettings& s) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w, h);
  glClearColor(0.08f, 0.09f, 0.11f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(program_);
  const Mat4 mvp = camera_.view_projection(double(w) / double(h));
  glUniformMatrix4fv(GLint(mvp_loc_), 1, GL_FALSE, mvp.data());
  if (s.planes) {
    glBindVertexArray(vao_[kPlanes]);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(counts_[kPlanes]));
  } else {
    glUniform1f(GLint(size_loc_), 1.5f);
    glBindVertexArray(vao_[kPoints]);
    glDrawArrays(GL_POINTS, 0, GLsizei(counts_[kPoints]));
  }
  if (s.cables && counts_[kCables]) {
    // Cables always win the depth test: they are the hazard to see.
    glDisable(GL_DEPTH_TEST);
    glUniform1f(GLint(size_loc_), 3.0f);
    glBindVertexArray(vao_[kCables]);
    glDrawArrays(GL_POINTS, 0, GLsizei(counts_[kCables]));
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_PROGRAM_POINT_SIZE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  rendered_version_ = camera_.version();
  rendered_planes_ = s.planes;
  rendered_cables_ = s.cables;
  rendered_w_ = w;
  rendered_h_ = h;
  dirty_ = false;
}

void CloudView3D::draw(const CaptureOutcome* capture, int site_cell, int robot_cell, float width,
                       float height, const ViewSettings& s) {
  hovered_ = false;
  const int w = std::max(16, int(width)), h = std::max(16, int(height));
  if (!capture) {
    ImGui::TextUnformatted("3D view: no capture yet.");
    return;
  }
  if (!init_gl()) {
    ImGui::TextUnformatted("3D view unavailable (OpenGL 3.3 shaders failed).");
    return;
  }
  if (cloud_of_ != capture) upload_cloud(*capture);
  if (planes_of_ != capture || planes_coloring_ != s.coloring || planes_robot_ != robot_cell)
    upload_planes(*capture, s.coloring, robot_cell);
  ensure_target(w, h);

  // Mouse: the image is an invisible button so a drag on it does not move
  // anything else.
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("cloud3d", {float(w), float(h)},
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  hovered_ = ImGui::IsItemHovered();
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
      camera_.rotate(io.MouseDelta.x * 0.4, io.MouseDelta.y * 0.4);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
        (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
      camera_.pan(io.MouseDelta.x / float(h), -io.MouseDelta.y / float(h));
  }
  if (hovered_ && io.MouseWheel != 0) camera_.zoom(io.MouseWheel > 0 ? 0.9 : 1.0 / 0.9);

  if (dirty_ || rendered_version_ != camera_.version() || rendered_planes_ != s.planes ||
      rendered_cables_ != s.cables || rendered_w_ != w || rendered_h_ != h)
    render(w, h, s);
  // GL textures are bottom-up: flip v.
  ImGui::GetWindowDrawList()->AddImage(reinterpret_cast<void*>(static_cast<std::uintptr_t>(color_)),
                                       origin, {origin.x + float(w), origin.y + float(h)}, {0, 1},
                                       {1, 0});
  char caption[160];
  std::snprintf(caption, sizeof caption, "3D  capture %d  %s  %s  colour: %s (F1-F5)",
                capture->capture_index, s.planes ? "planes (B)" : "points (B: planes)",
                s.cables ? "cables (P)" : "cables off (P)", cell_coloring_name(s.coloring));
  ImGui::GetWindowDrawList()->AddText({origin.x + 6, origin.y + 4}, IM_COL32(255, 255, 255, 230),
                                      caption);
  draw_markers(*capture, site_cell, robot_cell, origin.x, origin.y, float(w), float(h), s);
}

}  // namespace nadir::ui
