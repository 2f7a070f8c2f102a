// Would the numbers of a run hold on the real structure? The checks every
// run carries (the Validity record, solver/records/validity_record.hpp) (docs/nonlinear.md, "Validity checks"), each with a documented
// pass / warn threshold:
//  - members whose force crosses zero: cables that go slack (force <= 0) and
//    struts that go into tension (force >= 0), which the linear model cannot
//    represent: which, for how many steps, from when;
//  - the peak displacement of a free node relative to the structure's size
//    (the largest extent of its bounding box): small-displacement theory;
//  - the peak member strain |t| / (E A) over the run: elastic range;
//  - for a run on the nonlinear plant, the largest difference between its
//    response and the linear one of the observed nodes, relative to the
//    linear peak.
#pragma once

#include "solver/control/closed_loop.hpp"
#include "solver/model/model.hpp"
#include "solver/records/validity_record.hpp"

#include <string>
#include <vector>

namespace tensegrity {

// `run` must carry its history (q with the static offset, element forces);
// `report_nodes` are the node indices of the free DOF rows q is over (the
// DofMap order), `linear` (optional) the same controller's run on the linear
// plant, `observation` the rows the linear difference is measured on.
Validity assess_validity(const Model& model, const RunResult& run, double time_step,
                         const Observation& observation, const RunResult* linear,
                         const ValidityThresholds& thresholds = {});

}  // namespace tensegrity
