// The unit of work, as data: which model to check, simulate or search, with
// every override a command-line flag can make. A spec is also a file
// (docs/spec-format.md, format "tensegrity-spec"): `tensegrity run SPEC.json`
// does exactly what the equivalent flags do, every command's `--json`
// summary carries the spec it ran, and the output folder keeps it
// (spec.json), so that running that file again gives the same result files.
// The study layer (study.hpp) turns a spec into a record; a new option is one
// field here, one line in spec_file.cpp and one where the study uses it.
#pragma once

#include "solver/model/input_timing.hpp"
#include "solver/model/prestress_mode.hpp"
#include "solver/records/vocabulary.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity {

// Where a spec came from, so that a bad value is named as the user wrote it:
// a flag (`command line: --saturation-mode: ...`) or a field of a spec file
// (`run.json: saturation_mode: ...`).
struct SpecOrigin {
  std::string file = "command line";
  bool flags = true;
  // The place of `field` (a spec field name) in messages: "--saturation-mode"
  // or "saturation_mode".
  std::string place(const std::string& field) const;
  static SpecOrigin spec_file(const std::string& path) { return {path, false}; }
};

// What `tensegrity check` computes.
struct CheckSpec {
  std::string model;
  int frequencies = 10;
  double tolerance = 1e-6;
  bool form_finding = true;
  int form_finding_limit = 600;  // free coordinates above which form-finding is skipped (0: none)
  bool operator==(const CheckSpec&) const = default;
};

// Overrides of the model's analysis and control settings, shared by simulate
// and optimize; absent: the model's own.
struct AnalysisSpec {
  std::optional<int> prediction_horizon, control_horizon;
  std::optional<double> Q, R, time_step, end_time, newmark_alpha, newmark_delta;
  std::optional<InputTiming> input_timing;
  std::optional<PrestressMode> prestress;
  // The stroke of rest-length actuators, a fraction of the rest length in
  // (0, 1); kNoLimit: none (absent: the model's control.rest_length_stroke).
  std::optional<double> rest_length_stroke;
  std::string modes = "auto";   // all | auto | rule | a count (docs/modal-truncation.md)
  bool allow_mechanism = false;  // run a structure whose stiffness is not positive definite
  bool operator==(const AnalysisSpec&) const = default;
};

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// What `tensegrity simulate` runs.
struct CaseSpec {
  std::string model;
  AnalysisSpec analysis;
  Controller controller = Controller::Fmpc;
  std::optional<std::vector<std::string>> actuators;  // labels; absent: the model's control.actuators
  std::optional<double> saturation_N, saturation_m;    // kNoLimit: none
  std::optional<SaturationMode> saturation_mode;       // clip or qp (needs a limit)
  PlantKind plant = PlantKind::Linear;
  std::optional<double> objective_alpha, objective_beta;  // eq. 40
  std::string case_label;                              // empty: "fmpc n4,n11" / "uncontrolled"
  // Refuse (a failed run, exit 1) an FMPC whose nominal closed loop is
  // unstable (spectral radius > 1); off: warn and run it.
  bool require_stable = false;
  SpecOrigin origin;                                   // not part of the file
  bool operator==(const CaseSpec& o) const;            // origin aside
};

// What `tensegrity optimize` searches.
struct SearchSpec {
  std::string model;
  AnalysisSpec analysis;
  int count = 4;
  SearchMethod method = SearchMethod::Afsa;
  // Objective: eq. 40 (weights default to the model's) or one node's peak.
  bool node_max = false;
  std::optional<int> node;
  std::optional<double> alpha, beta;
  // AFSA (section 4); step and visual default by move units.
  int fish = 180, generations = 150, try_number = 5;
  std::optional<double> step, visual;
  double delta = 0.423;
  AfsaMoveUnits move_units = AfsaMoveUnits::Slots;
  AfsaCongestion congestion = AfsaCongestion::FoodShare;
  int stall_generations = 30;  // 0: off
  std::uint64_t seed = 1;
  int threads = 0;             // 0: every core
  std::optional<long> evaluations;         // random (default 1000; with compare: AFSA's count)
  std::uint64_t max_evaluations = 5'000'000;  // exhaustive refuses larger spaces
  // method auto: exhaustive while C(n, count) x the closed-loop runs each
  // placement costs (1, or the valid training scenarios) is at most this
  // many runs, greedy-swap above (docs/afsa.md "The method that scales").
  std::uint64_t enumeration_limit = 200'000;
  // Robust placement (docs/afsa.md "Robust placement"): every placement rated
  // by a criterion over scenarios of the uncertainty model; absent: the
  // nominal model only.
  std::optional<std::string> robust;              // mean | cvar:ALPHA | worst
  std::optional<int> scenarios, test_scenarios;   // absent: the uncertainty block's
  std::optional<std::string> uncertainty;         // a file whose uncertainty block replaces the model's
  std::optional<std::uint64_t> uncertainty_seed;  // absent: the block's
  std::optional<double> tau;                      // absent: the robust set's training value-at-risk
  double confidence = 0.95;                       // of the statement P(eq. 40 > tau) <= eps
  // The certificate against a bound (docs/afsa.md "A certificate against a
  // bound"): logdet or trace of the controllability Gramian, or off.
  std::string surrogate = "logdet";
  std::vector<SearchMethod> compare;  // also these methods on the same objective (--compare: all others)
  bool verify_nonlinear = false;
  int verify_count = 5;
  // A placement whose nominal closed loop is unstable rates +infinity without
  // its run (it would diverge, or drift away after the run's end); when none
  // is stable the search fails. Off: every placement is rated on its run.
  bool require_stable = true;
  // The persistent evaluation store (docs/store-format.md): values computed
  // once, read back by a resumed or a later search. Absent: store.sqlite in
  // the output folder; "": none. reuse_store: accept a store of another
  // program version or model.
  std::optional<std::string> store;
  bool reuse_store = false;
  SpecOrigin origin;
  bool operator==(const SearchSpec& o) const;
};

}  // namespace tensegrity
