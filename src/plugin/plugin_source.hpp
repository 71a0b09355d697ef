#pragma once
// A compiled plugin as the source of a sampled controller (sim/sampled.hpp): one instance
// of the plugin's law per run, every call under the crash guard.
#include <memory>
#include <string>

#include "plugin/plugin_library.hpp"
#include "sim/sampled.hpp"

namespace stickslip::plugin {

class PluginSource final : public SampledSource {
public:
    /// `written`: the path as the scenario file gives it (written back as is).
    PluginSource(std::shared_ptr<const Library> library, std::string written, double sample_rate_hz);
    double sample_rate_hz() const override { return rate_; }
    std::string origin() const override;
    std::string identity() const override;
    std::vector<std::pair<std::string, std::string>> provenance() const override;
    /// ControllerFailure naming the plugin and its message when create() returns NULL.
    std::unique_ptr<SampledLaw> create(const std::string& name, const stickslip_design& design,
                                       const std::vector<std::string>& keys,
                                       const std::vector<double>& gains) const override;
    const Library& library() const { return *library_; }
    const std::string& written_path() const { return written_; }

private:
    std::shared_ptr<const Library> library_;
    std::string written_;
    double rate_;
};

}  // namespace stickslip::plugin
