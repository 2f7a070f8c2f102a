#include "reports/paper_glossary.hpp"

namespace tensegrity::reports {

const std::vector<std::pair<std::string, std::string>>& paper_glossary() {
  static const std::vector<std::pair<std::string, std::string>> terms = {
      {"Standard / clustered tensegrity",
       "Struts in compression held by cables in tension; in a clustered one some cables run continuously over "
       "frictionless pulleys at nodes, so all segments of such a cable carry one force (paper section 2)."},
      {"Prestress", "The member forces the structure carries at rest. \u201cAs given\u201d: the paper's tabulated "
                    "forces on our geometry (not in equilibrium there); \u201csettled\u201d: the members built with "
                    "the rest lengths of those forces and released to their static equilibrium."},
      {"Linear model", "M q'' + C q' + K q = L1 p + L2 u about a prestress state (eq. 4); \u201cthe structure\u201d "
                       "is the geometrically nonlinear plant (exact bar kinematics) the same controller drives."},
      {"FMPC", "Fast model predictive control: predictions over the horizon from Newmark-beta transients instead of "
               "matrix exponentials (eqs. 12-34); the input minimises Y'QY + U'RU (eq. 28)."},
      {"Np, Nc", "Prediction and control horizons of FMPC, in time steps."},
      {"Q, R", "FMPC's weights on the predicted outputs and on the inputs (eq. 28)."},
      {"Input limit (saturation)", "The largest actuator force allowed; clipped or solved as a box-constrained QP."},
      {"Control rate", "(uncontrolled - controlled) / uncontrolled of a node's peak displacement over the run (the "
                       "paper's, section 5.1); steady: over the last load periods; RMS: root mean square."},
      {"Eq. 40 objective", "The placement objective: alpha times the sum of every observed node's peak displacement "
                           "plus beta times the sum of their mean displacements (m)."},
      {"AFSA", "Artificial fish swarm algorithm (section 4): fish are actuator placements moving by random, prey, "
               "swarm and follow behaviours; Visual, Step, Delta (crowding) and Try_number set them."},
      {"Bulletin", "AFSA's record of the best placement found so far."},
      {"Store", "Placements already evaluated, shared by the study's searches of one structure: a search's wall "
                "time then covers only the placements new to it."},
      {"Certified optimum", "The best eq. 40 objective over every placement, found by enumerating them all."},
      {"Rayleigh damping", "C = a0 M + a1 K; its damping ratio at frequency f is a0 / (4 pi f) + a1 pi f."},
      {"Half-power band", "Frequencies within about 2 zeta of a mode's: a load there is amplified near the "
                          "mode's peak (resonance)."},
      {"Validity checks", "Per run: cables going slack or struts in tension, peak displacement over the structure's "
                          "size (the small-displacement limit), peak member strain (about the yield strain of "
                          "steel), and for the structure its difference from the linear model; each passes or warns "
                          "at the threshold the run records."},
  };
  return terms;
}

}  // namespace tensegrity::reports
