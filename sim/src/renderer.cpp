#include "wpg/sim/renderer.h"

#include "wpg/controllers/control_laws.h"

#include "wpg/controllers/robot_model.h"
#include "wpg/sim/video.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace wpg::sim {
namespace {

constexpr int kMaxOverlayGeoms = 2500;  // scene capacity beyond the model's own geoms
constexpr int kMaxFrameSide = 8192;     // px; far below OSMesa's limit

}  // namespace

OverlayPlan overlayPlan(const planner::Scenario& scenario, const planner::RobotParameters& robot,
                        const planner::WalkingPattern& pattern, const std::string& collocation) {
  OverlayPlan plan;
  plan.scenario = scenario.name;
  plan.collocation = collocation;
  plan.foot = robot.foot;
  plan.footholds.push_back(scenario.startLeft);
  plan.footholds.push_back(scenario.startRight);
  for (const planner::Step& step : scenario.steps) plan.footholds.push_back(step.target);
  // Every 20 ms, leaving out points closer than 5 mm to the last one (the ZMP rests in single support).
  for (double t = 0.0; t <= pattern.endTime(); t += 0.02) {
    const Eigen::Vector3d p = pattern.sample(t).zmp;
    if (plan.zmpPath.empty() || (p - plan.zmpPath.back()).norm() > 0.005) plan.zmpPath.push_back(p);
  }
  return plan;
}

struct OffscreenRenderer::Gl {
  std::unique_ptr<GlContext> context;  // MuJoCo draws into its off-screen framebuffer in it
  mjModel* model = nullptr;            // copy with the off-screen buffer size asked for
  mjData* data = nullptr;              // the simulation's state, copied per frame
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context2d;
  bool sceneMade = false, contextMade = false;

  ~Gl() {
    if (contextMade) mjr_freeContext(&context2d);
    if (sceneMade) mjv_freeScene(&scene);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

OffscreenRenderer::OffscreenRenderer(const Simulation& simulation, const RenderSettings& settings, OverlayPlan plan)
    : settings_(settings), plan_(std::move(plan)), gl_(std::make_unique<Gl>()) {
  const mjModel& m = simulation.model();
  const int w = settings.width, h = settings.height;
  if (w < 16 || h < 16 || w > kMaxFrameSide || h > kMaxFrameSide) {
    std::ostringstream s;
    s << "frame size " << w << " x " << h << " px: each side must be in [16, " << kMaxFrameSide << "]";
    throw InputError(s.str());
  }
  // The off-screen buffer: the model's, or the one asked for, which must hold the frame.
  const bool raised = settings.offscreenWidth > 0 || settings.offscreenHeight > 0;
  const int bufferW = raised ? settings.offscreenWidth : m.vis.global.offwidth;
  const int bufferH = raised ? settings.offscreenHeight : m.vis.global.offheight;
  if (w > bufferW || h > bufferH) {
    std::ostringstream s;
    s << "frame size " << w << " x " << h << " px exceeds the off-screen buffer of " << bufferW << " x " << bufferH
      << " px";
    if (raised) {
      s << " asked for (--offscreen)";
    } else {
      s << " of the model (<visual><global offwidth offheight>); raise it from the command line with --offscreen " << w
        << "x" << h;
    }
    throw InputError(s.str());
  }
  if (bufferW > kMaxFrameSide || bufferH > kMaxFrameSide) {
    throw InputError("off-screen buffer sides must be at most " + std::to_string(kMaxFrameSide) + " px");
  }

  // A headless GL context of the backend asked for (or the default), current on this thread.
  Gl& gl = *gl_;
  glChoice_ = chooseGlBackend(settings.gl);
  gl.context = std::make_unique<GlContext>(glChoice_.backend, w, h);

  // MuJoCo's rendering state on a copy of the model with the buffer size and quality asked for.
  gl.model = mj_copyModel(nullptr, &m);
  if (!gl.model) throw InternalError("cannot copy the model for rendering");
  gl.model->vis.global.offwidth = bufferW;
  gl.model->vis.global.offheight = bufferH;
  const bool good = settings.quality == RenderQuality::kGood;
  gl.model->vis.quality.offsamples = good ? 4 : 0;
  gl.model->vis.quality.shadowsize = good ? 4096 : 0;
  gl.data = mj_makeData(gl.model);
  mjv_defaultScene(&gl.scene);
  mjv_makeScene(gl.model, &gl.scene, gl.model->ngeom + kMaxOverlayGeoms);
  gl.sceneMade = true;
  mjv_defaultOption(&gl.option);
  mjv_defaultCamera(&gl.camera);
  mjr_defaultContext(&gl.context2d);
  mjr_makeContext(gl.model, &gl.context2d, w >= 1000 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  gl.contextMade = true;
  if (gl.context2d.offWidth < w || gl.context2d.offHeight < h) {
    throw IoError("MuJoCo made an off-screen buffer of " + std::to_string(gl.context2d.offWidth) + " x " +
                  std::to_string(gl.context2d.offHeight) + " px, smaller than the frame");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &gl.context2d);
  gl.scene.flags[mjRND_SHADOW] = good ? 1 : 0;
  gl.scene.flags[mjRND_REFLECTION] = good ? 1 : 0;
  gl.scene.flags[mjRND_SKYBOX] = 1;

  // The feet's geoms, drawn translucent so that the ZMP and support overlays below them show.
  const char* footBodies[] = {"left_foot", "left_toe",        "right_foot",
                              "right_toe", "left_ankle_link", "right_ankle_link"};
  for (const char* name : footBodies) {
    const int body = controllers::modelId(m, simulation.modelPath(), mjOBJ_BODY, name);
    for (int g = 0; g < m.ngeom; ++g) {
      const int owner = m.geom_bodyid[g];  // the foot's body, or a sole's pad plate under it
      if (owner == body || (m.body_parentid[owner] == body && isPadPlate(m, owner))) footGeoms_.push_back(g);
    }
  }

  pelvis_ = controllers::modelId(m, simulation.modelPath(), mjOBJ_BODY, "pelvis");  // the tracking camera's target

  // The fixed cameras frame the footholds.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const planner::FootPose& f : plan_.footholds) {
    lo = lo.cwiseMin(f.position);
    hi = hi.cwiseMax(f.position);
  }
  if (plan_.footholds.empty()) lo = hi = Eigen::Vector3d::Zero();
  pathCenter_ = 0.5 * (lo + hi) + Eigen::Vector3d(0.0, 0.0, 0.8);
  pathExtent_ = std::max(1.5, (hi - lo).head<2>().norm() + 1.0);
  lineWidth_ = std::max(1.0, h / 360.0);  // 2 px at 720 lines
  upsideDown_.resize(static_cast<std::size_t>(w) * h * 3);
  pixels_.resize(upsideDown_.size());
  // The first frame of a fresh context differs from all later ones in a few floor pixels (GL
  // state set up lazily); one frame thrown away makes every frame a function of the state alone.
  render(simulation, nullptr, 0.0);
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::placeCamera(const Simulation& simulation) {
  mjvCamera& cam = gl_->camera;
  if (settings_.camera == CameraView::kTrack) {
    // Follows the pelvis from the side and a little ahead, at walking height.
    cam.type = mjCAMERA_FREE;
    const Eigen::Map<const Eigen::Vector3d> p(simulation.data().xpos + 3 * pelvis_);
    cam.lookat[0] = p.x();
    cam.lookat[1] = p.y();
    cam.lookat[2] = p.z() - 0.25;
    cam.distance = 3.5;
    cam.azimuth = 120.0;
    cam.elevation = -12.0;
    return;
  }
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = pathCenter_[i];
  if (settings_.camera == CameraView::kSide) {
    cam.azimuth = 90.0;
    cam.elevation = -8.0;
    cam.distance = 1.2 * pathExtent_ + 1.5;
  } else if (settings_.camera == CameraView::kFront) {
    cam.azimuth = 180.0;
    cam.elevation = -8.0;
    cam.distance = 0.6 * pathExtent_ + 2.5;
  } else {
    cam.azimuth = 135.0;
    cam.elevation = -30.0;
    cam.distance = 1.0 * pathExtent_ + 1.5;
  }
}

namespace {

/// Appends a geom to the scene if there is room; returns it (nullptr when full).
mjvGeom* addGeom(mjvScene& scene, int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9],
                 const float rgba[4]) {
  if (scene.ngeom >= scene.maxgeom) return nullptr;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjv_initGeom(g, type, size, pos, mat, rgba);
  g->category = mjCAT_DECOR;
  return g;
}

/// A straight line from a to b, `pixels` wide (GL lines: far cheaper in software than capsules).
void addSegment(mjvScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double pixels,
                const float rgba[4]) {
  const mjtNum zero[3] = {0, 0, 0};
  mjvGeom* g = addGeom(scene, mjGEOM_LINE, zero, zero, nullptr, rgba);
  const mjtNum from[3] = {a.x(), a.y(), a.z()}, to[3] = {b.x(), b.y(), b.z()};
  if (g) mjv_connector(g, mjGEOM_LINE, pixels, from, to);
}

void addSphere(mjvScene& scene, const Eigen::Vector3d& p, double radius, const float rgba[4]) {
  const mjtNum size[3] = {radius, radius, radius}, pos[3] = {p.x(), p.y(), p.z()};
  addGeom(scene, mjGEOM_SPHERE, size, pos, nullptr, rgba);
}

}  // namespace

void OffscreenRenderer::addOverlays(const Simulation& simulation, const planner::PatternSample* sample,
                                    const std::array<double, 2>* believed) {
  mjvScene& scene = gl_->scene;
  const Overlays& o = settings_.overlays;
  constexpr double kLift = 0.004;  // m above the surface, so the overlays are not hidden in it
  const float footholdColour[4] = {0.15f, 0.35f, 0.95f, 0.9f}, pathColour[4] = {1.0f, 0.55f, 0.0f, 1.0f};
  const float plannedColour[4] = {0.1f, 0.8f, 0.1f, 1.0f}, measuredColour[4] = {0.9f, 0.1f, 0.1f, 1.0f};
  const float comColour[4] = {0.1f, 0.3f, 1.0f, 1.0f}, supportColour[4] = {1.0f, 0.85f, 0.0f, 1.0f};

  const float groundColour[4] = {0.9f, 0.1f, 0.9f, 1.0f};
  // A sole's outline at a pose.
  auto sole = [&](const planner::FootPose& f, double width, const float colour[4]) {
    const double a = 0.5 * plan_.foot.length, b = 0.5 * plan_.foot.width;
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(f.yaw).toRotationMatrix();
    Eigen::Vector3d corner[4];
    const double sx[4] = {a, -a, -a, a}, sy[4] = {b, b, -b, -b};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d c = f.position.head<2>() + R * Eigen::Vector2d(sx[k], sy[k]);
      corner[k] = Eigen::Vector3d(c.x(), c.y(), f.position.z() + kLift);
    }
    for (int k = 0; k < 4; ++k) addSegment(scene, corner[k], corner[(k + 1) % 4], width, colour);
  };
  if (o.footholds) {
    for (const planner::FootPose& f : plan_.footholds) sole(f, lineWidth_, footholdColour);
  }
  if (o.zmpPath) {
    for (std::size_t k = 1; k < plan_.zmpPath.size(); ++k) {
      const Eigen::Vector3d lift(0.0, 0.0, kLift);
      addSegment(scene, plan_.zmpPath[k - 1] + lift, plan_.zmpPath[k] + lift, lineWidth_, pathColour);
    }
  }
  if (!sample) return;
  if (o.ground && believed) {  // where the controller has each standing foot stand
    const planner::FootSample* feet[2] = {&sample->left, &sample->right};
    for (int f = 0; f < 2; ++f) {
      if (!feet[f]->inContact) continue;
      planner::FootPose p{feet[f]->motion.position, controllers::yawOf(feet[f]->orientation)};
      p.position.z() = (*believed)[f];
      sole(p, 2.0 * lineWidth_, groundColour);
    }
  }
  const double ground = sample->zmp.z() + kLift;
  if (o.supportPolygon && sample->supportPolygon) {
    const planner::Polygon& poly = *sample->supportPolygon;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d& p = poly[k];
      const Eigen::Vector2d& q = poly[(k + 1) % poly.size()];
      addSegment(scene, {p.x(), p.y(), ground}, {q.x(), q.y(), ground}, 1.5 * lineWidth_, supportColour);
    }
  }
  if (o.plannedZmp) addSphere(scene, {sample->zmp.x(), sample->zmp.y(), ground}, 0.018, plannedColour);
  if (o.measuredZmp) {
    if (const auto z = simulation.measuredZmp(sample->zmp.z()))
      addSphere(scene, {z->x(), z->y(), ground}, 0.018, measuredColour);
  }
  if (o.comProjection) {
    const Eigen::Vector3d c = simulation.centerOfMass();
    addSphere(scene, {c.x(), c.y(), ground}, 0.022, comColour);
  }
}

const std::vector<unsigned char>& OffscreenRenderer::render(const Simulation& simulation,
                                                            const planner::PatternSample* sample, double planTime,
                                                            const std::array<double, 2>* ground) {
  Gl& gl = *gl_;
  gl.context->makeCurrent();
  // The simulation's state on the renderer's own data, with everything derived from it.
  const mjModel& m = simulation.model();
  const mjData& d = simulation.data();
  std::copy(d.qpos, d.qpos + m.nq, gl.data->qpos);
  std::copy(d.qvel, d.qvel + m.nv, gl.data->qvel);
  gl.data->time = d.time;
  mj_forward(gl.model, gl.data);

  placeCamera(simulation);
  mjv_updateScene(gl.model, gl.data, &gl.option, nullptr, &gl.camera, mjCAT_ALL, &gl.scene);
  const Overlays& o = settings_.overlays;
  if (o.plannedZmp || o.measuredZmp || o.comProjection || o.supportPolygon) {
    for (int i = 0; i < gl.scene.ngeom; ++i) {
      mjvGeom& g = gl.scene.geoms[i];
      if (g.objtype == mjOBJ_GEOM && std::find(footGeoms_.begin(), footGeoms_.end(), g.objid) != footGeoms_.end()) {
        g.rgba[3] = 0.35f;
      }
    }
  }
  addOverlays(simulation, sample, ground);
  const mjrRect viewport = {0, 0, settings_.width, settings_.height};
  mjr_render(viewport, &gl.scene, &gl.context2d);
  if (settings_.overlays.text) {
    char values[256];
    std::snprintf(values, sizeof values, "%s\n%s\n%.2f s", plan_.scenario.c_str(), plan_.collocation.c_str(), planTime);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "scenario\ncollocation\ntime", values, &gl.context2d);
  }
  mjr_readPixels(upsideDown_.data(), nullptr, viewport, &gl.context2d);
  // OpenGL's rows start at the bottom.
  const std::size_t row = static_cast<std::size_t>(settings_.width) * 3;
  for (int y = 0; y < settings_.height; ++y) {
    std::memcpy(pixels_.data() + row * y, upsideDown_.data() + row * (settings_.height - 1 - y), row);
  }
  return pixels_;
}

void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3) {
    throw InvalidArgumentError(path + ": pixel buffer does not match " + std::to_string(width) + " x " +
                               std::to_string(height) + " RGB");
  }
  const std::string temporary = path + kPartialSuffix;
  if (!stbi_write_png(temporary.c_str(), width, height, 3, rgb.data(), width * 3)) {
    std::remove(temporary.c_str());
    throw IoError(path + ": cannot write the PNG file (" + std::strerror(errno) + ")");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw IoError(path + ": cannot rename the finished PNG into place (" + error.message() + ")");
  }
}

}  // namespace wpg::sim
