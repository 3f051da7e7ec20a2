#include "wpg/config/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>

#include "wpg/planner/methods.h"
#include "yaml_reader.h"

namespace wpg::config {
namespace {

using detail::Field;

std::string scalar(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

/// `path` taken from `directory` (unless absolute), made absolute: the sweep's copy in its output
/// directory and its Slurm tasks load the same files from anywhere.
std::string resolved(const std::string& path, const std::string& directory) {
  std::filesystem::path p(path);
  if (!p.is_absolute()) p = std::filesystem::path(directory) / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

std::vector<std::string> axisValues(const Field& f) {
  std::vector<std::string> values;
  int kinds = f.has("values") + f.has("range") + f.has("random");
  if (kinds != 1) f.fail("expected exactly one of values (a list), range or random");
  if (f.has("values")) {
    for (const Field& v : f["values"].items()) values.push_back(v.text());
  } else if (f.has("range")) {
    const Field r = f["range"];
    r.onlyKeys({"from", "to", "count"});
    const double from = r["from"].number("1"), to = r["to"].number("1");
    const double count = r["count"].number("1", 2.0, 100000.0);
    if (count != std::floor(count)) r["count"].fail("expected a whole number >= 2");
    for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(scalar(from + (to - from) * i / (count - 1.0)));
  } else {
    const Field r = f["random"];
    r.onlyKeys({"min", "max", "count", "seed"});
    const double lo = r["min"].number("1"), hi = r["max"].number("1");
    if (!(hi > lo)) r["max"].fail("must exceed min");
    const double count = r["count"].number("1", 1.0, 100000.0), seed = r["seed"].number("1", 0.0, 4294967295.0);
    if (count != std::floor(count)) r["count"].fail("expected a whole number >= 1");
    if (seed != std::floor(seed)) r["seed"].fail("expected a whole number");
    std::mt19937_64 engine(static_cast<std::uint64_t>(seed));
    for (int i = 0; i < static_cast<int>(count); ++i) {
      // Uniform in [lo, hi) from the engine's 53 high bits (the same numbers on every library).
      const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
      values.push_back(scalar(lo + (hi - lo) * u));
    }
  }
  if (values.empty()) f.fail("expected at least one value");
  return values;
}

/// The scalar nodes at `path` from position `at` on (map keys, [i], and [*] for every item);
/// `problem` says why there are none.
void nodesAt(YAML::Node node, const std::string& path, std::size_t at, std::vector<YAML::Node>& out,
             std::string& problem) {
  std::size_t i = at;
  if (i < path.size() && path[i] == '.') ++i;
  if (i >= path.size()) {
    if (!node.IsScalar())
      problem = "'" + path + "' is not a single value";
    else
      out.push_back(node);
    return;
  }
  const std::string where = i == 0 ? std::string("(top level)") : path.substr(0, i);
  if (path[i] == '[') {
    const std::size_t close = path.find(']', i);
    if (close == std::string::npos) return void(problem = "an unclosed '['");
    const std::string digits = path.substr(i + 1, close - i - 1);
    if (!node.IsSequence()) return void(problem = "no list at '" + where + "'");
    if (digits == "*") {
      for (std::size_t k = 0; k < node.size(); ++k) nodesAt(node[k], path, close + 1, out, problem);
      return;
    }
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
      return void(problem = "'[" + digits + "]' is no index");
    }
    const std::size_t index = std::stoul(digits);
    if (index >= node.size()) return void(problem = "no item " + digits + " at '" + where + "'");
    return nodesAt(node[index], path, close + 1, out, problem);
  }
  const std::size_t end = path.find_first_of(".[", i);
  const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
  if (key.empty() || !node.IsMap() || !node[key]) return void(problem = "no field '" + key + "' at '" + where + "'");
  nodesAt(node[key], path, end == std::string::npos ? path.size() : end, out, problem);
}

}  // namespace

std::string SweepAxis::valueFor(std::size_t p, const std::string& value) const {
  return factors[p] == 1.0 && offsets[p] == 0.0 ? value : scalar(std::stod(value) * factors[p] + offsets[p]);
}

std::size_t Sweep::runs() const {
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::string> Sweep::point(std::size_t i) const {
  std::vector<std::string> values(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    values[a] = axes[a].values[i % axes[a].values.size()];
    i /= axes[a].values.size();
  }
  return values;
}

std::string withValue(const std::string& text, const std::string& path, const std::string& value,
                      const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ": YAML syntax error: " + e.msg);
  }
  std::string problem;
  std::vector<YAML::Node> nodes;
  nodesAt(root, path, 0, nodes, problem);
  if (!problem.empty() || nodes.empty()) {
    throw ConfigError(source + ": " + path + ": cannot set it: " + (problem.empty() ? "an empty list" : problem));
  }
  for (YAML::Node& node : nodes) node = value;
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

Sweep parseSweep(const std::string& text, const std::string& source, const std::string& directory) {
  const Field top = detail::parseDocument(text, source, "wpg-sweep 1");
  top.onlyKeys(
      {"format", "name", "description", "scenario", "controller", "sensors", "model_error", "joints", "until", "axes"});
  Sweep s;
  s.source = source;
  s.name = top["name"].text();
  s.scenario = resolved(top["scenario"].text(), directory);
  if (top.has("controller")) s.controller = resolved(top["controller"].text(), directory);
  if (top.has("sensors")) {
    const std::string sensors = top["sensors"].text();
    s.sensors = sensors == "lola" || sensors == "ideal" ? sensors : resolved(sensors, directory);
  }
  if (top.has("model_error")) s.modelError = resolved(top["model_error"].text(), directory);
  if (top.has("joints")) s.joints = top["joints"].choice({"elastic", "rigid"});
  if (top.has("until")) s.until = top["until"].number("s", 0.0, 1e4);
  std::vector<std::string> names;
  for (const Field& f : top["axes"].items()) {
    SweepAxis axis;
    axis.name = f["name"].text();
    for (const std::string& n : names) {
      if (n == axis.name) f["name"].fail("a second axis named '" + axis.name + "'");
    }
    names.push_back(axis.name);
    if (f.has("collocation")) {
      f.onlyKeys({"name", "collocation"});
      for (const Field& v : f["collocation"].items()) axis.values.push_back(v.choice({"cubic", "quintic"}));
      if (axis.values.empty()) f["collocation"].fail("expected at least one of cubic, quintic");
    } else if (f.has("method")) {  // methods by name (planner/methods.h): each sets the collocation too
      f.onlyKeys({"name", "method"});
      axis.method = true;
      for (const Field& v : f["method"].items()) {
        if (!planner::findMethod(v.text()))
          v.fail("unknown method '" + v.text() + "' (expected " + planner::methodNames() + ")");
        axis.values.push_back(v.text());
      }
      if (axis.values.empty()) f["method"].fail("expected at least one of " + planner::methodNames());
    } else {
      f.onlyKeys({"name", "file", "path", "paths", "values", "range", "random"});
      axis.file = f["file"].choice({"scenario", "controller", "sensors", "model_error"});
      if (f.has("path") == f.has("paths")) {
        f.fail("expected path (one value) or paths (path: factor or [factor, offset], ...)");
      }
      if (f.has("path")) {
        axis.paths = {f["path"].text()};
        axis.factors = {1.0}, axis.offsets = {0.0};
      } else {
        const Field paths = f["paths"];
        if (!paths.node().IsMap() || paths.node().size() == 0)
          paths.fail("expected path: factor or [factor, offset], ...");
        for (const auto& entry : paths.node()) {
          const std::string path = entry.first.as<std::string>();
          const Field how = paths[path];
          axis.paths.push_back(path);
          if (how.node().IsSequence()) {
            const std::vector<Field> pair = how.items();
            if (pair.size() != 2) how.fail("expected a factor or [factor, offset]");
            axis.factors.push_back(pair[0].number("1"));
            axis.offsets.push_back(pair[1].number("the path's unit"));
          } else {
            axis.factors.push_back(how.number("1"));
            axis.offsets.push_back(0.0);
          }
        }
      }
      axis.values = axisValues(f);
      for (std::size_t p = 0; p < axis.paths.size(); ++p) {
        for (const std::string& v : axis.values) {
          if (axis.factors[p] != 1.0 || axis.offsets[p] != 0.0) {
            try {
              (void)std::stod(v);
            } catch (const std::exception&) {
              f.fail("the value '" + v + "' is no number, but " + axis.paths[p] + " scales it");
            }
          }
        }
      }
      const std::string& target = axis.file == "scenario"      ? s.scenario
                                  : axis.file == "controller"  ? s.controller
                                  : axis.file == "model_error" ? s.modelError
                                                               : s.sensors;
      if (axis.file == "model_error" && target.empty()) f["file"].fail("the sweep names no model_error file");
      if (axis.file == "sensors" && (target.empty() || target == "lola" || target == "ideal")) {
        f["file"].fail("the sweep's sensors must be a file for an axis on it");
      }
      if (!target.empty()) {  // the paths exist in the file (the shipped controller: checked when run)
        for (std::size_t p = 0; p < axis.paths.size(); ++p) {
          try {
            withValue(detail::readFile(target), axis.paths[p], axis.values.front(), target);
          } catch (const ConfigError& e) {
            f[f.has("path") ? "path" : "paths"].fail(e.what());
          }
        }
      }
    }
    if (axis.file.empty() &&
        std::any_of(s.axes.begin(), s.axes.end(), [](const SweepAxis& a) { return a.file.empty(); })) {
      f.fail("a second collocation or method axis (a method sets the collocation too)");
    }
    s.axes.push_back(axis);
  }
  if (s.axes.empty()) top["axes"].fail("expected at least one axis");
  return s;
}

Sweep loadSweep(const std::string& path) {
  return parseSweep(detail::readFile(path), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace wpg::config
