// wpg snapshot: one frame of the closed loop at a chosen plan time, rendered headless into a PNG.

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "cli.h"

namespace wpg::cli {
namespace {

/// The options of `wpg snapshot`.
struct SnapshotArguments {
  ScenarioArguments scenario;
  PlannerArguments planner;
  RobotArguments robot;
  RenderArguments render;
  bool replan = false;
  double time = -1.0;  ///< [s] plan time
  std::string out;     ///< the PNG
};

/// UsageError when `time` lies after the run's end.
void requireWithinRun(double time, double end) {
  if (time <= end + 1e-9) return;
  std::ostringstream s;
  s << "snapshot: --time " << time << " s is after the run's end (" << end << " s)";
  throw UsageError{s.str()};
}

/// One rendered frame of the closed loop at a chosen plan time.
int snapshot(const SnapshotArguments& a) {
  const Inputs in = loadInputs(a.scenario, &a.planner, &a.robot, a.replan);
  // The overlays show the plan of the walk's start; with replanning the run's end is known after it.
  const planner::WalkingPattern pattern =
      planner::planWalkingPattern(planner::initialInput(in.scenario, in.robot), in.robot, in.options);
  sim::ClosedLoopOptions loop = in.loop;
  if (!in.replan) requireWithinRun(a.time, pattern.endTime() + loop.parameters.holdTime);
  sim::checkWritable(a.out);
  const std::unique_ptr<sim::Simulation> owned = simulationFor(in);
  sim::Simulation& simulation = *owned;
  sim::OffscreenRenderer renderer(simulation, a.render.render,
                                  sim::overlayPlan(in.scenario, in.robot, pattern, modeName(in.options.collocation)));
  printGlChoice(renderer.glChoice());
  loop.until = a.time;
  planner::PatternSample last;
  planner::Polygon lastSupport;  // the sample's polygon lives in a plan that ends with the run
  double lastTime = 0.0;
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    last = *r.plan;
    if (last.supportPolygon) lastSupport = *last.supportPolygon;
    last.supportPolygon = &lastSupport;
    lastTime = r.t;
  };
  const sim::RunSummary r = sim::runScenario(in.scenario, in.robot, in.options, simulation, loop, in.replan);
  requireWithinRun(a.time, r.plannedTime + loop.parameters.holdTime);  // known after the run when it replans
  sim::writePng(a.out, renderer.render(simulation, &last, lastTime), renderer.width(), renderer.height());
  if (r.fall.fallen()) {
    std::printf("snapshot          %s at %.3f s: the robot FELL at %.3f s (%s)\n", a.out.c_str(), lastTime, r.fall.time,
                fallText(r.fall.reason));
    return kFell;
  }
  std::printf("snapshot          %s (%d x %d px, %s at %.3f s)\n", a.out.c_str(), renderer.width(), renderer.height(),
              in.scenario.name.c_str(), lastTime);
  return 0;
}

}  // namespace

Command addSnapshotCommand(CLI::App& wpg) {
  auto a = std::make_shared<SnapshotArguments>();
  CLI::App* app = addCommand(wpg, "snapshot", "Render the closed loop at one plan time into a PNG");
  addScenarioArguments(*app, a->scenario);
  app->add_option("--time", a->time, "the plan time to show [s]")->type_name("S")->required()->check(nonNegative("s"));
  app->add_option("--out", a->out, "the PNG to write")->type_name("FILE.png")->required();
  addPlannerArguments(*app, a->planner);
  addRobotArguments(*app, a->robot);
  addReplanArgument(*app, a->replan);
  addRenderArguments(*app, a->render);
  return {app, [a] { return snapshot(*a); }, &a->scenario};
}

}  // namespace wpg::cli
