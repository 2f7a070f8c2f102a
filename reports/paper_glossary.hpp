// The words of the paper and of this report a reader may not know, each
// explained once (the report's glossary section).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tensegrity::reports {

// (term, meaning) in the order the report lists them.
const std::vector<std::pair<std::string, std::string>>& paper_glossary();

}  // namespace tensegrity::reports
