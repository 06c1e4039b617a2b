#pragma once
/// \file html.hpp
/// One self-contained HTML page: the viewer bundle (viewer/, built by npm ci + esbuild at build
/// time) inlined in a <script>, the page's data as JSON in a <script type="application/json">,
/// no other resource, so the file opens without a network.

#include <string>

namespace fuzzyforce::view {

/// What a page shows; the bundle's entry point is chosen by it.
enum class PageKind { kRun, kReport, kSweep };

/// The viewer bundle's path: $FUZZYFORCE_VIEWER_BUNDLE if set, else this build's bundle, else the
/// installed one. Throws std::runtime_error with one line (what is missing, how to build it) when
/// none exists.
std::string viewer_bundle_path();

/// The page's HTML: `title` (plain text), the bundle's text `bundle` inlined, `json` (an object,
/// script-safe as view/json.hpp writes it) as its data.
std::string html_page(PageKind kind, const std::string& title, const std::string& json,
                      const std::string& bundle);

/// html_page with the bundle read from viewer_bundle_path(), written to `path` under a temporary
/// name first and renamed when complete. Throws std::runtime_error (bundle missing, I/O).
void write_html_page(const std::string& path, PageKind kind, const std::string& title,
                     const std::string& json);

/// The text of a file; throws std::runtime_error "PATH: cannot read (...)".
std::string read_text_file(const std::string& path);

}  // namespace fuzzyforce::view
