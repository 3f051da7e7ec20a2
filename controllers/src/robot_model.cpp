#include "wpg/controllers/robot_model.h"

#include <dlfcn.h>

#include "wpg/error.h"

static_assert(mjVERSION_HEADER == WPG_MUJOCO_VERSION_NUMBER, "the MuJoCo headers are not the pinned version");

namespace wpg::controllers {
namespace {

const char* kindName(mjtObj type) {
  switch (type) {
    case mjOBJ_BODY:
      return "body";
    case mjOBJ_JOINT:
      return "joint";
    case mjOBJ_GEOM:
      return "geom";
    case mjOBJ_SITE:
      return "site";
    case mjOBJ_ACTUATOR:
      return "actuator";
    case mjOBJ_SENSOR:
      return "sensor";
    case mjOBJ_KEY:
      return "keyframe";
    case mjOBJ_CAMERA:
      return "camera";
    default:
      return "element";
  }
}

}  // namespace

int modelId(const mjModel& model, const std::string& modelName, mjtObj type, const std::string& name) {
  const int i = mj_name2id(&model, type, name.c_str());
  if (i < 0) throw wpg::InputError(modelName + ": the model has no " + kindName(type) + " '" + name + "'");
  return i;
}

std::string mujocoVersionName(int number) {
  return std::to_string(number / 1000000) + "." + std::to_string(number / 1000 % 1000) + "." +
         std::to_string(number % 1000);
}

int builtMujocoVersion() { return mjVERSION_HEADER; }

void requireLoadedMujoco() {
  if (mj_version() == mjVERSION_HEADER) return;
  Dl_info library{};
  const bool known = dladdr(reinterpret_cast<void*>(&mj_version), &library) != 0 && library.dli_fname;
  throw wpg::InternalError("wpg was built on MuJoCo " + mujocoVersionName(mjVERSION_HEADER) + " but loaded MuJoCo " +
                           mujocoVersionName(mj_version()) + " (" + (known ? library.dli_fname : "?") + ")");
}

RobotModel::RobotModel(const std::string& path) : path_(path), model_(nullptr, mj_deleteModel) {
  requireLoadedMujoco();
  char error[1024] = "";
  model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model_) throw wpg::InputError(path + ": cannot load the controller's robot model: " + error);
}

}  // namespace wpg::controllers
