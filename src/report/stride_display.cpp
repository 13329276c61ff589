#include "footnav/report/stride_display.hpp"

namespace footnav::report {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Resolutions a gait lab reads: cm for the foot's small excursions, deg for angles, % for
// shares, 0.01 s for times.
constexpr StrideDisplay kDisplays[] = {
    {"stride", "stride", "", 1, 0},
    {"bout", "bout", "", 1, 0},
    {"t_ms_s", "mid-stance", "s", 1, 2},
    {"t_tc_s", "terminal contact", "s", 1, 2},
    {"t_ic_s", "initial contact", "s", 1, 2},
    {"stride_time_s", "stride time", "s", 1, 2},
    {"stance_time_s", "stance time", "s", 1, 2},
    {"swing_time_s", "swing time", "s", 1, 2},
    {"stance_share", "stance", "%", 100, 1},
    {"swing_share", "swing", "%", 100, 1},
    {"cadence_steps_per_min", "cadence", "steps/min", 1, 1},
    {"stride_length_m", "stride length", "m", 1, 2},
    {"gait_speed_mps", "gait speed", "m/s", 1, 2},
    {"height_change_m", "height change", "cm", 100, 1},
    {"max_lift_m", "max lift", "cm", 100, 1},
    {"lateral_excursion_m", "lateral excursion", "cm", 100, 1},
    {"turning_angle_rad", "turning angle", "deg", kRadToDeg, 1},
    {"pitch_ic_rad", "pitch at initial contact", "deg", kRadToDeg, 1},
    {"pitch_tc_rad", "pitch at terminal contact", "deg", kRadToDeg, 1},
};

}  // namespace

StrideDisplay stride_display(std::string_view name) {
  for (const StrideDisplay& d : kDisplays)
    if (d.name == name) return d;
  return {name, name, "", 1, 3};
}

}  // namespace footnav::report
