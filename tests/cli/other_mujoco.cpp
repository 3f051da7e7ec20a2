// A stand-in for another MuJoCo release: its mj_version() says 3.17.0. Preloaded into wpg
// (LD_PRELOAD) it takes the place of the real library's mj_version, as a different libmujoco on
// the library path would (tests/cli/mujoco_version_test.sh).
extern "C" int mj_version() { return 3017000; }
