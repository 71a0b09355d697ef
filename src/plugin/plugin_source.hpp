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
    /// A plugin block read, its library `file` not opened (yet: the loader opens it once the
    /// whole file is checked; or never, for a reader that runs no user code). It cannot run.
    PluginSource(std::filesystem::path file, std::string written, double sample_rate_hz);
    double sample_rate_hz() const override { return rate_; }
    std::string origin() const override;
    std::string identity() const override;
    std::vector<std::pair<std::string, std::string>> provenance() const override;
    /// ControllerFailure naming the plugin and its message when create() returns NULL.
    std::unique_ptr<SampledLaw> create(const std::string& name, const stickslip_design& design,
                                       const std::vector<std::string>& keys,
                                       const std::vector<double>& gains) const override;
    bool opened() const { return library_ != nullptr; }
    const Library& library() const { return *library_; }
    /// The plugin file, resolved against the file that names it.
    const std::filesystem::path& file() const { return file_; }
    const std::string& written_path() const { return written_; }

private:
    std::shared_ptr<const Library> library_;  // null: not opened
    std::filesystem::path file_;
    std::string written_;
    double rate_;
};

}  // namespace stickslip::plugin
