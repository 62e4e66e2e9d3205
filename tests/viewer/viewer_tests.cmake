# --- the 3D viewer (docs/viewer.md, issue 19): pages of `mrmha plan/scene/view --html` in headless Chromium ---
# Included from tests/CMakeLists.txt when the tool is built. browser_check.py runs the tool, opens the page in
# Chromium (one run: --dump-dom and --screenshot), and checks: no JavaScript error, the page's forward kinematics
# equal the tool's, the drawn footsteps and animation frames equal those of the plan's JSON (counted by the
# script itself), the screenshot not blank where WebGL draws. No Chromium: exit 77, the test is skipped with
# the reason. Each test takes a few seconds (viewer.industrial_goal1, the README's screenshot: about 10 s).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "mrmha: no python3, the viewer's browser tests are not registered")
  return()
endif()
set(_v ${CMAKE_CURRENT_BINARY_DIR}/viewer)
file(MAKE_DIRECTORY ${_v})
set(_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_check.py)
set(_tool $<TARGET_FILE:mrmha_cli>)
function(mrmha_viewer_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "cli" TIMEOUT ${timeout} SKIP_RETURN_CODE 77
                       WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()

# Walk, crawl under the lintel, walk (crawl poses and two labelled transitions; the crawl segment's motion, its
# transitions have none).
mrmha_viewer_test(viewer.plan_crawl 60 ${_check} --html ${_v}/crawl.html --plan ${_v}/crawl.json
  --expect crawl=13 --expect transitions=2 --expect solids=7 -- ${_tool} plan --scene scenes/crawl_only.yaml
  --goal east --start 1.5,2.5,0 --quiet --json ${_v}/crawl.json --html ${_v}/crawl.html)
set_tests_properties(viewer.plan_crawl PROPERTIES FIXTURES_SETUP viewer_crawl)
# `mrmha view` of that JSON: the same page data as `mrmha plan --html` made (the expanded states aside).
mrmha_viewer_test(viewer.view_same_as_plan 30 ${_check} --same-data ${_v}/crawl.html ${_v}/crawl_view.html
  -- ${_tool} view ${_v}/crawl.json --html ${_v}/crawl_view.html)
set_tests_properties(viewer.view_same_as_plan PROPERTIES FIXTURES_REQUIRED viewer_crawl)
# A scene whose name holds </script>, <!--, &, both quotes and a non-ASCII letter, with the robot at a pose
# (one frame): the page works and shows the name unchanged.
mrmha_viewer_test(viewer.scene_odd_name 30 ${_check} --html ${_v}/odd.html
  --title "mrmha: odd </script><!-- & \"quoted\" 'x' ü" --expect footsteps=0 --expect frames=1 --expect solids=23
  -- ${_tool} scene --scene tests/viewer/odd_name.yaml --pose scenes/atlas_start.pose --html ${_v}/odd.html)
# The plans of Atlas up the stairs and of the main job take a few seconds to plan and track in a Release build,
# many more under the sanitizers: Release (unsanitized) builds only. The three tests above run everywhere.
if(NOT MRMHA_SANITIZER)
  # A tracked plan of Atlas up the stairs (21 states, 1101 frames): every count of the page against its JSON.
  mrmha_viewer_test(viewer.plan_stairs 60 ${_check} --html ${_v}/stairs.html --plan ${_v}/stairs.json
    --expect solids=23 --expect expanded=27
    -- ${_tool} plan --scene scenes/stairs.yaml --goal upstairs --start 1.5,2.5,0 --quiet
       --json ${_v}/stairs.json --html ${_v}/stairs.html)
  # The main job's first plan (scripts/run.sh: industrial, goal1 from (10, 4), planning on 1 thread, tracking on
  # 2): up stairs_a, tracked in full body. Its screenshot is the README's (scripts/viewer_screenshot.sh copies
  # it to docs/images/viewer_industrial.png).
  mrmha_viewer_test(viewer.industrial_goal1 90 ${_check} --html ${_v}/industrial_goal1.html
    --plan ${_v}/industrial_goal1.json --expect transitions=0 --expect ladder=0 --frame 1300 --size 1200,800
    --screenshot ${_v}/industrial_goal1.png
    -- ${_tool} plan --scene scenes/industrial.yaml --goal goal1 --start 10,4,0 --threads 1 --track-threads 2 --quiet
       --json ${_v}/industrial_goal1.json --html ${_v}/industrial_goal1.html)
  set_tests_properties(viewer.industrial_goal1 viewer.plan_stairs PROPERTIES COST 20)  # start them first
endif()

# Refusals, exactly (tests/cli/expect.cmake).
mrmha_cli_expect(cli.view_no_plan EXIT 2 COMMAND view --html ${_v}/none.html
  STDERR "mrmha view: give the plan: mrmha view PLAN.json --html FILE" MISSING ${_v}/none.html)
mrmha_cli_expect(cli.view_no_html EXIT 2 COMMAND view ${CMAKE_SOURCE_DIR}/tests/viewer/odd_name.yaml
  STDERR "mrmha view: option --html is required")
mrmha_cli_expect(cli.plan_html_bipedal EXIT 2 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
  --goal upstairs --start 1.5,2.5,0 --representations bipedal --html ${_v}/bipedal.html
  STDERR "mrmha plan: option --html: needs --representations all (the 3D page draws its plan document)"
  MISSING ${_v}/bipedal.html)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/viewer/odd_name.yaml ${_v}/odd_copy.yaml COPYONLY)
mrmha_cli_expect(cli.scene_html_onto_input EXIT 1 COMMAND scene --scene ${_v}/odd_copy.yaml --html ${_v}/odd_copy.yaml
  STDERR "mrmha scene: option --html: ${_v}/odd_copy.yaml: is the input file of --scene; writing it would destroy the input")
# No three.js where it is looked for: the error names the file and the package, before any work.
add_test(NAME cli.html_no_three_js COMMAND ${CMAKE_COMMAND} -E env MRMHA_THREE_JS_DIR=${_v}/no_three
  ${CMAKE_COMMAND} -DEXIT=1 -DSTDERR_FILE=${_v}/no_three.stderr -DMISSING=${_v}/no_three.html
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake -- ${_tool} scene --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
  --html ${_v}/no_three.html)
file(WRITE ${_v}/no_three.stderr
     "mrmha scene: ${_v}/no_three/three.min.js not found: install libjs-three (scripts/setup.sh)")
set_tests_properties(cli.html_no_three_js PROPERTIES LABELS "cli")
# A plan document of the wrong shape where `mrmha track`'s reader does not look (a transition from state -1):
# refused, named by its JSON path, and no page written.
mrmha_cli_expect(cli.view_bad_transition EXIT 1 COMMAND view ${CMAKE_CURRENT_SOURCE_DIR}/viewer/bad_transition.json
  --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml
  --html ${_v}/bad_transition.html MISSING ${_v}/bad_transition.html
  STDERR "mrmha view: ${CMAKE_CURRENT_SOURCE_DIR}/viewer/bad_transition.json: runs[0].transitions[].from: expected the index of a state before the last")
# A plan of another scene (its scene_digest differs from the file's): refused, both digests named.
add_test(NAME cli.view_other_scene COMMAND ${_tool} view ${CMAKE_CURRENT_SOURCE_DIR}/viewer/other_scene.json
         --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml
         --html ${_v}/other_scene.html)
set_tests_properties(cli.view_other_scene PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION
  "mrmha view: [^\n]*/other_scene.json was planned on scene 'scenes/stairs.yaml' \\(digest 0000000000000000\\), not on [^\n]*/scenes/stairs.yaml \\(digest [0-9a-f]+\\)")
unset(_v)
unset(_check)
unset(_tool)
