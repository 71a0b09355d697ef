#pragma once
// What a view draws of a bit that cuts rock (docs/model.md §12), computed once per view from the
// traces: the hole's deepest point and the rock under the bit, the rate of penetration of the
// last second, and how much the rig scene exaggerates the axial motion. No GL.
#include <cstddef>
#include <string>
#include <vector>

#include "render/scene.hpp"
#include "sim/bit_state.hpp"
#include "sim/scenario.hpp"
#include "sim/trace.hpp"

namespace stickslip::render {

/// One run's axial series, a value per trace sample.
struct AxialSeries {
    std::vector<double> hole_m;       ///< the hole's deepest point, m below where the bit started
    std::vector<double> bit_lift_m;   ///< the bit above that point, m
    std::vector<double> rock_lift_m;  ///< the rock under the bit (the surface the blade before left) above it, m
    std::vector<double> rop_m_per_h;  ///< rate of penetration: the depth cut (the deepest the bit reached on bottom) over the last second, m/h
    std::vector<double> W_b_kN;       ///< weight on bit, kN (the plots' unit)
    /// The first sample on bottom (the bit's first cut), or the trace's size if it never is.
    std::size_t first_contact = 0;
};

/// A view of runs whose bit cuts rock; `coupled` false for the Karnopp law (nothing else set).
struct AxialView {
    bool coupled = false;
    bool rigid_string = true;        ///< the lumped plant: one axial mass (the pipe moves with the bit)
    double exaggeration = 1.0;       ///< axial motion drawn this many times its size at the bit's scale
    double units_per_m = 0.0;        ///< the bit's scale: scene units per metre (its drawn radius over a)
    int blades = 1;
    std::vector<AxialSeries> runs;   ///< per run of the view
};

/// The drawn bit body's radius, scene units (scene.cpp's bit lathe).
inline constexpr double kDrawnBitRadius = 0.6;
/// The highest the scene lifts the bit or the rock, scene units: well inside the rig's frame,
/// and short of pushing the pipe's top out of the housing.
inline constexpr float kMaxAxialLift = 1.6f;

/// The axial series of every run of a view of `scenario` (none for the Karnopp law). The
/// exaggeration is the largest of 1, 2, 5, 10, 20 or 50 that keeps the bit's highest lift after its
/// first cut within 1.4 scene units (10 when it never lifts); before the first cut (a bit
/// spun up off bottom) the lift is drawn up to kMaxAxialLift.
AxialView axial_view(const Scenario& scenario, const std::vector<const Trace*>& traces);

/// The scene's axial state of run `run` at `sample`.
SceneAxial scene_axial(const AxialView& view, std::size_t run, std::size_t sample);

/// The friction law's rig has no axial motion, but off bottom (no weight on the bit,
/// sim/bit_state.hpp) its bit hangs kOffBottomLift above the rock, where a driller holds it
/// before tagging bottom. It is lowered over the last kBitLowering_s before it tags bottom (and
/// raised as long after it leaves), so a tag shows the bit landing, at the sample it does.
inline constexpr float kOffBottomLift = 0.8f;  ///< scene units: the hole rim's radius, a gap plain in a tile
inline constexpr double kBitLowering_s = 2.0;  ///< s of the run
/// The lift per sample of `t_s`, from each sample's state; empty when the bit is never off
/// bottom (nothing to draw).
std::vector<float> off_bottom_lifts(const std::vector<BitState>& states, const std::vector<double>& t_s);

/// The axial load in words for a frame's subtitle: "W_0 100 kN", "hook load 343 kN", "autodriller:
/// WOB set point 100 kN", "block lowered at 0.01 m/s" (W_0 with a subscript mark).
std::string coupled_load_text(const Scenario& scenario);

/// "×5": the exaggeration as a frame says it.
std::string exaggeration_text(double exaggeration);

}  // namespace stickslip::render
