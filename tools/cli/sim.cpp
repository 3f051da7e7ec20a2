// wpg sim: the closed loop in MuJoCo, headless, with its log, its summary and its renderings.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"

namespace wpg::cli {
namespace {

/// The options of `wpg sim`.
struct SimArguments {
  ScenarioArguments scenario;
  PlannerArguments planner;
  RobotArguments robot;
  RenderArguments render;
  bool replan = false;
  std::string log, summary, video, frames;
  double until = -1.0;  ///< [s] plan time; negative: the run's end
};

void printReplanning(const sim::RunSummary& r, const controllers::ReplanningParameters& p, int horizon) {
  std::printf("replanning        %d replans, WPG median %.3f ms, max %.3f ms (wall clock); %s", r.replans,
              r.replanMedian * 1e3, r.replanMax * 1e3, p.asynchronous ? "asynchronous" : "deterministic");
  if (!p.asynchronous) std::printf(", in force %.0f ms after the trigger", p.latency * 1e3);
  if (r.missedReplans > 0) std::printf(", %d missed their splice", r.missedReplans);
  if (horizon > 0) std::printf(", horizon %d steps", horizon);
  if (r.refusedReplans > 0) {
    std::printf("; a foothold %+.1f mm off the plan found at %.2f s is out of reach: stopped after that step, standing",
                r.refusedDz * 1e3, r.refusedAt);
  }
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

/// The renderings of a run (--video, --frames): checked and opened before it starts (ffmpeg,
/// writable paths, buffer size), a frame every 1/fps s of plan time over [0, end of the run).
struct Renderings {
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  std::unique_ptr<sim::VideoEncoder> video;
  std::unique_ptr<sim::FrameDirectory> frames;
  double fps = 30.0;
  int next = 0;

  Renderings(const SimArguments& a, const Inputs& in, const planner::WalkingPattern& pattern,
             const sim::Simulation& simulation)
      : fps(a.render.fps) {
    if (a.video.empty() && a.frames.empty()) return;
    const sim::RenderSettings& r = a.render.render;
    // The outputs first (ffmpeg, paths, frame size), then the GL context: a bad output ends the
    // run before any GL driver thread is started.
    if (!a.video.empty()) video = std::make_unique<sim::VideoEncoder>(a.video, r.width, r.height, fps);
    if (!a.frames.empty()) frames = std::make_unique<sim::FrameDirectory>(a.frames, r.width, r.height);
    renderer = std::make_unique<sim::OffscreenRenderer>(
        simulation, r, sim::overlayPlan(in.scenario, in.robot, pattern, modeName(in.options.collocation)));
    printGlChoice(renderer->glChoice());
  }
  void step(const sim::StepRecord& r) {
    if (!renderer || r.t + 1e-9 < next / fps || next / fps > r.end - 1e-9) return;
    const std::vector<unsigned char>& rgb =
        renderer->render(*r.simulation, r.plan, r.t, &r.controller->believedGround());
    if (video) video->write(rgb);
    if (frames) frames->write(rgb);
    ++next;
  }
};

/// What `wpg sim` prints of a run: the result, then the metrics (metrics.h) a line each.
void printRun(const SimArguments& a, const Inputs& in, const sim::RunSummary& r, bool rendered) {
  std::printf("scenario          %s, %s collocation, %.2f s planned + %.1f s standing, sensors %s\n",
              in.scenario.name.c_str(), modeName(in.options.collocation), r.plannedTime, in.loop.parameters.holdTime,
              a.robot.sensors.c_str());
  if (r.fall.fallen()) {
    std::printf("result            FELL at %.3f s: %s (%s)\n", r.fall.time, fallText(r.fall.reason),
                r.fall.detail.c_str());
  } else {
    std::printf("result            no fall (%.2f s simulated)\n", r.simulatedTime);
  }
  if (r.stops > 0) {
    std::printf("stop              at %.3f s: %s; it stepped over onto its planned foothold, %s\n", r.stoppedAt,
                sim::stopCause(r).c_str(), sim::afterStop(r).c_str());
  }
  if (r.replanning) printReplanning(r, in.loop.parameters.controller.replanning, in.scenario.horizon);
  for (const sim::DisturbanceOutcome& d : r.disturbances) printDisturbance(d);
  std::printf("torso error       max |roll| %.2f deg, max |pitch| %.2f deg (true torso vs plan)\n",
              r.maxTorsoRollError * kDegrees, r.maxTorsoPitchError * kDegrees);
  std::printf(
      "ZMP tracking      RMS %.1f mm while walking in the frame of the support (drift-free; %.1f mm over the whole "
      "run), %.1f mm in the world frame, %.1f mm (vs the stabiliser's desired ZMP)\n",
      r.zmpTrackingRmsWalking * 1e3, r.zmpTrackingRmsSupport * 1e3, r.zmpTrackingRms * 1e3,
      r.zmpTrackingRmsDesired * 1e3);
  std::printf("estimation        CoM RMS %.1f mm, max %.1f mm; base position RMS %.1f mm, max %.1f mm (vs truth)\n",
              r.comEstimation.rms * 1e3, r.comEstimation.max * 1e3, r.baseEstimation.rms * 1e3,
              r.baseEstimation.max * 1e3);
  std::printf("reserves          knee %.3f rad, ankle %.3f rad (least distance to a limit)\n", r.minKneeReserve,
              r.minAnkleReserve);
  std::printf(
      "landing           max %.1f mm from the step as planned (from the other sole), %.1f mm from the planned "
      "foothold (world frame)\n",
      r.maxStepError * 1e3, r.maxLandingError * 1e3);
  if (std::isnan(r.driftPerStep)) {
    std::printf("drift             %.1f mm at the only landing (true - planned foothold)\n", r.drift * 1e3);
  } else {
    std::printf("drift             %.1f mm at the last of %zu landings (true - planned foothold), %.2f mm per step\n",
                r.drift * 1e3, r.landings.size(), r.driftPerStep * 1e3);
  }
  std::printf(
      "arms              max |L_z| %.3f N m s commanded (%.3f without the arms' null-space motion), "
      "max |foot yaw torque| %.1f N m\n",
      r.maxVerticalMomentum, r.maxVerticalMomentumWithoutArms, r.maxFootYawTorque);
  std::printf("real-time factor  %.1f%s\n", r.realTimeFactor, rendered ? " (rendering included)" : "");
  std::printf("verdict           %s\n", sim::verdictLine(r).c_str());
}

/// The run's files, each renamed into place whole: --summary, --log, --video, --frames.
void finishOutputs(const SimArguments& a, const sim::RunSummary& r, sim::PartialFile* log, Renderings& renderings) {
  const sim::RenderSettings& s = a.render.render;
  if (!a.summary.empty()) {
    writeSummaryCsv(a.summary, r);
    std::printf("summary           %s\n", a.summary.c_str());
  }
  if (log) {
    log->commit();
    std::printf("log               %s\n", a.log.c_str());
  }
  if (renderings.video) {
    renderings.video->finish();
    std::printf("video             %s (%d frames, %d x %d px, %g frames/s)\n", a.video.c_str(),
                renderings.video->frames(), s.width, s.height, a.render.fps);
  }
  if (renderings.frames) {
    renderings.frames->finish();
    std::printf("frames            %s/frame_*.png (%d frames, %d x %d px)\n", a.frames.c_str(),
                renderings.frames->frames(), s.width, s.height);
  }
}

int simulate(const SimArguments& a) {
  if (a.render.given() && a.video.empty() && a.frames.empty()) {
    throw UsageError{"render options (--fps, --width, --camera, ...) need --video or --frames"};
  }
  const Inputs in = loadInputs(a.scenario, &a.planner, &a.robot, a.replan);
  // The overlays show the plan of the walk's start (with replanning, the plan before any replan).
  const planner::WalkingPattern pattern =
      planner::planWalkingPattern(planner::initialInput(in.scenario, in.robot), in.robot, in.options);
  const std::unique_ptr<sim::Simulation> simulation = simulationFor(in);
  sim::ClosedLoopOptions loop = in.loop;
  loop.until = a.until;
  if (!a.log.empty()) sim::checkWritable(a.log);
  if (!a.summary.empty()) sim::checkWritable(a.summary);
  Renderings renderings(a, in, pattern, *simulation);
  // The log streams to LOG.partial as the run goes (memory independent of its length).
  std::unique_ptr<sim::PartialFile> logFile;
  std::unique_ptr<sim::RunLog> log;
  if (!a.log.empty()) {
    logFile = std::make_unique<sim::PartialFile>(a.log);
    log = std::make_unique<sim::RunLog>(simulation->model(), 1, &logFile->stream());
  }
  loop.onStep = [&](const sim::StepRecord& r) {
    stopIfInterrupted();
    renderings.step(r);
    if (log) {
      log->record(r);
      logFile->check();
    }
  };
  const sim::RunSummary r = sim::runScenario(in.scenario, in.robot, in.options, *simulation, loop, in.replan);
  printRun(a, in, r, renderings.renderer != nullptr);
  finishOutputs(a, r, logFile.get(), renderings);
  return exitCode(r.verdict());
}

}  // namespace

Command addSimCommand(CLI::App& wpg) {
  auto a = std::make_shared<SimArguments>();
  CLI::App* app =
      addCommand(wpg, "sim", "Walk a scenario closed-loop in MuJoCo: the result, the metrics, a log, a video");
  addScenarioArguments(*app, a->scenario);
  addPlannerArguments(*app, a->planner);
  addRobotArguments(*app, a->robot);
  addReplanArgument(*app, a->replan);
  app->add_option("--log", a->log, "write every control step (1 kHz) as CSV")->type_name("FILE");
  app->add_option("--summary", a->summary, "write the run's metrics as CSV (a header and one row)")->type_name("FILE");
  app->add_option("--until", a->until, "stop at this plan time [s]")->type_name("S")->check(nonNegative("s"));
  app->add_option("--video", a->video, "render the run headless into an H.264 MP4 (needs ffmpeg)")
      ->type_name("FILE.mp4");
  app->add_option("--frames", a->frames, "render the run into DIR/frame_000000.png, ... (DIR new or empty)")
      ->type_name("DIR");
  addRenderArguments(*app, a->render);
  return {app, [a] { return simulate(*a); }, &a->scenario};
}

}  // namespace wpg::cli
