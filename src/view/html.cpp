// self-contained HTML pages: the bundle inlined, the data as JSON
#include "fuzzyforce/view/html.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/view/json.hpp"

#ifndef FUZZYFORCE_VIEWER_BUNDLE
#define FUZZYFORCE_VIEWER_BUNDLE ""
#endif
#ifndef FUZZYFORCE_VIEWER_INSTALLED
#define FUZZYFORCE_VIEWER_INSTALLED ""
#endif

namespace fuzzyforce::view {

namespace fs = std::filesystem;

std::string viewer_bundle_path() {
  std::error_code ec;
  if (const char* env = std::getenv("FUZZYFORCE_VIEWER_BUNDLE"); env != nullptr && *env != '\0') {
    if (fs::is_regular_file(env, ec)) return env;
    throw std::runtime_error(fmt::format(
        "viewer bundle {} ($FUZZYFORCE_VIEWER_BUNDLE) not found; unset it or build the bundle",
        env));
  }
  for (const char* p : {FUZZYFORCE_VIEWER_BUNDLE, FUZZYFORCE_VIEWER_INSTALLED}) {
    if (*p != '\0' && fs::is_regular_file(p, ec)) return p;
  }
  throw std::runtime_error(fmt::format(
      "the viewer bundle is missing ({}): build with node and npm installed (scripts/deps.sh), "
      "e.g. ninja -C build ff_viewer_bundle",
      FUZZYFORCE_VIEWER_BUNDLE));
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error(fmt::format("{}: cannot read", path));
  return ss.str();
}

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* entry_point(PageKind k) {
  switch (k) {
    case PageKind::kRun: return "run";
    case PageKind::kReport: return "report";
    case PageKind::kSweep: return "sweep";
  }
  return "run";
}

}  // namespace

std::string html_page(PageKind kind, const std::string& title, const std::string& json,
                      const std::string& bundle) {
  // a "</script" inside the bundle would end its element: esbuild writes none into string
  // literals it minifies, but make sure (the HTML parser does not know JavaScript)
  std::string safe_bundle = bundle;
  for (std::size_t at = 0; (at = safe_bundle.find("</script", at)) != std::string::npos;) {
    safe_bundle.replace(at, 2, "<\\/");
  }
  std::string page;
  page.reserve(bundle.size() + json.size() + 1024);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += fmt::format("<meta name=\"generator\" content=\"fuzzyforce\">\n<title>{}</title>\n",
                      html_escape(title));
  page += "</head>\n<body>\n<div id=\"ff-root\"></div>\n";
  page += "<script id=\"ff-data\" type=\"application/json\">";
  page += json;
  page += "</script>\n<script>\n";
  page += safe_bundle;
  page += fmt::format(
      "\n</script>\n<script>fuzzyforce.{}(JSON.parse(document.getElementById('ff-data')"
      ".textContent));</script>\n</body>\n</html>\n",
      entry_point(kind));
  return page;
}

void write_html_page(const std::string& path, PageKind kind, const std::string& title,
                     const std::string& json) {
  const std::string bundle = read_text_file(viewer_bundle_path());
  write_file_atomic(path, html_page(kind, title, json, bundle));
}

}  // namespace fuzzyforce::view
