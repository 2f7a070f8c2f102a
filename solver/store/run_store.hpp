// The store a run uses (docs/store-format.md): the spec's or flag's path,
// else store.sqlite in the run's output folder; none when the path is ""
// (--no-store).
#pragma once

#include "solver/store/evaluation_store.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity::store {

// `path`: absent, the output folder's store.sqlite (the folder is made);
// "": none (nullptr). `models`: the model files the run's values are of
// (hashed here). `place` names where the path came from ("--store" or the
// spec file's "store"). Throws ModelError as EvaluationStore does.
std::unique_ptr<EvaluationStore> open_run_store(const std::optional<std::string>& path, bool reuse,
                                                const std::string& out_dir, const std::vector<std::string>& models,
                                                const std::string& place);

// What a summary says of the store: its path and this run's reads and computations.
nlohmann::json store_summary(const EvaluationStore& store);

}  // namespace tensegrity::store
