#include "core/stderr_capture.hpp"

#include "core/quote.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <fcntl.h>
#include <unistd.h>

namespace shm::core {
namespace {

std::atomic<int> g_console{2};

}  // namespace

StderrCapture::StderrCapture() {
  std::string name = (std::filesystem::temp_directory_path() / "shm-stderr-XXXXXX").string();
  file_ = mkostemp(name.data(), O_CLOEXEC);
  if (file_ < 0) return;
  unlink(name.c_str());
  std::fflush(stderr);
  std::cerr.flush();
  saved_ = fcntl(2, F_DUPFD_CLOEXEC, 3);
  if (saved_ < 0 || dup2(file_, 2) < 0) {
    if (saved_ >= 0) close(saved_);
    saved_ = -1;
    return;
  }
  g_console.store(saved_);
}

StderrCapture::~StderrCapture() { finish(); }

std::string StderrCapture::finish() {
  if (saved_ < 0) {
    if (file_ >= 0) close(file_), file_ = -1;
    return "";
  }
  std::fflush(stderr);
  std::cerr.flush();
  dup2(saved_, 2);
  g_console.store(2);
  close(saved_);
  saved_ = -1;
  std::string text(64 * 1024, '\0');
  const ssize_t n = pread(file_, text.data(), text.size(), 0);
  text.resize(n > 0 ? std::size_t(n) : 0);
  close(file_);
  file_ = -1;
  return text;
}

int consoleFd() { return g_console.load(); }

std::string foldLines(const std::string& text, std::size_t max_bytes) {
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    const auto blank = [](char c) { return c == ' ' || c == '\r' || c == '\t'; };
    while (!line.empty() && blank(line.back())) line.pop_back();
    std::size_t lead = 0;
    while (lead < line.size() && blank(line[lead])) ++lead;
    line.erase(0, lead);
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
    begin = end + 1;
  }
  return clipped(out, max_bytes);
}

}  // namespace shm::core
