#pragma once
// The claims in words: the report alone turns the structured results of src/paper into
// sentences, with display names and symbols ("_{ref}" subscripts for the page renderer).
#include <string>
#include <vector>

#include "paper/claims.hpp"

namespace stickslip::report {

using paper::ClaimCheck;
using paper::ClaimResult;
using paper::Measured;
using paper::Verdict;

/// The claim as the paper states it (docs/model.md §5, §7), one or two sentences.
std::string claim_statement(const ClaimResult& claim);
/// Where it is tested: "on nominal", "map, joint gains".
std::string claim_context(const ClaimResult& claim);
/// Why it was not evaluated (its gaps), or "".
std::string claim_reason(const ClaimResult& claim);
/// The claims in one line, for the page's subtitle, its caption and index.html: "3 of 8 claims
/// reproduced (8 evaluated)" (robust claims counted apart: "; robust: 1 of 4 hold"), or, for a report with none of the paper's scenarios and no
/// envelope map (nothing to test a claim on), "Not evaluated: this report has none of the
/// paper's scenarios (open-loop, nominal, low-speed, high-wob)".
std::string claims_summary(const std::vector<ClaimResult>& claims);

/// "TF-SMC and TF-SMC-PID suppress stick-slip".
std::string check_title(const ClaimCheck& check);
/// The rule with its numbers: "SSI < 0.05 for each"; `robust`: a robust claim's check, read on
/// the robust envelope.
std::string check_rule(const ClaimCheck& check, bool robust = false);
/// "PID SSI", "limit-cycle period".
std::string measured_label(const Measured& m);
/// "0.0019", "23.32 s", "150 kN", or the text for a missing value ("never"); `robust`: of a
/// robust claim (a missing reach: the design point not robust).
std::string measured_value(const Measured& m, bool robust = false);

/// A robust claim's ranking odds in one line: "Ranking holds with P ≥ 95 % on 12 of the 40 cells
/// where the nominal plant ranks them so (P there 31–100 %); on 15 of the map's 1189 in all".
std::string ranking_title(const paper::RankingOdds& ranking);
/// What "the ranking holds" means, for the line under it.
std::string ranking_rule(const paper::RankingOdds& ranking);

}  // namespace stickslip::report
