#pragma once
/// \file fll.hpp
/// Export of a RuleBase to fuzzylite's FLL text, so that the same rule base can be run, plotted
/// or checked in fuzzylite (the project's tests import it with fl::FllImporter and compare).

#include <string>

#include "fuzzyforce/fuzzy/rule_base.hpp"

namespace fuzzyforce::fuzzy {

/// Half-width of the input ranges written to FLL: every input is [-kFllInputRange,
/// kFllInputRange] with lock-range false, so fuzzylite never clamps an input.
inline constexpr double kFllInputRange = 1e9;

/// FLL text of a rule base, for fuzzylite 6:
/// - InputVariable per input, terms positive = Sigmoid(inflection 0, slope k_p) (eq. 13) and
///   negative = Sigmoid(0, -k_n) (eq. 14), range +-kFllInputRange, lock-range false;
/// - OutputVariable per output, terms small/medium/big = Constant at the centres, defuzzifier
///   WeightedAverage TakagiSugeno (the centre average of eq. 20), default = medium centre (the
///   engine's fallback), no aggregation; the gaussian widths (eq. 15-17) go to the description
///   since they do not change a centre average;
/// - one RuleBlock, conjunction AlgebraicProduct (product inference), activation General, and
///   one "if x is positive and ... then y is small and ..." line per rule.
/// Numbers are written in shortest round-trip form, so the import is exact.
/// fuzzylite fires a rule only if its strength exceeds fl::fuzzylite::macheps() (1e-6 by
/// default); call fl::fuzzylite::setMachEps(0.0) to reproduce evaluate() to rounding.
/// \param rule_base the rule base
/// \param engine_name name after "Engine:"; line breaks and '#' are replaced by '_'
[[nodiscard]] std::string to_fll(const RuleBase& rule_base, std::string engine_name);

}  // namespace fuzzyforce::fuzzy
