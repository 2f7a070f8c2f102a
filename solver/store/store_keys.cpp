#include "solver/store/store_keys.hpp"

#include "solver/store/content_hash.hpp"

namespace tensegrity::store {

namespace {

// The spec with every field that only chooses which placements are asked
// for (or how the result is reported) at its default.
SearchSpec value_fields(const SearchSpec& s) {
  SearchSpec k = s;
  const SearchSpec d;
  k.model.clear();
  k.count = d.count;
  k.method = d.method;
  k.fish = d.fish;
  k.generations = d.generations;
  k.try_number = d.try_number;
  k.step = d.step;
  k.visual = d.visual;
  k.delta = d.delta;
  k.move_units = d.move_units;
  k.congestion = d.congestion;
  k.stall_generations = d.stall_generations;
  k.seed = d.seed;
  k.threads = d.threads;
  k.evaluations = d.evaluations;
  k.max_evaluations = d.max_evaluations;
  k.enumeration_limit = d.enumeration_limit;
  k.test_scenarios = d.test_scenarios;
  k.tau = d.tau;
  k.confidence = d.confidence;
  k.surrogate = d.surrogate;
  k.compare = d.compare;
  k.verify_nonlinear = d.verify_nonlinear;
  k.verify_count = d.verify_count;
  k.store = d.store;
  k.reuse_store = d.reuse_store;
  return k;
}

}  // namespace

nlohmann::json nominal_context(const SearchSpec& spec, const std::string& model_sha256) {
  SearchSpec k = value_fields(spec);
  k.robust.reset();
  k.scenarios.reset();
  k.uncertainty.reset();
  k.uncertainty_seed.reset();
  nlohmann::json j = to_json(k);
  j.erase("model");
  return {{"value", "nominal placement objective"}, {"model_sha256", model_sha256}, {"spec", j}};
}

nlohmann::json robust_context(const SearchSpec& spec, const std::string& model_sha256,
                              const std::string& uncertainty_sha256) {
  SearchSpec k = value_fields(spec);
  k.uncertainty.reset();
  nlohmann::json j = to_json(k);
  j.erase("model");
  nlohmann::json out = {{"value", "robust placement criterion"}, {"model_sha256", model_sha256}, {"spec", j}};
  if (!uncertainty_sha256.empty()) out["uncertainty_sha256"] = uncertainty_sha256;
  return out;
}

std::string point_hash(const AnySpec& spec, const std::string& model_sha256) {
  nlohmann::json j = std::visit(
      [](auto s) {
        if constexpr (std::is_same_v<decltype(s), SearchSpec>) {
          s.threads = 0;  // SearchSpec's default
          s.store.reset();
          s.reuse_store = false;
        }
        s.model.clear();
        return to_json(s);
      },
      spec);
  j.erase("model");
  return sha256_hex(nlohmann::json{{"value", "sweep point figures"}, {"model_sha256", model_sha256}, {"spec", j}}.dump());
}

std::string placement_key(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& l : labels) out += (out.empty() ? "" : " ") + l;
  return out;
}

placement::Objective through_store(EvaluationStore& store, EvaluationStore::Context context,
                                   std::function<std::string(const placement::Placement&)> key,
                                   std::function<StoredValue(const placement::Placement&)> compute,
                                   std::function<void(const StoredValue&)> on_read) {
  return [&store, context, key = std::move(key), compute = std::move(compute),
          on_read = std::move(on_read)](const placement::Placement& p) {
    const std::string k = key(p);
    if (const auto v = store.find(context, k)) {
      if (on_read) on_read(*v);
      return v->value;
    }
    const StoredValue v = compute(p);
    store.put(context, k, v);
    return v.value;
  };
}

}  // namespace tensegrity::store
