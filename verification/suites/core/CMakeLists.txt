ep1d_add_gtest(ep1d_core_tests
  SOURCES eos_test.cpp strength_test.cpp material_test.cpp suggest_test.cpp
  LABELS unit)
