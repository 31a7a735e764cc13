#include "sim/mjcf_builder.h"

#include <cstring>
#include <memory>
#include <mutex>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "sim/mujoco_errors.h"

namespace aio {
namespace {

constexpr char kModelFile[] = "aio_world.xml";

}  // namespace

std::string BuildWorldMjcf(const proto::ExperimentSpec& spec,
                           int num_wall_slots, int num_obstacles) {
  const int npair = num_wall_slots + num_obstacles;
  std::string x = absl::StrFormat(
      "<mujoco model=\"aio_world\">\n"
      "  <compiler angle=\"radian\"/>\n"
      "  <option timestep=\"%.17g\" integrator=\"Euler\" gravity=\"0 0 0\" "
      "collision=\"predefined\"/>\n"
      "  <size nconmax=\"%d\" njmax=\"%d\"/>\n"
      "  <worldbody>\n",
      spec.timing().physics_dt_s(), npair + 8, 2 * npair + 16);
  for (int i = 0; i < num_wall_slots; ++i) {
    // A non-zero pos keeps geom_sameframe off, so geom_pos edits take effect.
    absl::StrAppendFormat(
        &x,
        "    <geom name=\"wall_slot_%d\" type=\"box\" group=\"0\" "
        "pos=\"%.17g %.17g 0\" size=\"0.01 0.01 %.17g\"/>\n",
        i, kParkedSlotM, kParkedSlotM, kWallHalfHeightM);
  }
  absl::StrAppendFormat(
      &x,
      "    <body name=\"robot\" pos=\"0 0 0\">\n"
      "      <joint name=\"slide_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
      "      <joint name=\"slide_y\" type=\"slide\" axis=\"0 1 0\"/>\n"
      "      <joint name=\"hinge_z\" type=\"hinge\" axis=\"0 0 1\"/>\n"
      "      <geom name=\"robot\" type=\"sphere\" group=\"2\" size=\"%.17g\" "
      "mass=\"%.17g\"/>\n"
      "    </body>\n",
      spec.robot().radius_m(), spec.robot().mass_kg());
  for (int k = 0; k < num_obstacles; ++k) {
    absl::StrAppendFormat(
        &x,
        "    <geom name=\"obstacle_%d\" type=\"sphere\" group=\"1\" "
        "pos=\"%.17g %.17g 0\" size=\"0.3\"/>\n",
        k, kParkedSlotM, -kParkedSlotM);
  }
  x += "  </worldbody>\n  <contact>\n";
  for (int i = 0; i < num_wall_slots; ++i) {
    absl::StrAppendFormat(
        &x, "    <pair geom1=\"robot\" geom2=\"wall_slot_%d\" condim=\"1\"/>\n",
        i);
  }
  for (int k = 0; spec.obstacles().push_robot() && k < num_obstacles; ++k) {
    absl::StrAppendFormat(
        &x, "    <pair geom1=\"robot\" geom2=\"obstacle_%d\" condim=\"1\"/>\n",
        k);
  }
  x += "  </contact>\n  <actuator>\n"
       "    <motor name=\"force_x\" joint=\"slide_x\" gear=\"1\"/>\n"
       "    <motor name=\"force_y\" joint=\"slide_y\" gear=\"1\"/>\n"
       "    <motor name=\"torque_z\" joint=\"hinge_z\" gear=\"1\"/>\n"
       "  </actuator>\n</mujoco>\n";
  return x;
}

absl::StatusOr<mjModel*> CompileMjcf(const std::string& xml) {
  // The 2.2.2 compiler swaps MuJoCo's global error handlers while it runs:
  // compile one model at a time and put ours back afterwards.
  static std::mutex compile_mutex;
  std::lock_guard<std::mutex> lock(compile_mutex);
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile,
                          static_cast<int>(xml.size())) != 0) {
    return absl::InternalError("MuJoCo VFS: cannot add the model file");
  }
  const int index = mj_findFileVFS(vfs.get(), kModelFile);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = {0};
  mjModel* volatile model = nullptr;  // survives a longjmp
  {
    MujocoGuard guard;
    if (AIO_MUJOCO_SETJMP(guard) == 0) {
      model = mj_loadXML(kModelFile, vfs.get(), error, sizeof(error));
    }
    ReinstallMujocoHandlers();
    if (guard.has_error()) {
      mj_deleteVFS(vfs.get());
      return guard.status();
    }
  }
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    return absl::InternalError(absl::StrCat("MuJoCo compiler: ", error));
  }
  return static_cast<mjModel*>(model);
}

}  // namespace aio
