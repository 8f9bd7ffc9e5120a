// Texture: one OpenGL texture holding an image for ImGui::Image, uploaded
// again only when the image it shows changes.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "ui/gl.h"

namespace nadir::ui {

class Texture {
 public:
  Texture() = default;
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // Uploads an 8-bit BGR (or grey) image; an empty image clears the texture.
  void upload(const cv::Mat& image);
  bool empty() const { return width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  // For ImGui::Image / ImDrawList::AddImage.
  void* imgui_id() const { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(id_)); }

 private:
  GLuint id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace nadir::ui
