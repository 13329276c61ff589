// The plots of two feet tracked together (pipeline/track_pair.hpp) as SVG: the top view of
// the left track, the right track and the body's (mid-foot) track with each foot's landing
// points, and the separation of the feet over time against the constraint's step reach. Each
// function returns one <svg> element; pair_plot_document() is the stand-alone file of
// `footnav track --left L --right R --plot`. Only the drawn lines are decimated (decimate.hpp).
#pragma once

#include <string>
#include <vector>

#include "footnav/core/math/vec3.hpp"
#include "footnav/pipeline/track_pair.hpp"

namespace footnav::report {

/// Where each step of r.steps landed: its foot's stride's end (the foot standing after the
/// swing), in the pair's world; non-finite when the stride is not found.
std::vector<core::Vec3> landing_points(const pipeline::PairResult& r);

/// Top view, x east and y north at one scale: the left track (class "left-path"), the right
/// ("right-path"), the body's ("body-path"), each step's landing point ("landing left" /
/// "landing right"), the start and a legend.
std::string pair_top_view_svg(const pipeline::PairResult& r, double width_px = 720, double height_px = 560,
                              const std::string& id = "pair-topview");

/// The feet's separation in m against time since the left's first sample ("separation-path"),
/// and the constraint's step reach as a dashed level ("step-reach") once it is in force.
std::string separation_svg(const pipeline::PairResult& r, double width_px = 720, double height_px = 260,
                           const std::string& id = "separation");

/// The stand-alone SVG document: a title, the top view and the separation below it.
std::string pair_plot_document(const pipeline::PairResult& r, const std::string& title);

}  // namespace footnav::report
