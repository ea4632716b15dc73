# The Lagrangian scheme and the paper's scenes.
ep1d_add_gtest(ep1d_scheme_tests
  SOURCES reconstruction_test.cpp faces_test.cpp boundaries_test.cpp stage_test.cpp lagrangian_test.cpp conservation_test.cpp symmetry_test.cpp
  LABELS scheme)
target_include_directories(ep1d_scheme_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src/scheme)  # faces_test, boundaries_test, stage_test: white-box
# Scene files, and the scheme against the exact solver: the N = 400 bounds, the free-surface
# release and the star states on both sides of every material interface (fast); the N = 100 ... 800
# convergence studies (slow).
ep1d_add_gtest(ep1d_scenes_tests
  SOURCES scene_json_test.cpp exact_comparison_test.cpp interface_test.cpp
  LABELS scheme scenes)
ep1d_add_gtest(ep1d_scenes_convergence_tests
  SOURCES convergence_test.cpp
  LABELS scheme scenes slow
  TIMEOUT 300)
# ep1d run, end to end.
ep1d_add_cli_test(cli_run_piston COMMAND run verification/scenes/piston.json --cells 40 --set t_end=1e-5
  LABELS scheme cli PASS_REGEX "\"ns_per_cell_step\"")
ep1d_add_cli_test(cli_run_bad_set COMMAND run verification/scenes/piston.json --set scheme.riemann=roe
  LABELS scheme cli EXIT_CODE 2)
# A piston at 10 km/s crushes copper past the EOS singularity: the run stops naming cell, step, t.
ep1d_add_cli_test(cli_run_blow_up COMMAND run verification/scenes/piston.json --cells 40 --set boundaries.left.u=1e4
  LABELS scheme cli PASS_REGEX "blow-up (in cell [0-9]+ .* at step [0-9]+, t = |at node [0-9]+ between cells [0-9]+ and [0-9]+ .* at step [0-9]+, t = )")
