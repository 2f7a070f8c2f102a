#include "reports/collect.hpp"

#include "reports/html.hpp"
#include "solver/io/check_file.hpp"
#include "solver/io/study_file.hpp"
#include "solver/model/json_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tensegrity::reports {

int StructureReport::uncontrolled_case() const {
  for (size_t i = 0; i < cases.size(); ++i)
    if (!cases[i].controlled()) return static_cast<int>(i);
  return -1;
}

int StructureReport::fmpc_case(const std::vector<int>& nodes) const {
  std::vector<std::string> labels;
  for (int id : nodes) labels.push_back("n" + std::to_string(id));
  return fmpc_case(labels);
}

int StructureReport::fmpc_case(std::vector<std::string> actuators) const {
  std::sort(actuators.begin(), actuators.end());
  for (size_t i = 0; i < cases.size(); ++i) {
    if (!cases[i].controlled()) continue;
    auto a = cases[i].actuators();
    std::sort(a.begin(), a.end());
    if (a == actuators) return static_cast<int>(i);
  }
  return -1;
}

int StructureReport::best_optimization(int count) const {
  int best = -1;
  for (size_t i = 0; i < optimizations.size(); ++i) {
    const auto& o = optimizations[i];
    // A robust search's objective is a criterion over scenarios, not eq. 40.
    if (o.actuator_count != count || o.method() == SearchMethod::Exhaustive || o.robust) continue;
    if (best < 0 || o.best_objective() < optimizations[best].best_objective()) best = static_cast<int>(i);
  }
  return best;
}

double FrameSet::time_of(size_t i) const {
  if (i < times.size()) return times[i];
  return files.size() > 1 ? span_s * static_cast<double>(i) / static_cast<double>(files.size() - 1) : 0.0;
}

const StructureReport* ReportInput::by_role(const std::string& role) const {
  for (const auto& s : structures)
    if (s.paper_role == role) return &s;
  return nullptr;
}

std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) && static_cast<unsigned char>(c) < 128)
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "structure" : out;
}

namespace {

// Folders under `root` (itself included) holding a result.json or an
// optimize.json, sorted so that the report does not depend on directory order.
// A study's linear_vs_structure folder is not searched (its runs start from
// another prestress; add_study reads them as the structure's plant comparison).
std::vector<fs::path> run_folders(const fs::path& root) {
  std::vector<fs::path> out;
  auto consider = [&](const fs::path& p) {
    if (fs::exists(p / kResultFile) || fs::exists(p / kOptimizeFile)) out.push_back(p);
  };
  consider(root);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (!it->is_directory()) continue;
    if (it->path().filename() == kFramesDir || it->path().filename() == kPlantComparisonDir ||
        it->path().filename() == kSensitivityDir) {
      it.disable_recursion_pending();
      continue;
    }
    consider(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// sensitivity/<parameter>/<value>/ runs, by parameter then folder name
// (the runs' values are read from their records).
std::vector<StructureReport::SensitivityRun> read_sensitivity_runs(const fs::path& root) {
  std::vector<StructureReport::SensitivityRun> out;
  if (!fs::is_directory(root)) return out;
  std::vector<fs::path> folders;
  for (const auto& parameter : fs::directory_iterator(root))
    if (parameter.is_directory())
      for (const auto& value : fs::directory_iterator(parameter.path()))
        if (fs::exists(value.path() / kResultFile)) folders.push_back(value.path());
  std::sort(folders.begin(), folders.end());
  for (const auto& f : folders) out.push_back({f.parent_path().filename().string(), read_case(f.string(), false)});
  return out;
}

// Is `path` (an existing file) `root` or inside the folder `root`?
bool lies_within(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path r = fs::weakly_canonical(fs::absolute(root, ec), ec);
  auto a = r.begin(), b = p.begin();
  for (; a != r.end() && b != p.end() && *a == *b; ++a, ++b) {
  }
  return a == r.end() || (std::next(a) == r.end() && a->empty());
}

std::string resolve_model(const std::string& given, const std::vector<fs::path>& bases) {
  fs::path p(given);
  if (p.is_absolute() || fs::exists(p)) return p.string();
  for (const auto& b : bases)
    if (fs::exists(b / p)) return (b / p).string();
  return given;
}

std::string group_key(const std::string& model_path, const std::string& model_name) {
  std::error_code ec;
  if (fs::exists(model_path, ec)) return "file:" + fs::weakly_canonical(model_path, ec).string();
  return "name:" + model_name;
}

struct Collector {
  ReportInput in;
  std::vector<fs::path> model_roots;  // where a model may be read from
  std::map<std::string, size_t> index_of_group;
  std::vector<std::string> group_of;  // per structure

  StructureReport& structure_for(const std::string& key) {
    auto it = index_of_group.find(key);
    if (it != index_of_group.end()) return in.structures[it->second];
    index_of_group[key] = in.structures.size();
    group_of.push_back(key);
    in.structures.emplace_back();
    return in.structures.back();
  }

  // Adds the runs of `root` to `fixed` (a study structure) or to structures
  // grouped by model.
  void add_runs(const fs::path& root, const fs::path& study_dir, StructureReport* fixed) {
    if (fixed) add_animations(root, *fixed);
    for (const auto& dir : run_folders(root)) {
      std::vector<fs::path> bases{dir, study_dir};
      if (fs::exists(dir / kResultFile)) {
        CaseResult c = read_case(dir.string(), true);
        c.model = resolve_model(c.model, bases);
        StructureReport& s = fixed ? *fixed : structure_for(group_key(c.model, c.model_name()));
        if (s.dir.empty()) s.dir = (dir.has_parent_path() ? dir.parent_path() : dir).string();
        s.cases.push_back(std::move(c));
      }
      if (fs::exists(dir / kOptimizeFile)) {
        OptimizeResult o = read_optimize(dir.string());
        o.model = resolve_model(o.model, bases);
        StructureReport& s = fixed ? *fixed : structure_for(group_key(o.model, o.model_name));
        if (s.dir.empty()) s.dir = (dir.has_parent_path() ? dir.parent_path() : dir).string();
        s.optimizations.push_back(std::move(o));
      }
    }
  }

  // animation.json + frames/ folders under `root`.
  static void add_animations(const fs::path& root, StructureReport& s) {
    std::vector<fs::path> found;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it)
      if (it->is_regular_file() && it->path().filename() == kAnimationFileName) found.push_back(it->path());
    std::sort(found.begin(), found.end());
    for (const auto& file : found) {
      const AnimationIndex a = read_animation_index(file.string());
      FrameSet f;
      f.title = a.title.empty() ? file.parent_path().filename().string() : a.title;
      f.files = find_frames(file.parent_path().string());
      f.times = a.times_s;
      if (!f.times.empty() && f.times.size() != f.files.size())
        throw ModelError(file.string(), "times_s", std::to_string(f.times.size()) + " times for " +
                                                      std::to_string(f.files.size()) + " frames in " +
                                                      (file.parent_path() / "frames").string());
      f.case_dirs = a.cases;
      f.fps = a.fps;
      if (!f.files.empty()) s.animations.push_back(std::move(f));
    }
  }

  void add_study(const fs::path& dir) {
    const StudyFile study = read_study_file(dir.string());
    const std::string file = (dir / kStudyFileName).string();
    if (!study.title.empty()) in.title = study.title;
    in.metadata = study.metadata;
    for (size_t i = 0; i < study.structures.size(); ++i) {
      const StudyStructure& e = study.structures[i];
      const std::string place = JsonReader::item("structures", i);
      fs::path sdir = dir / e.dir;
      if (!fs::is_directory(sdir)) throw ModelError(file, JsonReader::child(place, "dir"), "no folder " + sdir.string());
      StructureReport& s = structure_for("study:" + sdir.string());
      s.dir = sdir.string();
      s.paper_role = e.paper_role;
      add_runs(sdir, dir, &s);
      if (fs::exists(sdir / kPlantComparisonDir / kPlantComparisonFile))
        s.plant_comparison = read_plant_comparison_runs((sdir / kPlantComparisonDir).string());
      s.sensitivity = read_sensitivity_runs(sdir / kSensitivityDir);
      if (!e.primary_case.empty()) {
        s.primary_folder = e.primary_case;
        bool found = false;
        for (const auto& c : s.cases) found = found || fs::path(c.dir).filename() == s.primary_folder;
        if (!found) throw ModelError(file, JsonReader::child(place, "primary_case"), "no case folder " + s.primary_folder);
      }
      s.plot_nodes = e.plot_nodes;
    }
  }
};

// Runs in reading order: uncontrolled first, then by actuator count and set.
void sort_cases(StructureReport& s) {
  std::stable_sort(s.cases.begin(), s.cases.end(), [](const CaseResult& a, const CaseResult& b) {
    if (a.controlled() != b.controlled()) return !a.controlled();
    if (a.result.actuators.size() != b.result.actuators.size()) return a.result.actuators.size() < b.result.actuators.size();
    return a.actuators() < b.actuators();
  });
  std::stable_sort(s.optimizations.begin(), s.optimizations.end(), [](const OptimizeResult& a, const OptimizeResult& b) {
    return std::make_tuple(a.actuator_count, a.fish(), a.generations()) <
           std::make_tuple(b.actuator_count, b.fish(), b.generations());
  });
  for (size_t k = 0; k < s.cases.size(); ++k)
    if (!s.primary_folder.empty() && fs::path(s.cases[k].dir).filename() == s.primary_folder)
      s.primary_case = static_cast<int>(k);
}

void complete(StructureReport& s, const CheckProvider& check, const std::vector<fs::path>& model_roots) {
  sort_cases(s);
  std::string model_path, model_name;
  if (!s.cases.empty()) {
    model_path = s.cases.front().model;
    model_name = s.cases.front().model_name();
  } else if (!s.optimizations.empty()) {
    model_path = s.optimizations.front().model;
    model_name = s.optimizations.front().model_name;
  }
  std::error_code ec;
  const bool allowed = std::any_of(model_roots.begin(), model_roots.end(),
                                   [&](const fs::path& root) { return lies_within(model_path, root); });
  if (allowed || !fs::exists(model_path, ec)) {
    s.model = summarize_model(model_path);
  } else {
    s.model.file = model_path;
    s.model.error = "it lies outside the result folders and was not passed with --model, so it is not read";
  }
  s.title = !s.model.name.empty() ? s.model.name : (!model_name.empty() ? model_name : model_path);

  std::vector<fs::path> places;
  if (!s.dir.empty()) places.emplace_back(s.dir);
  for (const auto& c : s.cases) places.emplace_back(c.dir);
  for (const auto& p : places) {
    if (!s.check && fs::exists(p / kCheckFile)) s.check = read_check_file((p / kCheckFile).string());
    if (s.picture.empty() && fs::exists(p / kPictureFile)) s.picture = (p / kPictureFile).string();
  }
  if (!s.check && check && s.model.loaded) {
    try {
      s.check = check(model_path);
    } catch (const std::exception& e) {
      s.check_error = std::string("checks not computed: ") + e.what();
    }
  }
  for (const auto& c : s.cases)
    if (!c.frames.empty())
      s.animations.push_back({c.label(), c.frames, {}, c.span_s(), {fs::path(c.dir).filename().string()}, 0.0});
  int unc = s.uncontrolled_case();
  if (s.picture.empty()) {
    const auto& c = unc >= 0 ? s.cases[unc] : (s.cases.empty() ? CaseResult{} : s.cases.front());
    if (!c.frames.empty()) s.picture = c.frames.front();
  }

  if (s.primary_case < 0) {  // the FMPC run with the lowest objective
    for (size_t k = 0; k < s.cases.size(); ++k) {
      if (!s.cases[k].controlled()) continue;
      if (s.primary_case < 0 || s.cases[k].objective() < s.cases[s.primary_case].objective())
        s.primary_case = static_cast<int>(k);
    }
  }
  if (s.plot_nodes.empty()) {  // the four observed nodes that move most
    int ref = unc >= 0 ? unc : s.primary_case;
    if (ref >= 0) {
      std::vector<std::pair<double, int>> by_max;
      for (int id : s.cases[ref].observed_nodes()) by_max.push_back({-s.cases[ref].max_abs(id), id});
      std::sort(by_max.begin(), by_max.end());
      for (size_t k = 0; k < by_max.size() && k < 4; ++k) s.plot_nodes.push_back(by_max[k].second);
      std::sort(s.plot_nodes.begin(), s.plot_nodes.end());
    }
  }
}

}  // namespace

ReportInput collect_report(const std::vector<std::string>& dirs, const CheckProvider& check,
                           const std::vector<std::string>& models) {
  Collector col;
  for (const auto& d : dirs) col.model_roots.emplace_back(d);
  for (const auto& m : models) col.model_roots.emplace_back(m);
  for (const auto& d : dirs) {
    fs::path dir(d);
    if (!fs::is_directory(dir)) throw ModelError(d, "", "not a folder");
    size_t before = col.in.structures.size();
    size_t runs_before = 0;
    for (const auto& s : col.in.structures) runs_before += s.cases.size() + s.optimizations.size();
    if (fs::exists(dir / kStudyFileName)) col.add_study(dir);
    else col.add_runs(dir, dir, nullptr);
    size_t runs_after = 0;
    for (const auto& s : col.in.structures) runs_after += s.cases.size() + s.optimizations.size();
    if (runs_after == runs_before && col.in.structures.size() == before)
      throw ModelError(d, "", "no result.json or optimize.json in this folder or below it");
  }
  std::set<std::string> used;
  for (auto& s : col.in.structures) {
    complete(s, check, col.model_roots);
    std::string key = slug(s.title);
    for (int n = 2; used.count(key); ++n) key = slug(s.title) + "-" + std::to_string(n);
    used.insert(key);
    s.key = key;
  }
  return col.in;
}

}  // namespace tensegrity::reports
