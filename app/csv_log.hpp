#pragma once
// A CSV time series written row by row and flushed after each row, so that a run killed at
// any moment keeps every row it computed. A failed write (full disk) throws.
#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <fstream>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "viz/pvd_collection.hpp"

namespace surfsph::app {

class CsvLog {
 public:
  CsvLog() = default;
  CsvLog(const std::filesystem::path& file, const std::string& header)
      : f_(std::fopen(file.c_str(), "w")), name_(file.filename().string()) {
    if (!f_) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
    std::fprintf(f_, "%s\n", header.c_str());
    check();
  }
  // Continuing a run: keeps the header and the first `rows` rows of `file` (a run killed
  // after its checkpoint may have written more), then appends.
  static CsvLog resume(const std::filesystem::path& file, const std::string& header, std::size_t rows) {
    std::ifstream in(file);
    std::string line, kept;
    if (!in || !std::getline(in, line) || line != header)
      throw std::runtime_error("cannot continue " + file.string() + ": missing, or not the header this run writes");
    kept = line + "\n";
    std::size_t n = 0;
    while (n < rows && std::getline(in, line)) { kept += line + "\n"; ++n; }
    if (n < rows)
      throw std::runtime_error("cannot continue " + file.string() + ": it holds " + std::to_string(n) + " rows, the checkpoint needs " +
                               std::to_string(rows));
    in.close();
    viz::write_atomically(file, kept);
    CsvLog log;
    log.f_ = std::fopen(file.c_str(), "a");
    if (!log.f_) throw std::runtime_error("cannot append to " + file.string());
    log.name_ = file.filename().string();
    return log;
  }
  CsvLog(CsvLog&& o) noexcept : f_(o.f_), name_(std::move(o.name_)) { o.f_ = nullptr; }
  CsvLog& operator=(CsvLog&& o) noexcept {
    if (this != &o) { close(); f_ = o.f_; o.f_ = nullptr; name_ = std::move(o.name_); }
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
    check();
  }
  void close() {
    if (f_) std::fclose(f_);
    f_ = nullptr;
  }

 private:
  // a full disk shows up at the flush: stop the run rather than lose rows silently
  void check() {
    if (std::fflush(f_) != 0 || std::ferror(f_))
      throw std::runtime_error("cannot write " + name_ + ": " + std::strerror(errno));
  }
  std::FILE* f_ = nullptr;
  std::string name_;
};

}  // namespace surfsph::app
