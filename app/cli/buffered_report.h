// A human report written as the command runs but shown only once it has
// succeeded: an error is then the only line the user sees, never the
// middle of a table followed by it.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace nadir::cli {

class BufferedReport {
 public:
  BufferedReport() : file_(open_memstream(&text_, &size_)) {}
  ~BufferedReport() {
    if (file_) std::fclose(file_);
    std::free(text_);
  }
  BufferedReport(const BufferedReport&) = delete;
  BufferedReport& operator=(const BufferedReport&) = delete;

  // Where the report is written (stdout should the buffer fail to open).
  std::FILE* file() { return file_ ? file_ : stdout; }
  void print_to(std::FILE* out) {
    if (!file_) return;
    std::fflush(file_);
    std::fwrite(text_, 1, size_, out);
    std::fflush(out);
  }

 private:
  char* text_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_ = nullptr;
};

}  // namespace nadir::cli
