#include "wpg/controllers/robot_model.h"

#include "wpg/planner/error.h"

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

RobotModel::RobotModel(const std::string& path) : path_(path), model_(nullptr, mj_deleteModel) {
  char error[1024] = "";
  model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model_) throw wpg::InputError(path + ": cannot load the controller's robot model: " + error);
}

}  // namespace wpg::controllers
