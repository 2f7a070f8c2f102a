// What decides a stored value (evaluation_store.hpp), as the JSON whose
// SHA-256 is its context, and the key of a placement in it:
// - a nominal placement objective: the model file's SHA-256 and the search
//   spec's analysis, objective (eq. 40 weights or node-max node) and
//   require_stable; not the method, its seed or settings, the actuator count
//   or the thread count, which change which placements are asked for, never
//   a placement's value;
// - a robust one: the same and the criterion, the training scenarios (count,
//   seed) and the uncertainty file's SHA-256 when one replaces the model's;
// - a sweep point's key figures: the point's whole spec, the model named by
//   its SHA-256 and the thread count and store left out.
// A spec field that decides values and is not reset here is in the context
// by default: a new field costs misses, never a stale value.
#pragma once

#include "solver/io/spec_file.hpp"
#include "solver/placement/placement_search.hpp"
#include "solver/store/evaluation_store.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace tensegrity::store {

nlohmann::json nominal_context(const SearchSpec& spec, const std::string& model_sha256);
// uncertainty_sha256: of spec.uncertainty's file, empty when the model's block is used.
nlohmann::json robust_context(const SearchSpec& spec, const std::string& model_sha256,
                              const std::string& uncertainty_sha256);
std::string point_hash(const AnySpec& spec, const std::string& model_sha256);

// A placement's key: its actuator labels in the model's candidate order, space separated ("" uncontrolled).
std::string placement_key(const std::vector<std::string>& labels);

// An objective through the store: a placement found in `context` is read
// (`on_read` sees it, e.g. to count an unstable one), any other computed
// once and written.
placement::Objective through_store(EvaluationStore& store, EvaluationStore::Context context,
                                   std::function<std::string(const placement::Placement&)> key,
                                   std::function<StoredValue(const placement::Placement&)> compute,
                                   std::function<void(const StoredValue&)> on_read = {});

}  // namespace tensegrity::store
