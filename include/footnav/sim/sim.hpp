// footnav::sim, the walk simulator: everything in one include.
#pragma once

#include "footnav/sim/gait.hpp"
#include "footnav/sim/magnetic_field.hpp"
#include "footnav/sim/random.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/sensor_model.hpp"
#include "footnav/sim/simulate.hpp"
#include "footnav/sim/simulate_pair.hpp"
#include "footnav/sim/truth.hpp"
#include "footnav/sim/walk_plan.hpp"
