find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(rmdf_tests tests_main.cpp
  # the tests of each layer in the folder of its name (tests/<layer>/), as the sources are
  exact/test_exact.cpp input/test_input.cpp numeric/test_construction.cpp numeric/test_motion.cpp
  platform/test_child_process.cpp verify/test_json.cpp verify/test_forgery.cpp verify/test_semantics.cpp
  verify/test_redteam.cpp verify/redteam.cpp verify/test_resources.cpp proofs/test_certify.cpp proofs/test_audit.cpp
  proofs/test_near_pole.cpp reports/test_reports.cpp campaign/test_fuzz.cpp cli/test_cli.cpp)
target_link_libraries(rmdf_tests PRIVATE rmdf::cli rmdf::campaign Catch2::Catch2)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
target_compile_definitions(rmdf_tests PRIVATE
  RMDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RMDF_BINARY="$<TARGET_FILE:rmdf>"
  RMDF_VERIFY_BINARY="$<TARGET_FILE:rmdf-verify>"
  RMDF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
if(RMDF_SANITIZE)
  target_compile_definitions(rmdf_tests PRIVATE RMDF_TEST_SANITIZED=1)
endif()
add_dependencies(rmdf_tests rmdf rmdf-verify)
# A ctest entry whose name matches no test case would pass silently (a ";" in a name splits it in
# two such entries): a run that matched nothing fails.
# The red team's mutation passes (minutes each) carry the label "slow": `ctest -LE slow` is the quick
# run while working; scripts/test.sh (and CI) runs everything.
catch_discover_tests(rmdf_tests TEST_SPEC "~[redteam]" PROPERTIES FAIL_REGULAR_EXPRESSION "No test cases matched")
catch_discover_tests(rmdf_tests TEST_SPEC "[redteam]" PROPERTIES FAIL_REGULAR_EXPRESSION "No test cases matched" LABELS slow)
add_test(NAME report_renders_in_headless_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render)
add_test(NAME report_figures_pass_the_layout_harness
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_reports.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/layout)
add_test(NAME gltf_export_validates
  COMMAND bash -c "$<TARGET_FILE:rmdf> export ${PROJECT_SOURCE_DIR}/examples/helix4_full.json --format gltf --fps 30 --duration 4 -o ${CMAKE_CURRENT_BINARY_DIR}/helix.gltf && node ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js ${PROJECT_SOURCE_DIR}/tools/gltf ${CMAKE_CURRENT_BINARY_DIR}/helix.gltf")
add_test(NAME certificates_validate_against_schema
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_schema.py $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR})
# The libFuzzer targets, replayed over their seed corpus (scripts/fuzz.sh runs them under libFuzzer);
# the corpus is made fresh from the examples, the test data and their certificates (fuzz/seed_corpus.sh).
if(NOT RMDF_BUILD_FUZZERS)
  foreach(t input certify verify audit track)
    set(corpus ${t})
    if(t STREQUAL "certify")
      set(corpus input)
    endif()
    add_test(NAME fuzz_${t}_replays_its_corpus
      COMMAND bash -c "bash ${PROJECT_SOURCE_DIR}/fuzz/seed_corpus.sh ${corpus} $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/corpus-${t} && $<TARGET_FILE:fuzz_${t}> ${CMAKE_CURRENT_BINARY_DIR}/corpus-${t}/*")
  endforeach()
endif()
# The library as others use it: the Python module, the installed package, Blender's files.
if(TARGET _rmdf)
  add_test(NAME python_module_pytest
    COMMAND ${RMDF_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${RMDF_PYTHON_BUILD_DIR};RMDF_BINARY=$<TARGET_FILE:rmdf>;RMDF_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME installed_package_serves_cmake_pkgconfig_and_python
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/install ${RMDF_PYTHON_EXECUTABLE})
  # (both read the build's Python module, and pip's build may relink it: one at a time, or the install copies a
  # half-written .so -- "file too short")
  set_tests_properties(installed_package_serves_cmake_pkgconfig_and_python PROPERTIES TIMEOUT 900 RESOURCE_LOCK rmdf_python_module)
  add_test(NAME pip_installs_the_module_into_a_fresh_venv
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/pip_venv.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip-venv
            ${RMDF_PYTHON_EXECUTABLE})
  set_tests_properties(pip_installs_the_module_into_a_fresh_venv PROPERTIES TIMEOUT 900 RESOURCE_LOCK rmdf_python_module)
  add_test(NAME blender_addon_flies_the_camera_through_its_keyed_poses
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_addon.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR}
            ${RMDF_PYTHON_BUILD_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender-addon)
  # docs/blender.md's scripting example, as printed there: three segments proved, the motion no longer than 1.1x
  # the keys' polyline, the scene saved
  add_test(NAME blender_scripting_example_of_the_docs_runs_as_printed
    COMMAND sh -c "out=\"$1\"; mkdir -p \"$out\" && cd \"$out\" && RMDF_PYTHONPATH=\"$3\" blender -b --factory-startup --python \"$2/blender/fly_example.py\" -- \"$2\" \"$out/motion.blend\" > log.txt 2>&1; test \"$(grep -c ' k 2 proved$' log.txt)\" = 3 && grep -q \"polyline 1.0\" log.txt && test -s motion.blend || { cat log.txt; exit 1; }"
            sh ${CMAKE_CURRENT_BINARY_DIR}/blender-script ${PROJECT_SOURCE_DIR} ${RMDF_PYTHON_BUILD_DIR})
  set_tests_properties(blender_scripting_example_of_the_docs_runs_as_printed PROPERTIES RESOURCE_LOCK rmdf_python_module)
endif()
add_test(NAME blender_imports_the_exported_camera_at_every_key_looking_at_the_target
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_import.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender-import)
add_test(NAME blender_written_tracks_are_measured_right
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_tracks.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender)
# Structure: no function in the library, the command or the campaign is longer than 150 lines, no
# class or struct longer than 300.
add_test(NAME no_function_over_150_lines_no_class_over_300
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --limit 150 --class-limit 300
          ${PROJECT_SOURCE_DIR}/platform ${PROJECT_SOURCE_DIR}/numeric ${PROJECT_SOURCE_DIR}/input ${PROJECT_SOURCE_DIR}/exact
          ${PROJECT_SOURCE_DIR}/exact_core ${PROJECT_SOURCE_DIR}/verify ${PROJECT_SOURCE_DIR}/proofs ${PROJECT_SOURCE_DIR}/io ${PROJECT_SOURCE_DIR}/reports
          ${PROJECT_SOURCE_DIR}/campaign ${PROJECT_SOURCE_DIR}/api ${PROJECT_SOURCE_DIR}/cli ${PROJECT_SOURCE_DIR}/fuzz
          ${PROJECT_SOURCE_DIR}/python)
# The folders are the layers: every include goes downward (platform < numeric < ... < cli).
add_test(NAME includes_go_down_the_layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR})
# An independent reference (mpmath, root search on (51)) agrees on campaign cases near both poles.
if(EXISTS /usr/bin/python3)
  set(RMDF_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python that has Debian's python3-mpmath")
else()
  set(RMDF_PYTHON python3 CACHE FILEPATH "the Python that has mpmath")
endif()
# Every command on bad input and failing outputs: the documented code, one line, nothing left behind.
add_test(NAME every_command_refuses_bad_input_and_failing_writes_with_one_line
  COMMAND ${RMDF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad-input)
add_test(NAME independent_reference_agrees_near_the_poles
  COMMAND ${RMDF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference_check.py $<TARGET_FILE:rmdf> 12)
# rmdf-verify links its trusted base alone, and the README states that base as the build made it.
# (the trusted base is that of the ordinary build: a sanitized rmdf-verify also loads libasan and libubsan)
if(NOT RMDF_SANITIZE)
  add_test(NAME rmdf_verify_links_only_its_trusted_base COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_links.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()
# Campaigns on clusters: signals and resume, a private Slurm job array, GNU parallel.
add_test(NAME fuzz_stops_on_signals_and_resumes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/fuzz_signals.sh $<TARGET_FILE:rmdf> ${CMAKE_CURRENT_BINARY_DIR}/cluster-signals)
add_test(NAME fuzz_campaign_as_a_slurm_job_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster-slurm)
add_test(NAME fuzz_campaign_with_gnu_parallel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/parallel_hosts.sh $<TARGET_FILE:rmdf> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster-parallel)
set_tests_properties(fuzz_stops_on_signals_and_resumes fuzz_campaign_as_a_slurm_job_array fuzz_campaign_with_gnu_parallel
  PROPERTIES LABELS "cluster;slow" TIMEOUT 900)
set_tests_properties(fuzz_campaign_as_a_slurm_job_array PROPERTIES SKIP_RETURN_CODE 77)

# the other tests of more than a few seconds (Blender, Chromium's layout harness, an installed prefix, mpmath)
foreach(t blender_addon_flies_the_camera_through_its_keyed_poses blender_written_tracks_are_measured_right
        blender_imports_the_exported_camera_at_every_key_looking_at_the_target report_figures_pass_the_layout_harness
        installed_package_serves_cmake_pkgconfig_and_python pip_installs_the_module_into_a_fresh_venv independent_reference_agrees_near_the_poles)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES LABELS slow)
  endif()
endforeach()

# The documentation is true: what README.md and docs/*.md name exists (paths, targets, headers,
# subcommands, links), and the README's C++ program (against an installed prefix, CMake and pkg-config) and
# every Python snippet run. The documentation describes the full build (the Python module, the benchmarks),
# so it is checked in a build that has them: not in build-asan/ or build-fuzz/, which leave them out.
if(TARGET _rmdf AND RMDF_BUILD_BENCHMARKS AND NOT RMDF_SANITIZE)
  add_test(NAME docs_name_only_what_exists
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/docs-static $<TARGET_FILE:rmdf> --static)
  set_tests_properties(docs_name_only_what_exists PROPERTIES LABELS docs)
  add_test(NAME docs_snippets_build_and_run
    COMMAND ${RMDF_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/docs $<TARGET_FILE:rmdf>)
  set_tests_properties(docs_snippets_build_and_run PROPERTIES LABELS "docs;slow" TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${RMDF_PYTHON_BUILD_DIR};RMDF_DOCS_PYTHON=${RMDF_PYTHON_EXECUTABLE}")
endif()

# The tree follows .clang-format (bench/peer/ is the vendored prototype, kept as it came).
find_program(RMDF_CLANG_FORMAT clang-format)
if(RMDF_CLANG_FORMAT)
  file(GLOB_RECURSE RMDF_FORMATTED_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/platform/*.[ch]pp ${PROJECT_SOURCE_DIR}/numeric/*.[ch]pp ${PROJECT_SOURCE_DIR}/input/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/exact/*.[ch]pp ${PROJECT_SOURCE_DIR}/exact_core/*.[ch]pp ${PROJECT_SOURCE_DIR}/verify/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/proofs/*.[ch]pp ${PROJECT_SOURCE_DIR}/io/*.[ch]pp ${PROJECT_SOURCE_DIR}/reports/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/campaign/*.[ch]pp ${PROJECT_SOURCE_DIR}/api/*.[ch]pp ${PROJECT_SOURCE_DIR}/cli/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/python/*.[ch]pp ${PROJECT_SOURCE_DIR}/fuzz/*.[ch]pp ${PROJECT_SOURCE_DIR}/tests/*.[ch]pp
    ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME the_tree_follows_clang_format COMMAND ${RMDF_CLANG_FORMAT} --dry-run --Werror ${RMDF_FORMATTED_SOURCES})
endif()
