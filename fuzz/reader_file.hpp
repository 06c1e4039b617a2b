#pragma once
// The readers of workpiece files take a path: a fuzz input goes to a file of the process's own
// under the temporary directory first.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fuzzyforce::fuzz {

/// Writes `data` to this process's file `name` (under the temporary directory); its path.
inline std::string input_file(const char* name, const std::uint8_t* data, std::size_t size) {
  static const std::string dir = (std::filesystem::temp_directory_path() /
                                  ("ff_fuzz_" + std::to_string(::getpid())))
                                     .string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace fuzzyforce::fuzz
