#pragma once
// The controller's own model of the robot: the nominal MJCF loaded into an mjModel it owns, for
// kinematics, Jacobians and masses. Never the simulation's model or data.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace wpg::controllers {

/// The id of the element `name` of kind `type` (body, joint, site, ...) in `model`; `modelName`
/// (its file) is named in the error. The one lookup of names in a model, with one policy: a missing
/// name is a wpg::InputError "<modelName>: the model has no <kind> '<name>'".
int modelId(const mjModel& model, const std::string& modelName, mjtObj type, const std::string& name);

/// "X.Y.Z" of a MuJoCo version number X * 10^6 + Y * 10^3 + Z (mjVERSION_HEADER, mj_version()).
std::string mujocoVersionName(int number);

/// The MuJoCo wpg was built on: the version pinned in tools/python-requirements.txt, which is the
/// headers' mjVERSION_HEADER (CMake checks that).
int builtMujocoVersion();

/// Checks that the MuJoCo library loaded into this process (mj_version()) is the one wpg was built
/// on; throws wpg::InternalError naming both versions and the loaded library's file otherwise.
void requireLoadedMujoco();

/// An mjModel loaded from an MJCF file, owned.
class RobotModel {
 public:
  /// Throws wpg::InputError naming the file for a missing or malformed model.
  explicit RobotModel(const std::string& path);
  const mjModel& get() const { return *model_; }
  const std::string& path() const { return path_; }
  /// modelId in this model.
  int id(mjtObj type, const std::string& name) const { return modelId(*model_, path_, type, name); }

 private:
  std::string path_;
  std::unique_ptr<mjModel, void (*)(mjModel*)> model_;
};

/// An mjData of a model, owned.
class ModelData {
 public:
  explicit ModelData(const mjModel& model) : data_(mj_makeData(&model), mj_deleteData) {}
  mjData& get() { return *data_; }
  const mjData& get() const { return *data_; }

 private:
  std::unique_ptr<mjData, void (*)(mjData*)> data_;
};

}  // namespace wpg::controllers
