#include "app/run_outputs.hpp"

#include "app/command.hpp"
#include "app/progress.hpp"
#include "solver/control/closed_loop_stability.hpp"
#include "solver/io/check_file.hpp"
#include "solver/io/file_names.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/io/result_files.hpp"
#include "solver/distributed/work_farm.hpp"
#include "solver/io/spec_file.hpp"
#include "solver/store/run_store.hpp"
#include "solver/study/study.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace tensegrity::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::function<void(const std::string&)> notes(const OutputStyle& output) {
  if (!output.progress()) return {};
  return [](const std::string& line) { std::cerr << line << "\n"; };
}

// Warnings are shown whatever the verbosity (--quiet included).
std::function<void(const std::string&)> warnings() {
  return [](const std::string& line) { std::cerr << line << "\n"; };
}

// ---- check

void print_check(const CheckReport& r) {
  auto yes = [](bool b) { return b ? "pass" : "FAIL"; };
  const ElementCounts& c = r.counts;
  std::printf("%s (%s)\n", r.model_name.c_str(), r.model.c_str());
  std::printf("  %d nodes (%d free), %d free DOFs; %d members (%d struts, %d cables)", c.nodes, c.free_nodes,
              r.dof_count, c.members, c.struts, c.members - c.struts);
  if (c.clustered_cables > 0)
    std::printf(" and %d clustered cables over %d segments", c.clustered_cables, c.segments - c.members);
  std::printf("\n");
  const SubspaceCounts& eq = r.equilibrium_matrix;
  std::printf("  equilibrium matrix: rank %d, %d self-stress state(s), %d mechanism(s) (%d rigid-body)\n",
              eq.equilibrium_matrix_rank, eq.self_stress_count, eq.mechanism_count, eq.rigid_body_mode_count);
  std::printf("  [%s] equilibrium: max residual %.6g N at node %d (%.3g of the largest force %.6g N; tolerance %.1g)\n",
              yes(r.equilibrium_ok()), r.equilibrium.residual_max_N, r.equilibrium.residual_max_node_id,
              r.equilibrium.residual_relative, r.equilibrium.max_member_force_N, r.tolerance);
  std::printf("  [%s] signs: %zu offender(s)\n", yes(r.signs_ok), r.sign_offenders.size());
  for (const auto& s : r.sign_offenders)
    std::printf("         %s: %s (%.6g N)\n", s.element.label.c_str(), s.problem.c_str(), s.force_N);
  std::printf("  [%s] stability: min stiffness eigenvalue %.6g N/m (%d non-positive)\n", yes(r.stable()),
              r.stiffness.min_eigenvalue_N_per_m, r.stiffness.nonpositive_eigenvalue_count);
  if (!r.frequencies_hz.empty()) {
    std::printf("  frequencies (Hz):");
    for (double f : r.frequencies_hz) std::printf(" %.4g", f);
    std::printf("\n");
  }
  if (r.corrected && r.corrected->found()) {
    const CorrectedPrestress& cp = *r.corrected;
    std::printf("  closest self-equilibrated prestress: moves the given forces by max %.6g N (relative %.3g); "
                "its residual %.3g N, min stiffness eigenvalue %.6g N/m\n",
                cp.max_abs_change_N, cp.relative_change, cp.equilibrium_residual_max_N,
                cp.stiffness.min_eigenvalue_N_per_m);
  } else if (r.corrected) {
    std::printf("  closest self-equilibrated prestress: none (%s)\n", r.corrected->message.c_str());
  }
  if (r.form_finding && r.form_finding->skipped) {
    std::printf("  form-finding: %s\n", r.form_finding->message.c_str());
  } else if (r.form_finding) {
    const FormFindingRecord& ff = *r.form_finding;
    std::printf("  form-finding (given forces, %d coordinates free, %d held): %s; residual %.3g N, max node movement "
                "%.6g m (node %d)\n",
                ff.unknown_count, ff.held_count, ff.message.c_str(), ff.residual_max_N, ff.max_node_movement_m,
                ff.max_movement_node);
  }
  std::printf("  => %s\n", r.passed() ? "all checks pass" : "some checks FAIL");
}

// ---- simulate

nlohmann::json case_summary(const CaseSpec& spec, const CaseOutcome& c, const std::string& out, double seconds) {
  const SimulationResult& r = c.record.result;
  nlohmann::json j = summary_json("simulate");
  j["model"] = spec.model;
  j["model_name"] = r.model_name;
  j["case"] = r.case_label;
  j["controller"] = controller_name(r.controller);
  j["plant"] = plant_kind_name(r.plant);
  j["prestress"] = prestress_mode_name(c.prestress);
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step_s;
  j["objective"] = r.objective;
  j["uncontrolled_objective"] = r.uncontrolled_objective.value_or(r.objective);
  if (r.nonlinear) j["linear_model_objective"] = r.nonlinear->linear_model_objective;
  j["validity"] = verdict_name(r.validity ? r.validity->overall() : Verdict::Pass);
  if (r.fmpc && r.fmpc->closed_loop_spectral_radius) {
    j["closed_loop_spectral_radius"] = *r.fmpc->closed_loop_spectral_radius;
    j["closed_loop_stable"] = stable_spectral_radius(*r.fmpc->closed_loop_spectral_radius);
  }
  if (r.rest_length_stroke) j["rest_length_stroke"] = *r.rest_length_stroke;
  nlohmann::json acts = nlohmann::json::array();
  for (const auto& a : r.actuators)
    acts.push_back({{"label", a.label},
                    {"unit", a.unit()},
                    {"peak", a.peak},
                    {"rms", a.rms},
                    {"limit", a.limit ? nlohmann::json(*a.limit) : nlohmann::json(nullptr)},
                    {"samples_at_limit", a.samples_at_limit}});
  j["actuators"] = acts;
  j["out"] = out;
  j["files"] = {{"result", (fs::path(out) / kResultFile).string()}, {"history", (fs::path(out) / r.history).string()}};
  j["seconds"] = seconds;
  j["spec"] = to_json(spec);
  return j;
}

void print_case(const CaseOutcome& c, const std::string& out, double seconds) {
  const SimulationResult& r = c.record.result;
  std::printf("%s: %s, %d steps of %g s\n", r.model_name.c_str(), r.case_label.c_str(), r.steps, r.time_step_s);
  std::printf("plant: %s, prestress %s\n", plant_kind_name(r.plant), prestress_mode_name(c.prestress));
  if (c.truncated)
    std::printf("linear model: %d of %d modes (cut-off %.4g Hz) with the static correction (--modes %s)\n",
                c.retained_modes, c.dofs, c.cutoff_hz, c.modes.c_str());
  std::printf("objective (eq. 40): %.6g", r.objective);
  if (r.controlled()) std::printf("  (uncontrolled %.6g)", r.uncontrolled_objective.value_or(r.objective));
  if (r.nonlinear) std::printf("  (linear model %.6g)", r.nonlinear->linear_model_objective);
  std::printf("\n");
  std::printf("validity: %s\n", verdict_name(r.validity ? r.validity->overall() : Verdict::Pass));
  if (r.fmpc && r.fmpc->closed_loop_spectral_radius)
    std::printf("closed loop: spectral radius %.6g (%s)\n", *r.fmpc->closed_loop_spectral_radius,
                stable_spectral_radius(*r.fmpc->closed_loop_spectral_radius) ? "stable" : "UNSTABLE");
  for (const auto& a : r.actuators) {
    std::printf("actuator %s: peak %.6g %s, rms %.6g %s", a.label.c_str(), a.peak, a.unit(), a.rms, a.unit());
    if (a.limit && a.samples_at_limit > 0) {
      const std::optional<double> stroke = a.stroke_limit_m(r.rest_length_stroke);
      std::printf(", at its limit %.6g %s%s in %d of %d samples", *a.limit, a.unit(),
                  stroke && *stroke <= *a.limit ? " (the stroke)" : "", a.samples_at_limit, r.steps + 1);
    }
    std::printf("\n");
  }
  std::printf("wrote %s and %s (%.3f s)\n", (fs::path(out) / kResultFile).string().c_str(),
              (fs::path(out) / r.history).string().c_str(), seconds);
}

// ---- optimize

nlohmann::json method_summary(const MethodRun& r) {
  return {{"method", search_method_name(r.method)}, {"best_objective", r.best_objective}, {"evaluations", r.evaluations},
          {"cache_hits", r.cache_hits},            {"seconds", r.wall_time_s}};
}

std::string joined(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& l : labels) out += (out.empty() ? "" : " ") + l;
  return out;
}

nlohmann::json rated_summary(const RatedPlacement& p) {
  return {{"actuators", p.actuators},
          {"criterion", json_number(p.criterion)},
          {"nominal_objective", json_number(p.nominal)},
          {"mean", json_number(p.distribution.mean)},
          {"worst", json_number(p.distribution.worst)}};
}

// What the --json summary says of a robust search: the sets side by side on
// the test scenarios and the statement (optimize.json has every scenario).
nlohmann::json robust_summary(const RobustRecord& r) {
  nlohmann::json j{{"criterion", r.criterion},
                   {"training_scenarios", r.training.scenarios.size()},
                   {"training_valid", r.training.valid_count()},
                   {"test_scenarios", r.test.scenarios.size()},
                   {"test_valid", r.test.valid_count()},
                   {"robust_set", rated_summary(r.robust_set)},
                   {"nominal_set", rated_summary(r.nominal_set)},
                   {"robust_loss_under_nominal_relative", json_number(r.robust_loss_under_nominal_relative)},
                   {"nominal_loss_under_robust_relative", json_number(r.nominal_loss_under_robust_relative)},
                   {"statement",
                    {{"tau", json_number(r.statement.tau)},
                     {"upper", json_number(r.statement.upper)},
                     {"confidence", r.statement.confidence},
                     {"scenarios", r.statement.scenarios},
                     {"exceedances", r.statement.exceedances},
                     {"invalid", r.statement.invalid},
                     {"text", r.statement.text}}}};
  if (r.model_set) j["model_set"] = rated_summary(*r.model_set);
  return j;
}

nlohmann::json certificate_summary(const CertificateRecord& c) {
  return {{"surrogate", c.surrogate},     {"bound_is_on", "the surrogate, not eq. 40"},
          {"modes", c.modes},             {"chosen_value", json_number(c.chosen_value)},
          {"bound", json_number(c.bound)}, {"gap", json_number(c.gap)}};
}

nlohmann::json search_summary(const SearchSpec& spec, const SearchRecord& r, const std::string& out) {
  nlohmann::json j = summary_json("optimize");
  j["model"] = spec.model;
  j["model_name"] = r.model_name;
  j["actuator_count"] = r.actuator_count;
  j["best_actuators"] = r.result.best;
  j.update(method_summary(r.result));
  nlohmann::json comparison = nlohmann::json::array();
  for (size_t k = 1; k < r.comparison.size(); ++k) comparison.push_back(method_summary(r.comparison[k]));
  j["comparison"] = comparison;
  if (r.verification) j["verification"] = to_json(r).at("verification");
  if (r.best_run && r.best_run->closed_loop_spectral_radius)
    j["best_closed_loop_spectral_radius"] = *r.best_run->closed_loop_spectral_radius;
  if (r.settings.unstable_placements) j["unstable_placements"] = *r.settings.unstable_placements;
  if (r.settings.method_requested) j["method_requested"] = search_method_name(*r.settings.method_requested);
  if (r.robust) j["robust"] = robust_summary(*r.robust);
  if (r.certificate) j["certificate"] = certificate_summary(*r.certificate);
  j["out"] = out;
  j["files"] = {{"optimize", (fs::path(out) / kOptimizeFile).string()}};
  j["spec"] = to_json(spec);
  return j;
}

void print_robust(const RobustRecord& r) {
  const RatedPlacement &a = r.robust_set, &b = r.nominal_set;
  std::printf("on %zu test scenarios (%s of eq. 40; %d valid): robust set %s %.6g (nominal model %.6g), nominal set "
              "%s %.6g (nominal model %.6g)",
              r.test.scenarios.size(), r.criterion.c_str(), r.test.valid_count(), joined(a.actuators).c_str(),
              a.criterion, a.nominal, joined(b.actuators).c_str(), b.criterion, b.nominal);
  if (r.model_set)
    std::printf(", the model's actuators %s %.6g (nominal model %.6g)", joined(r.model_set->actuators).c_str(),
                r.model_set->criterion, r.model_set->nominal);
  std::printf("\n  the robust set gives up %.3g %% on the nominal model, the nominal set %.3g %% under %s\n",
              100.0 * r.robust_loss_under_nominal_relative, 100.0 * r.nominal_loss_under_robust_relative,
              r.criterion.c_str());
  std::printf("  %s\n", r.statement.text.c_str());
}

void print_search(const SearchRecord& r) {
  const char* what = r.robust ? r.robust->criterion.c_str() : "objective";
  std::printf("%s%s: actuators %s, %s %.6g (%ld evaluations, %ld cache hits, %.2f s)\n", r.robust ? "robust " : "",
              search_method_name(r.result.method), joined(r.result.best).c_str(), what, r.result.best_objective,
              r.result.evaluations, r.result.cache_hits, r.result.wall_time_s);
  if (r.robust && r.best_run) std::printf("  eq. 40 on the nominal model %.6g\n", r.best_run->objective);
  if (r.best_run && r.best_run->closed_loop_spectral_radius) {
    std::printf("closed loop of the best: spectral radius %.6g (%s)", *r.best_run->closed_loop_spectral_radius,
                stable_spectral_radius(*r.best_run->closed_loop_spectral_radius) ? "stable" : "UNSTABLE");
    if (r.settings.unstable_placements)
      std::printf("; %ld placement(s) with an unstable closed loop rated +inf", *r.settings.unstable_placements);
    std::printf("\n");
  }
  for (size_t k = 1; k < r.comparison.size(); ++k) {
    const MethodRun& c = r.comparison[k];
    std::printf("  %s: %s %.6g (%ld evaluations, %.2f s)\n", search_method_name(c.method), what, c.best_objective,
                c.evaluations, c.wall_time_s);
  }
  if (r.robust) print_robust(*r.robust);
  if (r.certificate) {
    const CertificateRecord& c = *r.certificate;
    std::printf("certificate (%s of the controllability Gramian over %d modes; a bound on the surrogate, not on "
                "eq. 40): this set %.6g, bound %.6g, gap %.4g%s\n",
                c.surrogate.c_str(), c.modes, c.chosen_value, c.bound, c.gap,
                c.relaxation_converged ? "" : " (relaxation not converged; the bound holds)");
  }
}

}  // namespace

int run_check_spec(const CheckSpec& spec, const OutputStyle& output) {
  StudyProgress progress;
  progress.warning = warnings();
  const CheckReport report = check(spec, progress);
  if (output.json) {
    nlohmann::json j = to_json(report);
    j["spec"] = to_json(spec);
    print_json(j);
  } else if (output.text() || !report.passed()) {
    print_check(report);  // --quiet: the text only when a check fails
  }
  return report.passed() ? kExitOk : kExitCheckFailed;
}

int run_case_spec(const CaseSpec& spec, const std::string& out, const OutputStyle& output) {
  const auto t0 = Clock::now();
  ProgressReporter bar("simulate", "steps", !output.progress());
  StudyProgress progress;
  progress.steps = bar.counter();
  progress.note = notes(output);
  progress.warning = warnings();
  const CaseOutcome c = simulate(spec, progress);
  write_simulation(out, c.record);
  write_spec_file((fs::path(out) / kSpecFile).string(), spec);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (output.json) print_json(case_summary(spec, c, out, seconds));
  else if (output.text()) print_case(c, out, seconds);
  return kExitOk;
}

namespace {

// A worker rank of `mpirun -np N tensegrity optimize`: the same study built,
// then placements computed for rank 0 until it is done; nothing printed or
// written (rank 0 reports a bad input).
int serve_search(const SearchSpec& spec) {
  std::unique_ptr<SearchStudy> study;
  bool ok = true;
  try {
    study = std::make_unique<SearchStudy>(spec, StudyProgress{});
  } catch (const std::exception&) {
    ok = false;
  }
  if (!distributed::all_ready(ok)) return ok ? kExitOk : kExitBadInput;
  distributed::serve([&study](const std::string& item) { return study->evaluate_item(item); });
  return kExitOk;
}

}  // namespace

int run_search_spec(const SearchSpec& spec, const std::string& out, const OutputStyle& output) {
  const distributed::World& world = distributed::world();
  if (!world.leader()) return serve_search(spec);
  std::map<SearchMethod, std::unique_ptr<ProgressReporter>> bars;
  StudyProgress progress;
  progress.note = notes(output);
  progress.warning = warnings();
  progress.search = [&bars, quiet = output.quiet](SearchMethod m, long done, long total, double best) {
    auto& bar = bars[m];
    if (!bar) {
      const std::string unit = history_step_name(m);
      bar = std::make_unique<ProgressReporter>(std::string("optimize ") + search_method_name(m),
                                               unit == "generation" ? "generations" : unit, quiet);
    }
    (*bar)(done, total, best);
  };
  // The study first: bad input is refused before the output folder or its store is made.
  std::unique_ptr<SearchStudy> study;
  std::unique_ptr<store::EvaluationStore> st;
  std::exception_ptr error;
  try {
    study = std::make_unique<SearchStudy>(spec, progress);
    st = store::open_run_store(spec.store, spec.reuse_store, out, {spec.model}, spec.origin.place("store"));
  } catch (...) {
    error = std::current_exception();
  }
  if (!distributed::all_ready(!error)) {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error("optimize: a worker rank could not build the study (does every rank see the same files?)");
  }
  // Under mpirun the placements of each block go to the ranks (rank 0 works too).
  std::unique_ptr<distributed::MpiFarm> farm;
  if (world.distributed()) {
    farm = std::make_unique<distributed::MpiFarm>([&study](const std::string& item) { return study->evaluate_item(item); });
    study->distribute(farm.get());
  }
  study->persist_in(st.get());
  const SearchRecord r = study->run(spec, nullptr, progress);
  farm.reset();  // the workers stop
  if (r.verification && !output.json && !output.quiet)
    std::printf("nonlinear check of the %zu best: the linear best is %s on the structure (rank correlation %.3f)\n",
                r.verification->placements.size(), r.verification->best_holds ? "also the best" : "NOT the best",
                r.verification->spearman);
  write_optimize_file(out, r);
  write_spec_file((fs::path(out) / kSpecFile).string(), spec);
  if (output.json) {
    nlohmann::json j = search_summary(spec, r, out);
    if (st) j["store"] = store::store_summary(*st);
    print_json(j);
  } else if (!output.quiet) {
    print_search(r);
    if (st) {
      const store::StoreCounts c = st->counts();
      std::printf("store %s: %ld value(s) read, %ld computed\n", st->path().c_str(), c.values_read, c.values_computed);
    }
  }
  return kExitOk;
}

}  // namespace tensegrity::app
