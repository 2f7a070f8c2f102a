#include "solver/io/check_file.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/json_fields.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/json_reader.hpp"


namespace tensegrity {

namespace {


nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json stiffness_json(const StiffnessCheck& s) {
  return {{"evaluated", s.evaluated},
          {"message", s.message},
          {"min_eigenvalue_N_per_m", s.min_eigenvalue_N_per_m},
          {"max_eigenvalue_N_per_m", s.max_eigenvalue_N_per_m},
          {"tolerance_N_per_m", s.tolerance_N_per_m},
          {"nonpositive_eigenvalue_count", s.nonpositive_eigenvalue_count},
          {"positive_definite", s.positive_definite}};
}

nlohmann::json element_json(const ElementInfo& e) {
  return {{"element", e.element},
          {"label", e.label},
          {"name", e.name},
          {"kind", e.kind == MemberKind::Strut ? "strut" : "cable"},
          {"clustered", e.clustered},
          {"group", e.group},
          {"nodes", e.node_ids}};
}

nlohmann::json corrected_json(const CorrectedPrestress& c) {
  nlohmann::json j;
  j["status"] = to_string(c.status);
  j["message"] = c.message;
  if (!c.found()) return j;
  j["max_abs_change_N"] = c.max_abs_change_N;
  j["change_norm_N"] = c.change_norm_N;
  j["relative_change"] = c.relative_change;
  j["equilibrium_residual_max_N"] = c.equilibrium_residual_max_N;
  j["kkt_certified"] = c.kkt_certified;
  j["stiffness"] = stiffness_json(c.stiffness);
  j["min_stiffness_eigenvalue"] = c.stiffness.min_eigenvalue_N_per_m;
  if (c.frequencies_hz) j["frequencies_hz"] = *c.frequencies_hz;
  nlohmann::json elements = nlohmann::json::array();
  for (const auto& e : c.elements) {
    nlohmann::json x = element_json(e.element);
    x["given_N"] = e.given_N;
    x["corrected_N"] = e.corrected_N;
    elements.push_back(x);
  }
  j["elements"] = elements;
  return j;
}

nlohmann::json form_finding_json(const FormFindingRecord& f) {
  if (f.skipped) return {{"skipped", true}, {"unknown_count", f.unknown_count}, {"message", f.message}};
  nlohmann::json xyz = nlohmann::json::object();
  for (const auto& [id, x] : f.xyz) xyz[std::to_string(id)] = vec(x);
  return {{"converged", f.converged},
          {"message", f.message},
          {"unknown_count", f.unknown_count},
          {"held_count", f.held_count},
          {"initial_residual_max_N", f.initial_residual_max_N},
          {"residual_max_N", f.residual_max_N},
          {"residual_relative", f.residual_relative},
          {"max_node_movement_m", f.max_node_movement_m},
          {"max_movement_node", f.max_movement_node},
          {"iterations", f.iterations},
          {"xyz", xyz}};
}

// ---- reading

StiffnessCheck stiffness_from(const JsonFields& b) {
  StiffnessCheck s;
  s.evaluated = b.flag("evaluated");
  s.message = b.text("message");
  s.min_eigenvalue_N_per_m = b.num("min_eigenvalue_N_per_m");
  s.max_eigenvalue_N_per_m = b.num("max_eigenvalue_N_per_m");
  s.tolerance_N_per_m = b.num("tolerance_N_per_m");
  s.nonpositive_eigenvalue_count = b.integer("nonpositive_eigenvalue_count");
  s.positive_definite = b.flag("positive_definite");
  return s;
}

bool parse_member_kind(const std::string& text, MemberKind& out) {
  if (text != "strut" && text != "cable") return false;
  out = text == "strut" ? MemberKind::Strut : MemberKind::Cable;
  return true;
}

bool parse_status(const std::string& text, SelfStressStatus& out) {
  for (SelfStressStatus v : {SelfStressStatus::Found, SelfStressStatus::NotComputed, SelfStressStatus::NoSelfStress,
                             SelfStressStatus::NoSignFeasibleSelfStress, SelfStressStatus::ClosestIsZero,
                             SelfStressStatus::NotConverged})
    if (text == to_string(v)) {
      out = v;
      return true;
    }
  return false;
}

ElementInfo element_from(const JsonFields& b) {
  ElementInfo e;
  e.element = b.integer("element");
  e.label = b.text("label");
  e.name = b.text("name");
  e.kind = b.word("kind", parse_member_kind, "strut or cable");
  e.clustered = b.flag("clustered");
  e.group = b.text("group");
  for (double v : b.numbers("nodes")) e.node_ids.push_back(static_cast<int>(v));
  return e;
}

CorrectedPrestress corrected_from(const JsonFields& b, int dof_count) {
  CorrectedPrestress c;
  c.status = b.word("status", parse_status, "a status of the closest self-stress");
  c.message = b.text("message");
  if (!c.found()) return c;
  c.max_abs_change_N = b.num("max_abs_change_N");
  c.change_norm_N = b.num("change_norm_N");
  c.relative_change = b.num("relative_change");
  c.equilibrium_residual_max_N = b.num("equilibrium_residual_max_N");
  c.kkt_certified = b.flag("kkt_certified");
  c.stiffness = stiffness_from(b.sub("stiffness"));
  c.stiffness.dof_count = dof_count;  // not written: the check's own
  if (b.has("frequencies_hz")) c.frequencies_hz = b.numbers("frequencies_hz");
  for (size_t i = 0; i < b.size("elements"); ++i) {
    const JsonFields e = b.item("elements", i);
    c.elements.push_back({element_from(e), e.num("given_N"), e.num("corrected_N")});
  }
  return c;
}

FormFindingRecord form_finding_from(const JsonFields& b) {
  FormFindingRecord f;
  f.unknown_count = b.integer("unknown_count");
  f.message = b.text("message");
  if (b.has("skipped")) {
    f.skipped = b.flag("skipped");
    return f;
  }
  f.converged = b.flag("converged");
  f.held_count = b.integer("held_count");
  f.initial_residual_max_N = b.num("initial_residual_max_N");
  f.residual_max_N = b.num("residual_max_N");
  f.residual_relative = b.num("residual_relative");
  f.max_node_movement_m = b.num("max_node_movement_m");
  f.max_movement_node = b.integer("max_movement_node");
  f.iterations = b.integer("iterations");
  const JsonFields xyz = b.sub("xyz");
  for (const auto& item : xyz.o.items())
    f.xyz[xyz.id_key(item.key())] = b.r.vec3(item.value(), xyz.where(item.key()));
  return f;
}

}  // namespace

nlohmann::json to_json(const CheckReport& c) {
  nlohmann::json out;
  write_format(out, kCheckFormat, kCheckVersion);
  out["model"] = c.model;
  out["model_name"] = c.model_name;
  out["valid"] = true;
  const ElementCounts& n = c.counts;
  out["counts"] = {{"nodes", n.nodes},   {"free_nodes", n.free_nodes},           {"members", n.members},
                   {"struts", n.struts}, {"cables", n.cables},                   {"clustered_cables", n.clustered_cables},
                   {"segments", n.segments}};
  out["dof_count"] = c.dof_count;
  const EquilibriumCheck& eq = c.equilibrium;
  out["equilibrium_residual_max_N"] = eq.residual_max_N;
  out["equilibrium_residual_max_node"] = eq.residual_max_node_id;
  out["equilibrium_residual_norm_N"] = eq.residual_norm_N;
  out["equilibrium_residual_relative"] = eq.residual_relative;
  out["max_member_force_N"] = eq.max_member_force_N;
  out["equilibrium_tolerance_relative"] = c.tolerance;
  nlohmann::json residuals = nlohmann::json::array();
  for (const auto& r : eq.nodes) residuals.push_back({{"node", r.node_id}, {"force_N", vec(r.force_N)}, {"norm_N", r.norm_N}});
  out["equilibrium_residual_per_node"] = residuals;
  nlohmann::json offenders = nlohmann::json::array();
  for (const auto& s : c.sign_offenders) {
    nlohmann::json j = element_json(s.element);
    j["force_N"] = s.force_N;
    j["problem"] = s.problem;
    offenders.push_back(j);
  }
  out["signs_ok"] = c.signs_ok;
  out["sign_offenders"] = offenders;
  out["stiffness"] = stiffness_json(c.stiffness);
  out["min_stiffness_eigenvalue"] = c.stiffness.min_eigenvalue_N_per_m;
  out["stable"] = c.stable();
  out["frequencies_hz"] = c.frequencies_hz;
  out["rayleigh_a0_per_s"] = c.rayleigh_a0;
  out["rayleigh_a1_s"] = c.rayleigh_a1;
  const SubspaceCounts& sc = c.equilibrium_matrix;
  out["equilibrium_matrix"] = {{"rank", sc.equilibrium_matrix_rank},
                               {"self_stress_count", sc.self_stress_count},
                               {"mechanism_count", sc.mechanism_count},
                               {"rigid_body_mode_count", sc.rigid_body_mode_count},
                               {"internal_mechanism_count", sc.internal_mechanism_count},
                               {"smallest_singular_value", sc.smallest_singular_value},
                               {"largest_singular_value", sc.largest_singular_value}};
  out["corrected_prestress"] = c.corrected ? corrected_json(*c.corrected) : nlohmann::json(nullptr);
  if (c.form_finding) out["form_finding"] = form_finding_json(*c.form_finding);
  out["checks"] = {{"equilibrium", c.equilibrium_ok()}, {"signs", c.signs_ok}, {"stability", c.stable()}};
  out["passed"] = c.passed();
  return out;
}

CheckReport check_report_from_json(const nlohmann::json& j, const std::string& file) {
  const JsonReader r(file);
  read_format(r, j, kCheckFormat, {kCheckVersion}, "run check again to rewrite it");
  const JsonFields top(r, j);
  CheckReport c;
  c.model = top.str("model");
  c.model_name = top.str("model_name");
  const JsonFields n = top.sub("counts");
  c.counts = {n.integer("nodes"),  n.integer("free_nodes"),       n.integer("members"), n.integer("struts"),
              n.integer("cables"), n.integer("clustered_cables"), n.integer("segments")};
  c.dof_count = top.integer("dof_count");
  EquilibriumCheck& eq = c.equilibrium;
  eq.residual_max_N = top.num("equilibrium_residual_max_N");
  eq.residual_max_node_id = top.integer("equilibrium_residual_max_node");
  eq.residual_norm_N = top.num("equilibrium_residual_norm_N");
  eq.residual_relative = top.num("equilibrium_residual_relative");
  eq.max_member_force_N = top.num("max_member_force_N");
  c.tolerance = r.positive(top.at("equilibrium_tolerance_relative"), "equilibrium_tolerance_relative");
  for (size_t i = 0; i < top.size("equilibrium_residual_per_node"); ++i) {
    const JsonFields e = top.item("equilibrium_residual_per_node", i);
    eq.nodes.push_back({e.integer("node"), r.vec3(e.at("force_N"), e.where("force_N")), e.num("norm_N")});
  }
  c.signs_ok = top.flag("signs_ok");
  for (size_t i = 0; i < top.size("sign_offenders"); ++i) {
    const JsonFields e = top.item("sign_offenders", i);
    c.sign_offenders.push_back({element_from(e), e.num("force_N"), e.text("problem")});
  }
  c.stiffness = stiffness_from(top.sub("stiffness"));
  c.stiffness.dof_count = c.dof_count;
  c.frequencies_hz = top.numbers("frequencies_hz");
  c.rayleigh_a0 = top.num("rayleigh_a0_per_s");
  c.rayleigh_a1 = top.num("rayleigh_a1_s");
  const JsonFields em = top.sub("equilibrium_matrix");
  SubspaceCounts& sc = c.equilibrium_matrix;
  sc.equilibrium_matrix_rank = em.integer("rank");
  sc.self_stress_count = em.integer("self_stress_count");
  sc.mechanism_count = em.integer("mechanism_count");
  sc.rigid_body_mode_count = em.integer("rigid_body_mode_count");
  sc.internal_mechanism_count = em.integer("internal_mechanism_count");
  sc.smallest_singular_value = em.num("smallest_singular_value");
  sc.largest_singular_value = em.num("largest_singular_value");
  sc.free_dof_count = c.dof_count;  // not written: the check's own sizes
  sc.element_count = c.counts.members + c.counts.clustered_cables;
  if (!top.at("corrected_prestress").is_null()) c.corrected = corrected_from(top.sub("corrected_prestress"), c.dof_count);
  if (top.has("form_finding")) c.form_finding = form_finding_from(top.sub("form_finding"));
  // The verdicts are derived; a document whose verdicts disagree with its
  // numbers was not written by this program.
  const JsonFields checks = top.sub("checks");
  if (checks.flag("equilibrium") != c.equilibrium_ok() || checks.flag("signs") != c.signs_ok ||
      checks.flag("stability") != c.stable() || top.flag("passed") != c.passed() || top.flag("stable") != c.stable())
    r.fail("checks", "the verdicts do not follow from the numbers beside them");
  return c;
}

void write_check_file(const std::string& path, const CheckReport& report) {
  write_file_atomically(path, to_json(report).dump(2) + "\n");
}

CheckReport read_check_file(const std::string& path) { return check_report_from_json(read_json_file(path), path); }

}  // namespace tensegrity
