// A JSON object read field by field by the file readers of solver/io/: every
// failure names the file and the field's path ("nodes.12.max_abs_m",
// "history[3].best_actuators"). Numbers written for a value that was not
// finite come back as null and are read as NaN.
#pragma once

#include "solver/model/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace tensegrity {

struct JsonFields {
  const JsonReader& r;
  const nlohmann::json& o;
  std::string place;  // "" at the top level

  JsonFields(const JsonReader& reader, const nlohmann::json& object, std::string where = "")
      : r(reader), o(reader.object(object, where.empty() ? "(top level)" : where)), place(std::move(where)) {}

  bool has(const std::string& key) const { return o.contains(key); }
  const nlohmann::json& at(const std::string& key) const { return r.require(o, key, place); }
  std::string where(const std::string& key) const { return JsonReader::child(place, key); }

  // Required; null (a non-finite value) reads as NaN.
  double num(const std::string& key) const { return at(key).is_null() ? std::nan("") : r.number(at(key), where(key)); }
  // Absent or null: NaN.
  double num_or_nan(const std::string& key) const { return has(key) ? num(key) : std::nan(""); }
  int integer(const std::string& key) const { return r.integer(at(key), where(key)); }
  int integer_or(const std::string& key, int otherwise) const { return has(key) ? integer(key) : otherwise; }
  // A whole number >= 0 (counts of evaluations, steps); absent: 0 with count_or.
  long count(const std::string& key) const {
    const double v = r.number(at(key), where(key));
    if (v < 0 || v != std::floor(v) || v > 9e15) r.fail(where(key), "not a count");
    return static_cast<long>(v);
  }
  long count_or_zero(const std::string& key) const { return has(key) ? count(key) : 0; }
  std::uint64_t unsigned_integer(const std::string& key) const {
    const auto& v = at(key);
    if (!v.is_number_unsigned()) r.fail(where(key), "not a whole number >= 0");
    return v.get<std::uint64_t>();
  }
  bool flag(const std::string& key) const { return r.boolean(at(key), where(key)); }
  std::string str(const std::string& key) const { return r.string(at(key), where(key)); }  // one line
  std::string text(const std::string& key) const { return r.text(at(key), where(key)); }  // free text
  std::vector<std::string> strings(const std::string& key) const {
    std::vector<std::string> out;
    const auto& a = r.array(at(key), where(key));
    for (size_t i = 0; i < a.size(); ++i) out.push_back(r.string(a[i], JsonReader::item(where(key), i)));
    return out;
  }
  std::vector<double> numbers(const std::string& key) const {
    std::vector<double> out;
    const auto& a = r.array(at(key), where(key));
    for (size_t i = 0; i < a.size(); ++i) out.push_back(r.number(a[i], JsonReader::item(where(key), i)));
    return out;
  }
  size_t size(const std::string& key) const { return r.array(at(key), where(key)).size(); }
  JsonFields sub(const std::string& key) const { return {r, at(key), where(key)}; }
  JsonFields item(const std::string& key, size_t i) const {
    return {r, r.array(at(key), where(key))[i], JsonReader::item(where(key), i)};
  }
  // A word of an enum: parse(text, out) false for anything else.
  template <class E>
  E word(const std::string& key, bool (*parse)(const std::string&, E&), const std::string& words) const {
    E out{};
    const std::string w = str(key);
    if (!parse(w, out)) r.fail(where(key), "'" + w + "' is not " + words);
    return out;
  }
  // A node id used as a key ("12") of this object.
  int id_key(const std::string& key) const {
    int id = 0;
    const char* end = key.data() + key.size();
    auto [p, ec] = std::from_chars(key.data(), end, id);
    if (ec != std::errc() || p != end) r.fail(place.empty() ? "(top level)" : place, "key '" + key + "' is not a node id");
    return id;
  }
};

}  // namespace tensegrity
