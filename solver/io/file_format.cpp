#include "solver/io/file_format.hpp"

namespace tensegrity {

void write_format(nlohmann::json& j, const char* format, int version) {
  j["format"] = format;
  j["version"] = version;
}

int read_format(const JsonReader& r, const nlohmann::json& j, const char* format, std::initializer_list<int> versions,
                const std::string& rewrite) {
  r.object(j, "(top level)");
  const std::string found = r.string(r.require(j, "format", ""), "format");
  if (found != format) r.fail("format", std::string("expected \"") + format + "\", found \"" + found + "\"");
  const int version = r.integer(r.require(j, "version", ""), "version");
  std::string known;
  for (int v : versions) {
    if (v == version) return version;
    known += (known.empty() ? "" : " and ") + std::to_string(v);
  }
  r.fail("version", "unsupported version " + std::to_string(version) + " (this program reads " + known +
                        (rewrite.empty() ? "" : "; " + rewrite) + ")");
}

}  // namespace tensegrity
