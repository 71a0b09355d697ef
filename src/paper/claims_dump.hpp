#pragma once
// A token-level dump of claim results for logs and test failure messages (not prose: the
// report writes the words). One block per claim, one line per check with its numbers.
#include <string>
#include <vector>

#include "paper/claims.hpp"

namespace stickslip::paper {

/// "C2 nominal: does not hold\n  [FAIL] settle_within smc tf-smc tf-smc-pid (20 s): settling_time_s smc=23.32 s ..."
std::string claims_dump(const std::vector<ClaimResult>& claims);

}  // namespace stickslip::paper
