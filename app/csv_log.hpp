#pragma once
// A CSV time series written row by row and flushed after each row, so that a run killed at
// any moment keeps every row it computed.
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace surfsph::app {

class CsvLog {
 public:
  CsvLog() = default;
  CsvLog(const std::filesystem::path& file, const std::string& header) : f_(std::fopen(file.c_str(), "w")) {
    if (!f_) throw std::runtime_error("cannot write " + file.string());
    std::fprintf(f_, "%s\n", header.c_str());
    std::fflush(f_);
  }
  CsvLog(CsvLog&& o) noexcept : f_(o.f_) { o.f_ = nullptr; }
  CsvLog& operator=(CsvLog&& o) noexcept {
    if (this != &o) { close(); f_ = o.f_; o.f_ = nullptr; }
    return *this;
  }
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  ~CsvLog() { close(); }

  explicit operator bool() const { return f_ != nullptr; }
  // printf-style row, newline added
  [[gnu::format(printf, 2, 3)]] void row(const char* fmt, ...) {
    if (!f_) return;
    va_list args;
    va_start(args, fmt);
    std::vfprintf(f_, fmt, args);
    va_end(args);
    std::fputc('\n', f_);
    std::fflush(f_);
  }
  void close() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
  }

 private:
  std::FILE* f_ = nullptr;
};

}  // namespace surfsph::app
