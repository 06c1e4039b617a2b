#pragma once
/// \file json.hpp
/// JSON string literals (RFC 8259, section 7): the one escaper of every JSON file and page the
/// library writes (metrics.json, sweep.json, slurm.json, arena.json, the HTML pages' data).

#include <string>
#include <string_view>

namespace fuzzyforce {

/// Where a JSON string goes: a file, or an HTML <script> element, where '<', '>' and '&' are
/// also written as \u003c, \u003e and \u0026, so that no "</script>" can end the element early.
enum class JsonTarget { kFile, kHtmlScript };

/// Appends `s` to `out` as a JSON string literal, quotes included: '"' and '\' are escaped, every
/// control character below 0x20 is written as \b, \f, \n, \r, \t or \u00xx (lowercase hex), and
/// every other byte (UTF-8 sequences, DEL) is copied unchanged.
void append_json_literal(std::string& out, std::string_view s,
                        JsonTarget target = JsonTarget::kFile);

/// `s` as a JSON string literal (see append_json_literal).
std::string json_literal(std::string_view s, JsonTarget target = JsonTarget::kFile);

}  // namespace fuzzyforce
