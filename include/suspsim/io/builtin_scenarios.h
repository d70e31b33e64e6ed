#pragma once
/// @file builtin_scenarios.h
/// The scenarios built into suspsim, by name: `paper`, the seed paper's case value by value
/// (docs/paper_scenario.md; `suspsim dump paper` writes it as a file, scenarios/paper.toml).
/// In the scenario layer because each value's provenance tag comes from the field lists' key
/// walk (scenario_edit.h), as a file's does.

#include <string_view>
#include <vector>

#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// Names of the built-in scenarios.
std::vector<std::string_view> BuiltinScenarioNames();
/// Throws std::invalid_argument listing the allowed names.
Scenario BuiltinScenario(std::string_view name);

/// The same scenario in the deployment chain of a real car (docs/deployment.md): tires that
/// lift off and progressive end stops; 1 kHz control with one period of computation delay;
/// actuators of 30 Hz bandwidth, +-6 kN and 100 kN/s; output feedback through the Kalman
/// filter from body and wheel accelerometers and ride heights (their noise and resolution),
/// the filter's road model at the road's speed. Every number added is tagged `assumed` (the
/// choices and the integer delay carry no tag); the name gains "_deployed". The files of
/// scenarios/deployment/ are this applied to the paper, the bump and the ISO 8608 scenarios (a test
/// says so).
Scenario DeployedVariant(Scenario ideal);

/// `s` with afppf-ftc designed for its actuators and control loop (ForActuators of
/// controllers/afppf_ftc.h: the bandwidth and force limit of `s.actuators`, the control period
/// and delay of `s.simulation`), as DeployedVariant does; for a chain changed after that.
Scenario WithFtcForItsChain(Scenario s);

}  // namespace suspsim
