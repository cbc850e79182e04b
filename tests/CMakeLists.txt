find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per area: tests/test_<area>_*.cpp -> hbm_<area>_tests.
function(hbm_test_area area lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_${area}_*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(hbm_${area}_tests ${srcs})
  target_link_libraries(hbm_${area}_tests PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(hbm_${area}_tests PRIVATE HBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HBM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # One OpenMP thread per test process: ctest runs tests side by side on the
  # two cores; tests that compare thread counts set them explicitly.
  gtest_discover_tests(hbm_${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit" ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

hbm_test_area(deck hbm_decks)
hbm_test_area(functions hbm_functions)  # the function language (functions/)
hbm_test_area(material hbm_materials)
hbm_test_area(post hbm_post)
hbm_test_area(solver hbm_solver)    # solver, elements, verification against closed forms
hbm_test_area(cli hbm_solver)       # end-to-end runs of the hbm executable
hbm_test_area(models hbm_solver)    # the bundled occupant models (hbm_meshes/)
if(TARGET hbm_models_tests)
  target_link_libraries(hbm_models_tests PRIVATE nlohmann_json::nlohmann_json)
endif()

# Validation runs (minutes, not in the default suite `ctest -LE long`): gtest tests named
# <Suite>Validation.DISABLED_*, run by `ctest -L validation`.
if(TARGET hbm_solver_tests)
  add_test(NAME validation.solver COMMAND hbm_solver_tests --gtest_also_run_disabled_tests "--gtest_filter=*Validation.DISABLED_*")
  set_tests_properties(validation.solver PROPERTIES LABELS "validation;long" ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 1800)
endif()
if(TARGET hbm_cli_tests)
  add_dependencies(hbm_cli_tests hbm)
  target_compile_definitions(hbm_cli_tests PRIVATE HBM_EXE="$<TARGET_FILE:hbm>")
endif()

# Script-driven tests (h5py, ParaView, SIGKILL) are registered in tests/scripts/scripts.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/scripts/scripts.cmake OPTIONAL)

# The PNG plot tests decode PNGs with cairo (the library that writes them is librsvg, post/png_plot.cpp).
foreach(t hbm_post_tests hbm_cli_tests)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE PkgConfig::RSVG)
  endif()
endforeach()

# The shipped models are the generator's output: regenerate each into the build tree and compare
# byte for byte (hbm_meshes/README.md).
if(EXISTS /usr/bin/python3)
  add_test(NAME models_regenerate
    COMMAND bash -c "set -e; for m in child6 adult50m adult50f; do out=\"$1/$m\"; rm -rf \"$out\"; /usr/bin/python3 \"$0/generator/occupant.py\" \"$0/$m/inputs.json\" -o \"$out\" > /dev/null; for f in \"$0/$m\"/*; do b=$(basename \"$f\"); [ \"$b\" = inputs.json ] || cmp \"$f\" \"$out/$b\"; done; done"
            ${CMAKE_SOURCE_DIR}/hbm_meshes ${CMAKE_BINARY_DIR}/test_models_regenerate)
  set_tests_properties(models_regenerate PROPERTIES LABELS "unit" TIMEOUT 300)
endif()

# The thighs' roots close the hip crease on their medial half (a slot there let a lap belt through,
# docs/models.md "The thighs' roots"), checked on the shipped meshes.
if(EXISTS /usr/bin/python3)
  add_test(NAME models_hip_crease
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/hip_crease_check.py
            ${CMAKE_SOURCE_DIR}/hbm_meshes/child6/child6.k ${CMAKE_SOURCE_DIR}/hbm_meshes/adult50m/adult50m.k
            ${CMAKE_SOURCE_DIR}/hbm_meshes/adult50f/adult50f.k)
  set_tests_properties(models_hip_crease PROPERTIES LABELS "unit" TIMEOUT 120)
endif()

# Issue 10's gravity check of the child (3 s passive and 3 s active on the reclined rigid seat, side by
# side on one thread each; about 55 min on two cores): the passive child slumps, the active one holds
# its head within 10 mm of where it was at the end of its controllers' hold phase (300 ms), from then to
# 3 s (long, not in CI).
if(EXISTS /usr/bin/python3)
  add_test(NAME models_gravity_child
    COMMAND bash -c "set -e; pids=; for v in passive active; do rm -rf \"$1/$v\"; \"$0\" solve \"$2/gravity_$v.k\" --out \"$1/$v\" -q -t 1 & pids=\"$pids $!\"; done; for p in $pids; do wait $p; done; /usr/bin/python3 \"$3\" \"$1/passive\" \"$1/active\" --settle 300"
            $<TARGET_FILE:hbm> ${CMAKE_BINARY_DIR}/test_models_gravity ${CMAKE_SOURCE_DIR}/hbm_meshes/child6
            ${CMAKE_CURRENT_SOURCE_DIR}/scripts/gravity_settle_check.py)
  set_tests_properties(models_gravity_child PROPERTIES LABELS "validation;long" TIMEOUT 7200)
endif()

# Issue 11's load cases (examples/loadcases/, cases.json): the decks are the generator's output
# (regenerated and compared byte for byte); every deck passes `hbm check` with no initial penetration;
# the first 50 ms run in the default tests once per group of decks that are the same deck over that
# time (cases.json "short_run"; loadcases_short_groups checks that claim bitwise over 3 ms); the whole
# runs and their table are the long-labelled loadcases_child (examples/loadcases/run_cases.sh, hours).
if(EXISTS /usr/bin/python3)
  set(_lc ${CMAKE_SOURCE_DIR}/examples/loadcases)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_lc}/cases.json)
  add_test(NAME loadcases_regenerate
    COMMAND bash -c "set -e; rm -rf \"$1\"; /usr/bin/python3 \"$0/generator/make_loadcases.py\" -o \"$1\" > /dev/null; for f in \"$0\"/*.k \"$0\"/cases.json; do cmp \"$f\" \"$1/$(basename \"$f\")\"; done; for f in \"$1\"/*; do [ -e \"$0/$(basename \"$f\")\" ]; done"
            ${_lc} ${CMAKE_BINARY_DIR}/test_loadcases_regenerate)
  set_tests_properties(loadcases_regenerate PROPERTIES LABELS "unit;loadcases" TIMEOUT 300)
  file(READ ${_lc}/cases.json _lc_json)
  string(JSON _lc_cases GET "${_lc_json}" cases)
  string(JSON _lc_n LENGTH "${_lc_cases}")
  math(EXPR _lc_last "${_lc_n} - 1")
  foreach(i RANGE ${_lc_last})
    string(JSON case MEMBER "${_lc_cases}" ${i})
    string(JSON deck GET "${_lc_cases}" ${case} deck)
    string(JSON short GET "${_lc_cases}" ${case} short_run)
    add_test(NAME loadcase_check_${case}
      COMMAND bash -c "out=$(\"$0\" check \"$1\" 2>&1) || { echo \"$out\"; exit 1; }; if echo \"$out\" | grep -q 'initial penetration'; then echo \"$out\" | grep 'initial penetration'; exit 1; fi"
              $<TARGET_FILE:hbm> ${_lc}/${deck})
    set_tests_properties(loadcase_check_${case} PROPERTIES LABELS "unit;loadcases" TIMEOUT 120)
    if(short STREQUAL case)
      add_test(NAME loadcase_short_${case}
        COMMAND bash -c "set -e; rm -rf \"$1\"; \"$0\" solve \"$2\" --out \"$1\" --end-time 50 -q -t 1; /usr/bin/python3 \"$3\" \"$1\" --end 50"
                $<TARGET_FILE:hbm> ${CMAKE_BINARY_DIR}/test_loadcases_short/${case} ${_lc}/${deck}
                ${CMAKE_CURRENT_SOURCE_DIR}/scripts/loadcase_short_check.py)
      set_tests_properties(loadcase_short_${case} PROPERTIES LABELS "validation;loadcases" TIMEOUT 900)
    endif()
  endforeach()
  add_test(NAME loadcases_short_groups
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/loadcase_groups_check.py $<TARGET_FILE:hbm>
            ${_lc}/cases.json ${CMAKE_BINARY_DIR}/test_loadcases_groups)
  set_tests_properties(loadcases_short_groups PROPERTIES LABELS "validation;loadcases" TIMEOUT 600)
  add_test(NAME loadcases_child
    COMMAND bash -c "HBM=\"$0\" \"$1/run_cases.sh\" child_ --out \"$2\""
            $<TARGET_FILE:hbm> ${_lc} ${CMAKE_BINARY_DIR}/loadcases)
  set_tests_properties(loadcases_child PROPERTIES LABELS "validation;long" TIMEOUT 36000)
endif()
