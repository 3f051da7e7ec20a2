// Fuzzing the loaders (issue 16): every file format the project reads, mutated with a fixed seed
// (mutator.h), through the real parser and, for what parses, on into the planner as `wpg plan`
// does. Every mutant must either load or fail with a wpg::InputError: a ConfigError whose message
// begins with the file's name, or the planner's own precondition error (which `wpg` prefixes with
// the files). Any other exception is a failure; a crash or a hang fails the test program too.
// Thousands of inputs: ~5,000 here in a few seconds (Release), run under the sanitizers as well.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/mutator.h"
#include "wpg/config/sweep.h"
#include "wpg/config/yaml_config.h"
#include "wpg/planner/online_input.h"
#include "wpg/planner/walking_pattern.h"

namespace wpg::fuzz {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;
constexpr const char* kSource = "fuzzed.yaml";

std::vector<std::string> filesIn(const std::string& directory) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/" + directory)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Tally {
  int loaded = 0, rejected = 0, rejectedByPlanner = 0;
  std::vector<std::string> failures;  ///< the mutants that broke the rule, with what happened
};

/// Runs `load` on `mutants` mutants of each file; counts what loaded and what was rejected.
Tally fuzz(const std::vector<std::string>& files, int mutants, std::uint32_t seed,
           const std::function<void(const std::string&)>& load) {
  Tally t;
  for (const std::string& file : files) {
    const std::string original = readFile(file);
    YamlMutator mutator(seed++);
    for (int m = 0; m < mutants; ++m) {
      const std::string text = mutator.mutate(original);
      auto fail = [&](const std::string& what) {
        if (t.failures.size() < 5)
          t.failures.push_back(file + " mutant " + std::to_string(m) + ": " + what + "\n" + text);
      };
      try {
        load(text);
        ++t.loaded;
      } catch (const config::ConfigError& e) {
        ++t.rejected;
        if (std::string(e.what()).rfind(kSource, 0) != 0) fail(std::string("message without the file: ") + e.what());
      } catch (const wpg::InputError& e) {
        // The planner's own precondition checks: `wpg` puts the files in front (cli_fuzz_test.sh).
        ++t.rejected;
        ++t.rejectedByPlanner;
        if (std::string(e.what()).empty()) fail("an empty message");
      } catch (const std::exception& e) {
        fail(std::string("not an input error: ") + e.what());
      }
    }
  }
  return t;
}

void expectClean(const Tally& t, const char* format) {
  for (const std::string& f : t.failures) ADD_FAILURE() << format << ": " << f;
  // The mutations must reach both sides: a fuzzer whose mutants all fail to parse tests little.
  EXPECT_GT(t.loaded, 0) << format;
  EXPECT_GT(t.rejected, 0) << format;
  std::printf("%-12s %5d loaded, %5d rejected (%d by the planner)\n", format, t.loaded, t.rejected,
              t.rejectedByPlanner);
}

const planner::RobotParameters& lola() {
  static const planner::RobotParameters robot = config::loadRobotParameters(kRoot + "/models/lola/robot.yaml");
  return robot;
}

/// What `wpg plan` does with a scenario: parse it, then plan its first horizon.
void planScenario(const std::string& text, const planner::RobotParameters& robot) {
  const planner::Scenario s = config::parseScenario(text, kSource, robot).plan;
  planner::PlannerOptions options;
  options.collocation = s.collocation;
  planner::planWalkingPattern(planner::initialInput(s, robot), robot, options);
}

TEST(Fuzz, Scenarios) {
  expectClean(fuzz(filesIn("scenarios"), 200, 1, [](const std::string& text) { planScenario(text, lola()); }),
              "scenario");
}

TEST(Fuzz, Robot) {
  const std::string flat = readFile(kRoot + "/scenarios/flat_10_steps.yaml");
  expectClean(fuzz({kRoot + "/models/lola/robot.yaml"}, 1000, 100,
                   [&](const std::string& text) { planScenario(flat, config::parseRobotParameters(text, kSource)); }),
              "robot");
}

TEST(Fuzz, ControllerSensorsAndModelError) {
  expectClean(fuzz({kRoot + "/models/lola/controller.yaml"}, 1000, 200,
                   [](const std::string& text) { config::parseControllerParameters(text, kSource); }),
              "controller");
  expectClean(fuzz({kRoot + "/models/lola/sensors.yaml"}, 1000, 300,
                   [](const std::string& text) { config::parseSensorParameters(text, kSource); }),
              "sensors");
  expectClean(fuzz(filesIn("models/lola/model_errors"), 1000, 400,
                   [](const std::string& text) { config::parseModelError(text, kSource); }),
              "model error");
}

TEST(Fuzz, Sweeps) {
  expectClean(fuzz(filesIn("sweeps"), 150, 500,
                   [](const std::string& text) { config::parseSweep(text, kSource, kRoot + "/sweeps"); }),
              "sweep");
}

}  // namespace
}  // namespace wpg::fuzz
