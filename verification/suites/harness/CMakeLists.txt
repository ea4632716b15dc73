# The verification harness (verification/harness): the order engine, the golden differ, and the
# campaign-level checks built on them — Table 5.1 and the goldens of every scene.
ep1d_add_gtest(ep1d_harness_tests
  SOURCES convergence_test.cpp families_test.cpp golden_diff_test.cpp plateau_test.cpp reference_test.cpp
          scene_card_test.cpp
  LABELS unit convergence)
# The Riemann check library and protocol: a test double per check, and bad external output.
ep1d_add_gtest(ep1d_riemann_check_tests
  SOURCES riemann_checks_test.cpp
  LABELS unit riemann harness)

# ---- Table 5.1 (paper section 5.1) --------------------------------------------------------------
# The refinement ladders run once each, as CTest fixtures; the assertions read their JSON.
# Primitive-variable WENO3 reproduces the paper's table (MODEL.md section 2 item 9); the scene's own
# characteristic-variable scheme runs too and is held to its measured orders.
set(EP1D_STUDIES_DIR ${CMAKE_BINARY_DIR}/studies)
file(MAKE_DIRECTORY ${EP1D_STUDIES_DIR})
# The ladders (cells and fine-mesh reference) are the accuracy card's `ladders`
# (verification/scenes/cards/accuracy.json): ep1d_accuracy_ladder(NAME LADDER ...) runs the card's
# ladder LADDER.
set(EP1D_ACCURACY_CARD ${EP1D_SCENES_DIR}/cards/accuracy.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EP1D_ACCURACY_CARD})
file(READ ${EP1D_ACCURACY_CARD} EP1D_ACCURACY_CARD_JSON)
function(ep1d_accuracy_ladder name ladder labels timeout)
  string(JSON count ERROR_VARIABLE missing LENGTH "${EP1D_ACCURACY_CARD_JSON}" ladders ${ladder} cells)
  if(missing)
    message(FATAL_ERROR "${EP1D_ACCURACY_CARD}: no ladder \"${ladder}\" with cells (ladders.${ladder}.cells): ${missing}")
  endif()
  string(JSON kind GET "${EP1D_ACCURACY_CARD_JSON}" ladders ${ladder} reference kind)
  if(NOT kind STREQUAL "fine-mesh")
    message(FATAL_ERROR "${EP1D_ACCURACY_CARD}: ladders.${ladder}.reference.kind is \"${kind}\"; the ladder fixtures need \"fine-mesh\"")
  endif()
  string(JSON reference_cells GET "${EP1D_ACCURACY_CARD_JSON}" ladders ${ladder} reference cells)
  set(cells "")
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON n GET "${EP1D_ACCURACY_CARD_JSON}" ladders ${ladder} cells ${i})
    list(APPEND cells ${n})
  endforeach()
  list(JOIN cells "," cells)
  ep1d_add_cli_test(convergence.accuracy.${name}
    COMMAND converge verification/scenes/accuracy.json --cells ${cells} --reference-cells ${reference_cells}
            ${ARGN} --out ${EP1D_STUDIES_DIR}/accuracy-${name}.json
    LABELS ${labels} TIMEOUT ${timeout})
  set_tests_properties(convergence.accuracy.${name} PROPERTIES FIXTURES_SETUP accuracy_${name})
endfunction()
ep1d_accuracy_ladder(primitive-2000 table "convergence" 300 --set scheme.variables=primitive --set scheme.weights=liu --set scheme.flattening=none)
ep1d_accuracy_ladder(characteristic-2000 table "convergence" 300 --set scheme.variables=characteristic --set scheme.weights=liu --set scheme.flattening=none)
ep1d_accuracy_ladder(primitive-8000 table-8000 "convergence;slow" 900 --set scheme.variables=primitive --set scheme.weights=liu --set scheme.flattening=none)
# The four-point weights (the variant that meets the shock scenes' order band) on the
# paper's characteristic variables.
ep1d_accuracy_ladder(characteristic-z4-2000 table "convergence" 300 --set scheme.variables=characteristic --set scheme.weights=z4 --set scheme.flattening=none)
# The scale-invariant weights (a candidate for the shock scenes), recorded against the table.
ep1d_accuracy_ladder(characteristic-liu-relative-2000 table "convergence;slow" 600 --set scheme.variables=characteristic --set scheme.weights=liu-relative --set scheme.flattening=none)
# Every named choice at its design order on the smooth scene (MHLLCEP, characteristic variables and
# the defaults unless named): the card's ladder "smooth", N = 50 ... 800 against N = 3200 (an integer
# ratio, 4 from the finest level: at third order the reference's own error is 1/64 of the finest
# level's). Slow tier (about 30 s each here, minutes under the sanitizers of the checked preset).
# These ladders and the Table 5.1 ones above run without the default's flattening at strong shocks:
# it also flattens this scene's wave at N = 50 (solver/MODEL.md 4.1), which would mix a first-order
# coarsest level into every choice's orders. smooth-default-3200 keeps it: the default's orders.
ep1d_accuracy_ladder(smooth-z4-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-liu-3200 smooth "convergence;slow" 600 --set scheme.weights=liu --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-js-3200 smooth "convergence;slow" 600 --set scheme.weights=js --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-characteristic-s-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.variables=characteristic-s --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-primitive-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.variables=primitive --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-primitive-eos-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.variables=primitive-eos --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-uniform-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.mesh=uniform --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-rate-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.stress_update=rate --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-default-3200 smooth "convergence;slow" 600)
ep1d_accuracy_ladder(smooth-z-squared-3200 smooth "convergence;slow" 600 --set scheme.weights=z-squared --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z-3200 smooth "convergence;slow" 600 --set scheme.weights=z --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-hllce-z4-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.riemann=hllce --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-plastic-aware-3200 smooth "convergence;slow" 600 --set scheme.weights=z4 --set scheme.wave_speeds=plastic-aware --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-first-order-3200 smooth "convergence;slow" 600 --set scheme.reconstruction=first-order --set scheme.time=euler)
# The exact solver at every node (riemann=exact, wave_speeds=exact-shock) makes a run some 16 times
# MHLLCEP's (callgrind, N = 50: the node sweep 66 times): the card's shorter ladder
# "smooth-exact-solver", N = 50 to 400 against N = 1600 (the same ratio 4; about a minute each).
ep1d_accuracy_ladder(smooth-z4-exact-1600 smooth-exact-solver "convergence;slow" 900 --set scheme.weights=z4 --set scheme.riemann=exact --set scheme.flattening=none)
ep1d_accuracy_ladder(smooth-z4-exact-shock-1600 smooth-exact-solver "convergence;slow" 900 --set scheme.weights=z4 --set scheme.wave_speeds=exact-shock --set scheme.flattening=none)
set(EP1D_SMOOTH_FIXTURES accuracy_smooth-z-3200 accuracy_smooth-hllce-z4-3200 accuracy_smooth-z4-plastic-aware-3200
    accuracy_smooth-first-order-3200 accuracy_smooth-z4-exact-1600 accuracy_smooth-z4-exact-shock-1600
    accuracy_smooth-z4-3200 accuracy_smooth-liu-3200 accuracy_smooth-js-3200
    accuracy_smooth-z4-characteristic-s-3200 accuracy_smooth-z4-primitive-3200
    accuracy_smooth-z4-primitive-eos-3200 accuracy_smooth-z4-uniform-3200
    accuracy_smooth-z4-rate-3200 accuracy_smooth-default-3200 accuracy_smooth-z-squared-3200)
list(JOIN EP1D_SMOOTH_FIXTURES ";" EP1D_SMOOTH_FIXTURES)

ep1d_add_gtest(ep1d_table51_tests
  SOURCES table51_test.cpp
  LABELS convergence)
target_compile_definitions(ep1d_table51_tests PRIVATE EP1D_STUDIES_DIR="${EP1D_STUDIES_DIR}")
# Every Table 5.1 test needs the N = 2000 ladders; the finer-reference test needs the N = 8000 ladder
# and is in the slow tier with it.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/table51_fixtures.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/table51_fixtures.cmake
  "if(DEFINED ep1d_table51_tests_TESTS)\n"
  "  set_tests_properties(\${ep1d_table51_tests_TESTS} PROPERTIES FIXTURES_REQUIRED \"accuracy_primitive-2000;accuracy_characteristic-2000;accuracy_characteristic-z4-2000\")\n"
  "  foreach(t IN LISTS ep1d_table51_tests_TESTS)\n"
  "    if(t MATCHES \"^SmoothOrders\\\\.\")\n"
  "      set_tests_properties(\${t} PROPERTIES FIXTURES_REQUIRED \"${EP1D_SMOOTH_FIXTURES}\" LABELS \"convergence;slow\")\n"
  "    endif()\n"
  "  endforeach()\n"
  "  set_tests_properties(Table51.ThirdOrderAgainstAFinerReference PROPERTIES\n"
  "    FIXTURES_REQUIRED \"accuracy_primitive-8000\" LABELS \"convergence;slow\")\n"
  "  set_tests_properties(Table51.CharacteristicLiuRelativeKeepsItsMeasuredOrders PROPERTIES\n"
  "    FIXTURES_REQUIRED \"accuracy_characteristic-liu-relative-2000\" LABELS \"convergence;slow\")\n"
  "endif()\n")

# ---- Scene families (verification/families, harness/families.hpp) ------------------------------
# The default scheme on every member to N = 3200 (slow), on the family's fast sample (fast tier), and
# on its deep tier's members past N = 3200 (slow):
# each exits 1 when a member misses a criterion that the family file does not record as a shortfall.
file(GLOB EP1D_FAMILY_FILES CONFIGURE_DEPENDS ${EP1D_FAMILIES_DIR}/*.json)
foreach(family_file ${EP1D_FAMILY_FILES})
  get_filename_component(family ${family_file} NAME_WE)
  ep1d_add_cli_test(families.${family}.fast
    COMMAND family check verification/families/${family}.json --tier fast --threads 2
    LABELS convergence TIMEOUT 900)
  ep1d_add_cli_test(families.${family}.full
    COMMAND family check verification/families/${family}.json --tier full --threads 2
            --out ${EP1D_STUDIES_DIR}/family-${family}.json
    LABELS convergence slow TIMEOUT 2400)
  # the optional deep tier: named members past the full tier's finest N (slow)
  file(READ ${family_file} family_json)
  string(JSON deep ERROR_VARIABLE no_deep GET "${family_json}" tiers deep)
  if(NOT no_deep)
    ep1d_add_cli_test(families.${family}.deep
      COMMAND family check verification/families/${family}.json --tier deep --threads 2
              --out ${EP1D_STUDIES_DIR}/family-${family}-deep.json
      LABELS convergence slow TIMEOUT 2400)
  endif()
endforeach()

# ---- Goldens of every scene (golden/README.md) ----------------------------------------------------
# Each scene's golden variants and their tier are its card's (verification/scenes/cards/SCENE.json,
# harness/scene_card.hpp): one test per scene and tier. Every scene has a card and every card a scene.
file(GLOB EP1D_SCENE_FILES CONFIGURE_DEPENDS ${EP1D_SCENES_DIR}/*.json)
file(GLOB EP1D_CARD_FILES CONFIGURE_DEPENDS ${EP1D_SCENES_DIR}/cards/*.json)
foreach(card_file ${EP1D_CARD_FILES})
  get_filename_component(scene ${card_file} NAME_WE)
  if(NOT EXISTS ${EP1D_SCENES_DIR}/${scene}.json)
    message(FATAL_ERROR "${card_file}: a scene card without its scene ${EP1D_SCENES_DIR}/${scene}.json")
  endif()
endforeach()
foreach(scene_file ${EP1D_SCENE_FILES})
  get_filename_component(scene ${scene_file} NAME_WE)
  set(card_file ${EP1D_SCENES_DIR}/cards/${scene}.json)
  if(NOT EXISTS ${card_file})
    message(FATAL_ERROR "${scene_file}: the scene has no card (${card_file}: its golden variants and promises)")
  endif()
  file(READ ${card_file} card_json)
  foreach(tier fast slow)
    string(JSON count ERROR_VARIABLE missing LENGTH "${card_json}" golden ${tier})
    if(missing OR count EQUAL 0)
      continue()
    endif()
    set(variants "")
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON v GET "${card_json}" golden ${tier} ${i})
      list(APPEND variants ${v})
    endforeach()
    list(JOIN variants "," variants)
    if(tier STREQUAL "fast")
      ep1d_add_cli_test(golden.${scene} COMMAND golden check --variants ${variants} ${scene} LABELS golden TIMEOUT 120)
    else()
      ep1d_add_cli_test(golden.${scene}.slow COMMAND golden check --variants ${variants} ${scene}
        LABELS golden slow TIMEOUT 900)
    endif()
  endforeach()
endforeach()
# The approve/check/list round trip and the differ's failure path, in a scratch golden folder.
# A golden folder with its tolerances but without the golden: a failed check (1), not bad input.
file(COPY ${EP1D_GOLDEN_DIR}/tolerances.json DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/golden-without-goldens)
ep1d_add_cli_test(golden.cli.missing-golden-fails
  COMMAND golden check --golden-dir ${CMAKE_CURRENT_BINARY_DIR}/golden-without-goldens piston/mhllcep
  LABELS golden cli EXIT_CODE 1)
ep1d_add_cli_test(golden.cli.approve-needs-reason
  COMMAND golden approve piston/mhllcep --golden-dir ${CMAKE_CURRENT_BINARY_DIR}/scratch-golden --reason " "
  LABELS golden cli EXIT_CODE 2)

# ---- The harness commands' contracts -------------------------------------------------------------
ep1d_add_cli_test(cli.converge.cells-must-increase
  COMMAND converge verification/scenes/piston.json --cells 200,100 LABELS cli EXIT_CODE 2)
ep1d_add_cli_test(cli.converge.one-reference-only
  COMMAND converge verification/scenes/piston.json --cells 50,100 --reference exact --reference-cells 400 LABELS cli EXIT_CODE 2)
ep1d_add_cli_test(cli.exact.refuses-a-non-riemann-scene
  COMMAND exact verification/scenes/wilkins.json LABELS cli EXIT_CODE 2)
ep1d_add_cli_test(cli.exact.piston
  COMMAND exact verification/scenes/piston.json --cells 50 LABELS cli PASS_REGEX "\"solver\":\"exact\"")
ep1d_add_cli_test(cli.compare.impact-plastic
  COMMAND compare verification/scenes/impact-plastic.json --cells 100 LABELS cli PASS_REGEX "\\| hllce \\|")
