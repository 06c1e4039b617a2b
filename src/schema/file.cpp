// reading a scenario file: missing, unreadable, directory, oversized
#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "fuzzyforce/schema/tree.hpp"

namespace fuzzyforce::schema {

std::string read_scenario_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) {
    fail_expected("(empty path)", {}, "", "a scenario file path", "an empty string");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    fail_expected(path, {}, "", "a scenario file", "no such file or directory");
  }
  if (ec)
    fail_expected(path, {}, "", "a readable scenario file", "an error (" + ec.message() + ")");
  if (status.type() == fs::file_type::directory) {
    fail_expected(path, {}, "", "a scenario file", "a directory");
  }
  if (status.type() == fs::file_type::regular) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) {
      fail_expected(path, {}, "", fmt::format("a scenario file of at most {} bytes", kMaxFileBytes),
                    fmt::format("{} bytes", size));
    }
  }
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) {
    fail_expected(path, {}, "", "a readable scenario file",
                  fmt::format("an error opening it ({})", std::strerror(errno)));
  }
  std::string text;
  char buffer[65536];
  while (true) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get());
    text.append(buffer, n);
    if (text.size() > kMaxFileBytes) {
      fail_expected(path, {}, "", fmt::format("a scenario file of at most {} bytes", kMaxFileBytes),
                    "more");
    }
    if (n < sizeof buffer) break;
  }
  if (std::ferror(file.get())) {
    fail_expected(path, {}, "", "a readable scenario file",
                  fmt::format("a read error ({})", std::strerror(errno)));
  }
  return text;
}

}  // namespace fuzzyforce::schema
