#pragma once
// A sweep (format "wpg-sweep 1", `wpg sweep`): a base scenario and axes over values of the run's
// files, e.g.
//   format: wpg-sweep 1
//   name: lateral_push
//   scenario: base/push_flat.yaml                # relative to the sweep file
//   until: 5.0                                   # optional: plan time of every run [s]
//   axes:
//     - {name: mode, collocation: [cubic, quintic]}
//     - {name: push_y, file: scenario, path: disturbances.pushes[0].force[1], range: {from: 0, to: 120, count: 7}}
//     - {name: push_t, file: scenario, path: disturbances.pushes[0].t, random: {min: 1.2, max: 2.0, count: 4, seed: 3}}
// An axis sets one value by its path in one file (scenario, controller, sensors, model_error), or
// several by `paths: {path: factor, ...}` (each gets value * factor: a platform's height moves the
// box's size and centre and the footholds on it) or `path: [factor, offset]` (value * factor +
// offset: a box of constant size whose top is at the value); [*] in a path is every item of a list;
// its values are a list, a range or seeded random samples. The runs are the axes' product, the
// last axis running fastest. Throws ConfigError naming the file, field and problem.

#include <cstddef>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"

namespace wpg::config {

struct SweepAxis {
  std::string name;
  std::string file;                ///< scenario, controller, sensors, model_error; "" for the collocation or the method
  bool method = false;             ///< values are methods by name (planner/methods.h), not collocation modes
  std::vector<std::string> paths;  ///< e.g. disturbances.pushes[0].force[1], steps[*].duration
  std::vector<double> factors;     ///< per path: it gets value * factor + offset (1, 0: the value as it is)
  std::vector<double> offsets;     ///< per path, in the path's unit
  std::vector<std::string> values;  ///< YAML scalars (numbers with 17 significant digits)
  /// What path p gets for `value`.
  std::string valueFor(std::size_t p, const std::string& value) const;
};

struct Sweep {
  std::string name;
  std::string source;      ///< the sweep file
  std::string scenario;    ///< path of the base scenario
  std::string controller;  ///< "" (the shipped one) or a path
  std::string sensors;     ///< "" (lola), "ideal" or a path
  std::string modelError;  ///< "" or a path
  std::string joints = "elastic";
  double until = -1.0;  ///< [s], negative: the whole walk
  std::vector<SweepAxis> axes;

  std::size_t runs() const;
  /// Run i's value on every axis.
  std::vector<std::string> point(std::size_t i) const;
};

Sweep loadSweep(const std::string& path);
/// The same from text; relative paths are taken from `directory`.
Sweep parseSweep(const std::string& text, const std::string& source, const std::string& directory);

/// The YAML document `text` with the value at `path` (map keys, [index] and [*], e.g.
/// steps[*].duration) replaced by the scalar `value`. ConfigError naming `source` and the path
/// when it does not lead to a scalar.
std::string withValue(const std::string& text, const std::string& path, const std::string& value,
                      const std::string& source);

}  // namespace wpg::config
