// The report's part on placements a designer can trust: for a search that
// rated placements over scenarios of the model's uncertainty (optimize
// --robust), the nominal optimum, the robust optimum and the model's own set
// on the fresh test scenarios as box plots of eq. 40, their table, what each
// gives up under the other's criterion and the probabilistic statement; for
// every search with one, the certificate against the bound (on the
// surrogate, not on eq. 40). Everything from the search's record.
#pragma once

#include "reports/optimize_reader.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

// One row of a box plot: whiskers at the 5 % and 95 % quantiles, the box
// from 25 % to 75 %, the median, the mean, and every value as a dot.
struct BoxRow {
  std::string label;
  ObjectiveDistribution distribution;
  std::vector<double> values;
};
// An inline SVG (no script, no style element), "" when no row has a finite
// value. Diverged runs (+infinity) are counted in the row's label, not drawn.
std::string box_plot_svg(const std::vector<BoxRow>& rows, const std::string& x_label);

// What the test scenarios say, in words, computed from the record.
std::string robust_finding(const RobustRecord& r);

// "" without a robust block; `id`: the section's element id prefix.
std::string robust_table_html(const RobustRecord& r, const std::string& id);
std::string robust_figure_html(const RobustRecord& r);

// What a certificate's ranking says of the surrogate against eq. 40, in words.
std::string ranking_sentence(const CertificateRecord& c);

// The ranking sentences of the searches whose certificate has one ("" if none).
std::string certificate_findings(const std::vector<OptimizeResult>& searches);

// The certificates of the searches that have one; "" if none has.
std::string certificate_table_html(const std::vector<OptimizeResult>& searches, const std::string& id);

}  // namespace tensegrity::reports
