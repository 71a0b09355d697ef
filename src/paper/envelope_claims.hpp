#pragma once
// C3e and C4e (docs/model.md §7): claims C3 and C4 read on the operating envelopes of a stick-slip
// map at fixed gains, one evaluation per gain protocol. The map code fills the inputs. Under an
// uncertain plant (docs/maps.md) each is read again on the robust envelope, with the share of
// sampled plants in which the claim's ranking of the controllers holds, cell by cell.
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

/// One run's verdict by the one rule (vibration_of); nullopt: no verdict (diverged, failed).
using RunVerdict = std::optional<Vibration>;

/// One controller's runs in one cell of a map under an uncertain plant.
struct CellVerdicts {
    RunVerdict nominal;               ///< the nominal plant's run
    std::vector<RunVerdict> samples;  ///< sample s: the plant drawn for (cell, s), the same for every controller
};

/// The envelopes under an uncertain plant: the robust envelope's figures (P(stick-slip) <= 5 %
/// with the 95 % Wilson upper end < 10 %) and every run's verdict.
struct RobustInputs {
    int samples = 0;         ///< drawn per cell
    int samples_needed = 0;  ///< the fewest with which a cell can be robust (35)
    std::map<ControllerKind, ControllerEnvelope> controllers;  ///< reach on the robust envelope
    std::map<ControllerKind, std::vector<CellVerdicts>> cells;  ///< per controller, one per cell in map order
};

/// The envelopes of every controller under one gain protocol.
struct EnvelopeInputs {
    std::string protocol;               ///< "joint" or "design-point" (kProtocols)
    double omega_ref_step_rad_s = 0.0;  ///< the map's grid step along omega_ref, rad/s
    double W_ob_step_N = 0.0;           ///< the map's grid step along W_ob, N
    std::map<ControllerKind, ControllerEnvelope> controllers;
    std::optional<RobustInputs> robust;  ///< the map's plant is uncertain
};

/// The ranking `subjects` out of stick-slip, `others` in it, cell by cell.
RankingOdds ranking_odds(const RobustInputs& in, const std::vector<ControllerKind>& subjects,
                         const std::vector<ControllerKind>& others);

/// A robust envelope claim (robust = true): the claim's check on `in.robust`'s figures, and
/// its ranking odds. Not evaluated (GapKind::TooFewSamples) below samples_needed.
ClaimResult evaluate_robust(const ClaimResult& nominal, const EnvelopeInputs& in);

/// C3e: reach_low_omega_ref of TF-SMC and of TF-SMC-PID is lower than that of SMC and of
/// PID, each by at least one grid step. No reach (nullopt) counts as the highest.
ClaimResult evaluate_c3e(const EnvelopeInputs& in);

/// C4e: reach_high_W_ob of PID is lower than that of SMC, TF-SMC and TF-SMC-PID, each by at
/// least one grid step. No reach (nullopt) counts as the lowest.
ClaimResult evaluate_c4e(const EnvelopeInputs& in);

/// C3e and C4e for each protocol of kProtocols, in that order (C3e joint, C4e joint, C3e
/// design-point, C4e design-point); a protocol missing from `envelopes` gives "not evaluated".
/// An uncertain protocol's robust claims follow, in the same order (robust = true).
std::vector<ClaimResult> evaluate_envelope_claims(const std::vector<EnvelopeInputs>& envelopes);

}  // namespace stickslip::paper
