#pragma once
// The discrete PI of the sampled-controller tests as a C++ test double: the law of
// tests/plugins/discrete_pi.c and of the Python tests, written once more so that the three
// can be compared. e_k = w_ref - w_r,k, T_k = K_p e_k + K_i I_k, I_{k+1} = I_k + e_k dt.
#include <memory>
#include <string>
#include <vector>

#include "sim/controller_registry.hpp"
#include "sim/sampled.hpp"

namespace stickslip::testing {

class DiscretePiLaw final : public SampledLaw {
public:
    DiscretePiLaw(double K_p, double K_i) : K_p_(K_p), K_i_(K_i) {}
    double step(const stickslip_measurement& m) override {
        const double e = m.omega_ref - m.omega_r;
        const double torque = K_p_ * e + K_i_ * integral_;
        integral_ += e * m.dt_s;
        return torque;
    }

private:
    double K_p_, K_i_, integral_ = 0.0;
};

class DiscretePiSource final : public SampledSource {
public:
    explicit DiscretePiSource(double rate) : rate_(rate) {}
    double sample_rate_hz() const override { return rate_; }
    std::string origin() const override { return "C++ test double"; }
    std::string identity() const override { return "test:discrete-pi@" + std::to_string(rate_); }
    std::vector<std::pair<std::string, std::string>> provenance() const override { return {{"test", "discrete PI"}}; }
    std::unique_ptr<SampledLaw> create(const std::string&, const stickslip_design&, const std::vector<std::string>& keys,
                                       const std::vector<double>& gains) const override {
        double K_p = 0.0, K_i = 0.0;
        for (std::size_t i = 0; i < keys.size(); ++i) (keys[i] == "K_p" ? K_p : K_i) = gains[i];
        return std::make_unique<DiscretePiLaw>(K_p, K_i);
    }

private:
    double rate_;
};

/// A user controller "discrete-pi" running the test double at `rate` Hz.
inline ControllerSpec discrete_pi(double K_p, double K_i, double rate) {
    return {user_controller("discrete-pi", {{"K_p"}, {"K_i"}}), {K_p, K_i}, {},
            std::make_shared<const DiscretePiSource>(rate)};
}

}  // namespace stickslip::testing
