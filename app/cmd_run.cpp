// `tensegrity run SPEC.json [--out DIR]`: the unit of work a spec file
// describes (docs/spec-format.md), exactly as the equivalent flags of
// `check`, `simulate` or `optimize` run it, with the same files and summary.
#include "app/command.hpp"
#include "app/options.hpp"
#include "app/output_style.hpp"
#include "app/run_outputs.hpp"
#include "solver/distributed/work_farm.hpp"
#include "solver/io/spec_file.hpp"

#include <memory>
#include <type_traits>

namespace tensegrity::app {
namespace {

struct RunFlags {
  std::string spec, out;
  OutputStyle output;
};

int run_spec(const RunFlags& f) {
  const AnySpec spec = read_spec_file(f.spec);
  // Under mpirun only an optimize spec shares its work; any other runs on rank 0.
  if (!distributed::world().leader() && !std::holds_alternative<SearchSpec>(spec)) return kExitOk;
  return std::visit(
      [&](const auto& s) -> int {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, CheckSpec>) {
          return run_check_spec(s, f.output);
        } else {
          if (f.out.empty())
            throw ModelError(kCommandLine, "--out", std::string("a ") + spec_kind(spec) + " spec writes files: give --out DIR");
          if constexpr (std::is_same_v<T, CaseSpec>) return run_case_spec(s, f.out, f.output);
          else return run_search_spec(s, f.out, f.output);
        }
      },
      spec);
}

RegisterCommand reg("run", "Run a spec file (check, simulate or optimize) as its flags would",
                    [](CLI::App& sub) -> std::function<int()> {
                      auto o = std::make_shared<RunFlags>();
                      sub.add_option("SPEC", o->spec, "Spec file (JSON, docs/spec-format.md)")->required();
                      sub.add_option("--out,-o", o->out, "Output directory (simulate and optimize specs)");
                      o->output.add(sub);
                      return [o] { return run_spec(*o); };
                    },
                    25);

}  // namespace
}  // namespace tensegrity::app
