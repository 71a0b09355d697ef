#pragma once
// C3e and C4e (docs/model.md §7): claims C3 and C4 read on the operating envelopes of a stick-slip
// map at fixed gains, one evaluation per gain protocol. The map code fills the inputs.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "paper/claims.hpp"

namespace stickslip::paper {

/// One controller's envelope figures on the default map (docs/model.md §7).
struct ControllerEnvelope {
    std::optional<double> reach_low_omega_ref;  ///< rad/s; nullopt: the design point is not suppressed
    std::optional<double> reach_high_W_ob;      ///< N; nullopt: the design point is not suppressed
    double suppressed_fraction = 0.0;           ///< share of the grid's cells suppressed, -
};

/// The envelopes of every controller under one gain protocol.
struct EnvelopeInputs {
    std::string protocol;               ///< "joint" or "design-point" (kProtocols)
    double omega_ref_step_rad_s = 0.0;  ///< the map's grid step along omega_ref, rad/s
    double W_ob_step_N = 0.0;           ///< the map's grid step along W_ob, N
    std::map<ControllerKind, ControllerEnvelope> controllers;
};

/// C3e: reach_low_omega_ref of TF-SMC and of TF-SMC-PID is lower than that of SMC and of
/// PID, each by at least one grid step. No reach (nullopt) counts as the highest.
ClaimResult evaluate_c3e(const EnvelopeInputs& in);

/// C4e: reach_high_W_ob of PID is lower than that of SMC, TF-SMC and TF-SMC-PID, each by at
/// least one grid step. No reach (nullopt) counts as the lowest.
ClaimResult evaluate_c4e(const EnvelopeInputs& in);

/// C3e and C4e for each protocol of kProtocols, in that order (C3e joint, C4e joint, C3e
/// design-point, C4e design-point); a protocol missing from `envelopes` gives "not evaluated".
std::vector<ClaimResult> evaluate_envelope_claims(const std::vector<EnvelopeInputs>& envelopes);

}  // namespace stickslip::paper
