#include "paper/claims_dump.hpp"

#include <cstdio>

namespace stickslip::paper {

std::string claims_dump(const std::vector<ClaimResult>& claims) {
    std::string out;
    char num[32];
    for (const ClaimResult& c : claims) {
        out += c.id + (c.robust ? " robust" : "") + " " + (c.protocol.empty() ? c.scenario : c.protocol) + ": " +
               verdict_name(c.verdict) + "\n";
        for (const Gap& g : c.gaps)
            out += "  gap " + std::to_string(static_cast<int>(g.kind)) +
                   (g.controller ? std::string(" ") + controller_name(*g.controller) : "") + "\n";
        for (const ClaimCheck& k : c.checks) {
            std::snprintf(num, sizeof num, "%.6g", k.threshold);
            out += std::string("  [") + (k.passed ? "pass" : "FAIL") + "] " + rule_key(k.rule);
            for (ControllerKind s : k.subjects) out += std::string(" ") + controller_name(s);
            if (!k.others.empty()) out += " vs";
            for (ControllerKind o : k.others) out += std::string(" ") + controller_name(o);
            out += std::string(" (") + num + (k.threshold_unit.empty() ? "" : " " + k.threshold_unit) + "):";
            for (const Measured& m : k.measured) {
                out += std::string(" ") + quantity_key(m.quantity) +
                       (m.controller ? std::string(" ") + controller_name(*m.controller) : "") + "=";
                if (m.value) {
                    std::snprintf(num, sizeof num, "%.6g", *m.value);
                    out += num + (m.unit.empty() ? "" : " " + m.unit);
                } else {
                    out += "none";
                }
                out += ";";
            }
            out += "\n";
        }
        if (c.ranking) {
            std::snprintf(num, sizeof num, "%.6g", c.ranking->lowest_nominal.value_or(-1.0));
            out += "  ranking: " + std::to_string(c.ranking->nominal_cells_likely) + " of " +
                   std::to_string(c.ranking->nominal_cells) + " nominal cells likely, lowest " + num + ", highest " +
                   std::to_string(c.ranking->highest_nominal.value_or(-1.0)) + "; " +
                   std::to_string(c.ranking->cells_likely) + " of " + std::to_string(c.ranking->cells.size()) +
                   " cells likely\n";
        }
    }
    return out;
}

}  // namespace stickslip::paper
