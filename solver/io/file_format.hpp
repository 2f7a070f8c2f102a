// The prologue every document carries: {"format": NAME, "version": N}. One
// writer and one checker, so that every reader refuses another program's
// file, or a version it cannot read, with the same located message.
#pragma once

#include "solver/model/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

namespace tensegrity {

// Sets j's "format" and "version".
void write_format(nlohmann::json& j, const char* format, int version);

// Checks that j is an object of `format` in one of `versions` and returns
// the version; otherwise throws ModelError(file, "format" | "version", ...).
// `rewrite` says how to get a readable file ("rerun the search").
int read_format(const JsonReader& r, const nlohmann::json& j, const char* format,
                std::initializer_list<int> versions, const std::string& rewrite = "");

}  // namespace tensegrity
