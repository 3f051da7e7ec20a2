// Links every component of the installed package and runs MuJoCo's library installed with it;
// exits 0 when that library is the version the package was built on.
#include <mujoco/mujoco.h>
#include <wpg/error.h>
#include <wpg/sim/simulation.h>

#include <cstdio>

int main() {
  std::printf("wpg full consumer: MuJoCo %s (headers %d)\n", mj_versionString(), mjVERSION_HEADER);
  return mj_version() == mjVERSION_HEADER ? 0 : 1;
}
