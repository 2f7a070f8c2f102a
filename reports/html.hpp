// Small pieces every part of the report needs: HTML escaping, JSON that is
// safe inside a <script> block, data: URIs, number formatting and writing a
// file through a temporary name.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <string_view>

namespace tensegrity::reports {

// Escapes & < > " ' so that any text (model names, provenance, labels) can go
// into element content and attribute values.
std::string escape_html(std::string_view text);

// JSON text for a <script type="application/json"> block: every '<' is
// written as \u003c (same JSON value) so that no string can close the block
// ("</script") or open a comment ("<!--"); invalid
// UTF-8 from a model file is replaced rather than thrown on.
std::string json_for_script(const nlohmann::json& value);

// Bytes as base64 (the data: URIs of embedded images).
std::string base64(std::string_view bytes);

// SHA-256 of `bytes`, base64-encoded: the form a Content-Security-Policy
// source expression 'sha256-...' takes for an inline script or style.
std::string sha256_base64(std::string_view bytes);

// SHA-256 of `bytes` as 64 lower-case hex digits (sha256sum's form).
std::string sha256_hex(std::string_view bytes);

// Fixed decimals ("-" for NaN/inf, which the report shows as "not available").
std::string fixed(double value, int decimals);

// `digits` significant digits in fixed notation ("228", "0.314", "19487":
// whole numbers keep every digit), "-" for NaN/inf.
std::string significant(double value, int digits);

// Appends `item` to `list`, with `separator` before it unless `list` is empty.
void append_item(std::string& list, std::string_view separator, std::string_view item);

std::string read_text_file(const std::string& path);  // throws std::runtime_error naming the file

// Writes `text` to `path` through `path.tmp` + rename: a reader never sees a
// half-written report. Creates the parent folder.
void write_file_atomically(const std::string& path, const std::string& text);

// Replaces every {{NAME}} of `tmpl` by values[NAME] in one pass (substituted
// text is not scanned again, so inlined JavaScript may contain "{{").
// Throws std::runtime_error naming `what` on an unknown placeholder.
std::string fill_template(const std::string& tmpl,
                          const std::map<std::string, std::string>& values,
                          const std::string& what);

}  // namespace tensegrity::reports
