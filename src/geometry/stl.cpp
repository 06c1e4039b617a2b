/// \file stl.cpp
/// STL files: the binary and ASCII readers and a binary writer (mesh.hpp).

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fuzzyforce/geometry/mesh.hpp"

namespace fuzzyforce {

namespace {

/// Largest STL file read (a binary STL of kMaxMeshTriangles is 100 MB).
constexpr std::uintmax_t kMaxStlBytes = std::uintmax_t{128} << 20;
constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kTriangleBytes = 50;  // 12 little-endian floats and a 16-bit attribute

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(
        fmt::format("{}: expected an STL file, found a file that cannot be read", path));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uintmax_t>(size) > kMaxStlBytes) {
    throw std::invalid_argument(
        fmt::format("{}: expected an STL file of at most {} bytes, found {} bytes", path,
                    kMaxStlBytes, static_cast<long long>(size)));
  }
  in.seekg(0, std::ios::beg);
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), size);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: expected an STL file, found a read error", path));
  return data;
}

std::uint32_t little_u32(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float little_float(const char* p) { return std::bit_cast<float>(little_u32(p)); }

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void put_float(std::string& out, double v) {
  put_u32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

TriangleSoup read_binary(const std::string& path, const std::string& data, std::uint32_t count) {
  if (count > static_cast<std::uint32_t>(kMaxMeshTriangles)) {
    throw std::invalid_argument(
        fmt::format("{}: expected a binary STL of at most {} triangles, found {}", path,
                    kMaxMeshTriangles, count));
  }
  TriangleSoup soup;
  soup.triangles.resize(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    // skip the facet normal (3 floats): the orientation is the corners' order
    const char* p = data.data() + kHeaderBytes + 4 + t * kTriangleBytes + 12;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d& v = soup.triangles[t][static_cast<std::size_t>(k)];
      for (int a = 0; a < 3; ++a) v[a] = little_float(p + 4 * (3 * k + a));
      if (!v.allFinite()) {
        throw std::invalid_argument(
            fmt::format("{}: triangle {}: expected finite vertex coordinates, found ({}, {}, {})",
                        path, t + 1, v.x(), v.y(), v.z()));
      }
    }
  }
  return soup;
}

bool same_word(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

/// The whitespace-separated words of one line (at most `max` of them; the rest is ignored).
int split_words(std::string_view line, std::string_view* words, int max) {
  int n = 0;
  std::size_t i = 0;
  while (i < line.size() && n < max) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words[n++] = line.substr(start, i - start);
  }
  return n;
}

bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size();
}

/// The ASCII grammar as a line-by-line state machine; every line is one statement.
TriangleSoup read_ascii(const std::string& path, const std::string& data) {
  enum class Expect { kSolid, kFacet, kOuterLoop, kVertex, kEndLoop, kEndFacet };
  static constexpr std::string_view kSay[] = {
      "'solid NAME'", "'facet normal nx ny nz' or 'endsolid'",
      "'outer loop'", "'vertex x y z'",
      "'endloop'",    "'endfacet'"};
  TriangleSoup soup;
  Expect expect = Expect::kSolid;
  bool any_solid = false;
  int corner = 0;
  int line_no = 0;
  std::size_t pos = 0;
  const auto fail = [&](std::string_view found) {
    std::string shown(found.substr(0, 60));
    throw std::invalid_argument(fmt::format("{}:{}: expected {}, found {}", path, line_no,
                                            kSay[static_cast<int>(expect)], shown));
  };
  while (pos < data.size()) {
    std::size_t end = data.find('\n', pos);
    if (end == std::string::npos) end = data.size();
    const std::string_view line = std::string_view(data).substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    std::string_view w[6];
    const int n = split_words(line, w, 6);
    if (n == 0) continue;
    const std::string quoted = fmt::format("'{}'", fmt::join(w, w + n, " "));
    switch (expect) {
      case Expect::kSolid:
        if (!same_word(w[0], "solid")) fail(quoted);
        any_solid = true;
        expect = Expect::kFacet;
        break;
      case Expect::kFacet:
        if (same_word(w[0], "endsolid")) {
          expect = Expect::kSolid;
          break;
        }
        if (n != 5 || !same_word(w[0], "facet") || !same_word(w[1], "normal")) fail(quoted);
        soup.triangles.emplace_back();
        if (static_cast<long>(soup.triangles.size()) > kMaxMeshTriangles) {
          throw std::invalid_argument(
              fmt::format("{}:{}: expected at most {} triangles, found more", path, line_no,
                          kMaxMeshTriangles));
        }
        expect = Expect::kOuterLoop;
        break;
      case Expect::kOuterLoop:
        if (n != 2 || !same_word(w[0], "outer") || !same_word(w[1], "loop")) fail(quoted);
        expect = Expect::kVertex;
        corner = 0;
        break;
      case Expect::kVertex: {
        if (n != 4 || !same_word(w[0], "vertex")) fail(quoted);
        Eigen::Vector3d& v = soup.triangles.back()[static_cast<std::size_t>(corner)];
        for (int a = 0; a < 3; ++a) {
          if (!parse_double(w[a + 1], v[a]) || !std::isfinite(v[a])) {
            throw std::invalid_argument(
                fmt::format("{}:{}: expected 'vertex x y z' with 3 finite numbers (m), found {}",
                            path, line_no, quoted));
          }
        }
        if (++corner == 3) expect = Expect::kEndLoop;
        break;
      }
      case Expect::kEndLoop:
        if (n != 1 || !same_word(w[0], "endloop")) {
          if (same_word(w[0], "vertex")) {
            throw std::invalid_argument(fmt::format(
                "{}:{}: expected 'endloop' after a facet's 3 vertices (triangles only), found {}",
                path, line_no, quoted));
          }
          fail(quoted);
        }
        expect = Expect::kEndFacet;
        break;
      case Expect::kEndFacet:
        if (n != 1 || !same_word(w[0], "endfacet")) fail(quoted);
        expect = Expect::kFacet;
        break;
    }
  }
  if (expect != Expect::kSolid || !any_solid) {
    ++line_no;
    fail("the end of the file");
  }
  return soup;
}

}  // namespace

TriangleSoup read_stl(const std::string& path) {
  const std::string data = read_bytes(path);
  if (data.size() >= kHeaderBytes + 4) {
    const std::uint32_t count = little_u32(data.data() + kHeaderBytes);
    if (kHeaderBytes + 4 + std::uint64_t{count} * kTriangleBytes == data.size()) {
      return read_binary(path, data, count);
    }
  }
  std::string_view head(data);
  while (!head.empty() && std::isspace(static_cast<unsigned char>(head.front())))
    head.remove_prefix(1);
  if (head.size() >= 5 && same_word(head.substr(0, 5), "solid")) return read_ascii(path, data);
  const std::string declared =
      data.size() >= kHeaderBytes + 4
          ? fmt::format(" whose header declares {} triangles ({} bytes)",
                        little_u32(data.data() + kHeaderBytes),
                        kHeaderBytes + 4 +
                            std::uint64_t{little_u32(data.data() + kHeaderBytes)} * kTriangleBytes)
          : std::string();
  throw std::invalid_argument(fmt::format(
      "{}: expected an STL file (binary: 84 + 50 n bytes for its n triangles; ASCII: starting "
      "with 'solid'), found {} bytes{}",
      path, data.size(), declared));
}

void write_binary_stl(const std::string& path, const TriangleSoup& soup) {
  std::string out(kHeaderBytes, '\0');
  constexpr std::string_view kHeader = "binary STL written by fuzzyforce";
  std::copy(kHeader.begin(), kHeader.end(), out.begin());
  put_u32(out, static_cast<std::uint32_t>(soup.triangles.size()));
  for (const auto& tri : soup.triangles) {
    const Eigen::Vector3d c = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    const double length = c.norm();
    const Eigen::Vector3d n = length > 0.0 ? Eigen::Vector3d(c / length) : Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) put_float(out, n[a]);
    for (const Eigen::Vector3d& v : tri) {
      for (int a = 0; a < 3; ++a) put_float(out, v[a]);
    }
    out.push_back('\0');
    out.push_back('\0');
  }
  std::ofstream file(path, std::ios::binary);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!file) throw std::invalid_argument(fmt::format("{}: could not write the STL file", path));
}

}  // namespace fuzzyforce
