// wpg sim and wpg snapshot: the closed loop in MuJoCo, headless, with its log and renderings.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {

namespace {

void printReplanning(const sim::RunSummary& r, const controllers::ReplanningParameters& p, int horizon) {
  std::printf("replanning        %d replans, WPG median %.3f ms, max %.3f ms (wall clock); %s", r.replans,
              r.replanMedian * 1e3, r.replanMax * 1e3, p.asynchronous ? "asynchronous" : "deterministic");
  if (!p.asynchronous) std::printf(", in force %.0f ms after the trigger", p.latency * 1e3);
  if (r.missedReplans > 0) std::printf(", %d missed their splice", r.missedReplans);
  if (horizon > 0) std::printf(", horizon %d steps", horizon);
  std::printf("\n");
}

void printDisturbance(const sim::DisturbanceOutcome& d) {
  if (!d.happened) {
    std::printf("disturbance       %s: not reached (the run ended first)\n", d.what.c_str());
  } else if (d.recovered) {
    std::printf("disturbance       %s at %.2f s: recovered (largest torso error %.2f deg in the %.0f s after)\n",
                d.what.c_str(), d.time, d.peakTorsoError * kDegrees, sim::DisturbanceSchedule::kWindow);
  } else {
    std::printf("disturbance       %s at %.2f s: FELL %.2f s after it\n", d.what.c_str(), d.time, d.fellAfter);
  }
}

/// The GL backend rendering, and why (the --gl option, WPG_GL, or the default).
void printGlChoice(const sim::GlChoice& choice) {
  std::printf("rendering         GL backend %s (%s)\n", sim::glBackendName(choice.backend), choice.reason.c_str());
}

}  // namespace

int simulate(const std::vector<std::string>& args) {
  const CommandArguments a = parseCommandArguments(args);
  a.allowOnly("sim", with(kRenderOptions, {"--collocation", "--zmp-ends", "--vertical", "--log", "--until", "--robot",
                                           "--controller", "--sensors", "--model-error", "--joints", "--video",
                                           "--frames", "--horizon", "--replan", "--summary"}));
  if (a.renderOptionGiven && a.video.empty() && a.frames.empty()) {
    throw UsageError{"render options (--fps, --width, --camera, ...) need --video or --frames"};
  }
  const Inputs in = loadInputs(a);
  const planner::RobotParameters& robot = in.robot;
  const planner::Scenario& scenario = in.scenario;
  const planner::PlannerOptions& options = in.options;
  // The overlays show the plan of the walk's start (with replanning, the plan before any replan).
  const planner::WalkingPattern pattern =
      planner::planWalkingPattern(planner::initialInput(scenario, robot), robot, options);
  const std::unique_ptr<sim::Simulation> owned = simulationFor(in);
  sim::Simulation& simulation = *owned;
  sim::ClosedLoopOptions loop = in.loop;
  loop.until = a.until;
  if (!a.log.empty()) sim::checkWritable(a.log);
  if (!a.summary.empty()) sim::checkWritable(a.summary);

  // Rendering: only with --video or --frames (otherwise no GL context exists). Outputs are
  // checked (ffmpeg, writable paths, buffer size) before the run starts.
  const std::string mode = modeName(options.collocation);
  std::unique_ptr<sim::VideoEncoder> video;
  std::unique_ptr<sim::FrameDirectory> frames;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  if (!a.video.empty() || !a.frames.empty()) {
    renderer = std::make_unique<sim::OffscreenRenderer>(simulation, a.render,
                                                        sim::overlayPlan(scenario, robot, pattern, mode));
    printGlChoice(renderer->glChoice());
    if (!a.video.empty()) video = std::make_unique<sim::VideoEncoder>(a.video, a.render.width, a.render.height, a.fps);
    if (!a.frames.empty()) frames = std::make_unique<sim::FrameDirectory>(a.frames, a.render.width, a.render.height);
  }
  // Frame k shows plan time k / fps; the frames cover [0, end of the run): ceil(T fps) of them.
  int nextFrame = 0;
  auto renderStep = [&](const sim::StepRecord& r) {
    if (!renderer || r.t + 1e-9 < nextFrame / a.fps || nextFrame / a.fps > r.end - 1e-9) return;
    const std::vector<unsigned char>& rgb = renderer->render(*r.simulation, r.plan, r.t);
    if (video) video->write(rgb);
    if (frames) frames->write(rgb);
    ++nextFrame;
  };

  std::unique_ptr<SimLog> log;
  if (!a.log.empty()) log = std::make_unique<SimLog>(simulation.model(), 1);
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    renderStep(r);
    if (log) log->record(r);
  };
  const sim::RunSummary r = sim::runScenario(scenario, robot, options, simulation, loop, in.replan);
  std::printf("scenario          %s, %s collocation, %.2f s planned + %.1f s standing, sensors %s\n",
              scenario.name.c_str(), mode.c_str(), r.plannedTime, loop.parameters.holdTime, a.sensors.c_str());
  if (r.fall.fallen()) {
    std::printf("result            FELL at %.3f s: %s (%s)\n", r.fall.time, fallText(r.fall.reason),
                r.fall.detail.c_str());
  } else {
    std::printf("result            no fall (%.2f s simulated)\n", r.simulatedTime);
  }
  if (r.replanning) printReplanning(r, loop.parameters.controller.replanning, scenario.horizon);
  for (const sim::DisturbanceOutcome& d : r.disturbances) printDisturbance(d);
  std::printf("torso error       max |roll| %.2f deg, max |pitch| %.2f deg (true torso vs plan)\n",
              r.maxTorsoRollError * kDegrees, r.maxTorsoPitchError * kDegrees);
  std::printf(
      "ZMP tracking      RMS %.1f mm (true ZMP vs plan, world frame), %.1f mm (vs the stabiliser's desired ZMP)\n",
      r.zmpTrackingRms * 1e3, r.zmpTrackingRmsDesired * 1e3);
  std::printf("estimation        CoM RMS %.1f mm, max %.1f mm; base position RMS %.1f mm, max %.1f mm (vs truth)\n",
              r.comEstimation.rms * 1e3, r.comEstimation.max * 1e3, r.baseEstimation.rms * 1e3,
              r.baseEstimation.max * 1e3);
  std::printf("reserves          knee %.3f rad, ankle %.3f rad (least distance to a limit)\n", r.minKneeReserve,
              r.minAnkleReserve);
  std::printf("landing           max %.1f mm from the planned foothold\n", r.maxLandingError * 1e3);
  std::printf(
      "arms              max |L_z| %.3f N m s commanded (%.3f without the arms' null-space motion), "
      "max |foot yaw torque| %.1f N m\n",
      r.maxVerticalMomentum, r.maxVerticalMomentumWithoutArms, r.maxFootYawTorque);
  std::printf("real-time factor  %.1f%s\n", r.realTimeFactor, renderer ? " (rendering included)" : "");
  if (!a.summary.empty()) {
    writeSummaryCsv(a.summary, r);
    std::printf("summary           %s\n", a.summary.c_str());
  }
  if (!a.log.empty()) {
    writeSimLogCsv(a.log, *log);
    std::printf("log               %s\n", a.log.c_str());
  }
  if (video) {
    video->finish();
    std::printf("video             %s (%d frames, %d x %d px, %g frames/s)\n", a.video.c_str(), video->frames(),
                a.render.width, a.render.height, a.fps);
  }
  if (frames) {
    frames->finish();
    std::printf("frames            %s/frame_*.png (%d frames, %d x %d px)\n", a.frames.c_str(), frames->frames(),
                a.render.width, a.render.height);
  }
  return r.fall.fallen() ? kFell : 0;
}

/// One rendered frame of the closed loop at a chosen plan time.
int snapshot(const std::vector<std::string>& args) {
  const CommandArguments a = parseCommandArguments(args);
  a.allowOnly("snapshot", with(kRenderOptions, {"--collocation", "--time", "--out", "--robot", "--controller",
                                                "--sensors", "--model-error", "--joints", "--horizon", "--replan"}));
  if (a.out.empty()) throw UsageError{"snapshot: --out FILE.png is required"};
  if (a.time < 0.0) throw UsageError{"snapshot: --time S is required"};
  const Inputs in = loadInputs(a);
  // The overlays show the plan of the walk's start; with replanning the run's end is known after it.
  const planner::WalkingPattern pattern =
      planner::planWalkingPattern(planner::initialInput(in.scenario, in.robot), in.robot, in.options);
  sim::ClosedLoopOptions loop = in.loop;
  const double end = pattern.endTime() + loop.parameters.holdTime;
  if (!in.replan && a.time > end) {
    std::ostringstream s;
    s << "snapshot: --time " << a.time << " s is after the run's end (" << end << " s)";
    throw UsageError{s.str()};
  }
  sim::checkWritable(a.out);
  const std::unique_ptr<sim::Simulation> owned = simulationFor(in);
  sim::Simulation& simulation = *owned;
  sim::OffscreenRenderer renderer(simulation, a.render,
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
  if (a.time > r.plannedTime + loop.parameters.holdTime + 1e-9) {  // known after the run when it replans
    std::ostringstream s;
    s << "snapshot: --time " << a.time << " s is after the run's end (" << r.plannedTime + loop.parameters.holdTime
      << " s)";
    throw UsageError{s.str()};
  }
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

}  // namespace wpg::cli
