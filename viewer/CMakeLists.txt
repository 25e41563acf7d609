# The viewer page's script: three.js and urdf-loader (npm, versions pinned by
# package-lock.json, installed by `npm ci`) and viewer/src bundled by esbuild into one file,
# with the page template, under share/varplan/viewer in the build tree and the prefix, where
# `varplan view` finds them from its executable.
find_program(NPM_EXECUTABLE npm)
if(NOT NPM_EXECUTABLE)
  message(STATUS "npm not found: the 3D viewer (varplan view) is not built")
  return()
endif()

set(viewer_work ${CMAKE_CURRENT_BINARY_DIR})
set(viewer_out ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/varplan/viewer)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)

add_custom_command(
  OUTPUT ${viewer_work}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${viewer_work}
  COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${viewer_work}
  COMMENT "npm ci: three.js, urdf-loader, esbuild, playwright-core")
add_custom_command(
  OUTPUT ${viewer_out}/viewer.js ${viewer_out}/page.html
  # Bundled from a copy beside node_modules, where esbuild resolves the packages.
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/src ${viewer_work}/src
  COMMAND ${viewer_work}/node_modules/.bin/esbuild ${viewer_work}/src/viewer.js --bundle
          --minify --format=iife --target=es2020 --log-level=warning --outfile=${viewer_out}/viewer.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/src/page.html ${viewer_out}/page.html
  DEPENDS ${viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/src/page.html ${viewer_work}/node_modules/.package-lock.json
  WORKING_DIRECTORY ${viewer_work}
  COMMENT "esbuild: the viewer's script")
add_custom_target(varplan_viewer ALL DEPENDS ${viewer_out}/viewer.js ${viewer_out}/page.html)
install(FILES ${viewer_out}/viewer.js ${viewer_out}/page.html DESTINATION ${CMAKE_INSTALL_DATADIR}/varplan/viewer)
set(VARPLAN_HAVE_VIEWER ON PARENT_SCOPE)
set(VARPLAN_VIEWER_NODE_MODULES ${viewer_work}/node_modules PARENT_SCOPE)

if(VARPLAN_BUILD_TESTS)
  # The page in headless Chromium, for a planar result and a Panda's (docs/viewer.md shows
  # the screenshots these write). Skipped (77) only where Chromium cannot start.
  set(screenshots ${PROJECT_BINARY_DIR}/viewer-screenshots)
  add_test(NAME Viewer.BrowserPlanar
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser_test.sh $<TARGET_FILE:varplan> ${viewer_work}/node_modules
                   ${screenshots}/planar problems/planar/six_link_five_obstacles.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME Viewer.BrowserPanda
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser_test.sh $<TARGET_FILE:varplan> ${viewer_work}/node_modules
                   ${screenshots}/panda --moveit problems/mbm/panda/table_pick_panda/scene0001.yaml
                   problems/mbm/panda/table_pick_panda/request0001.yaml robots/panda/panda.urdf robots/panda/panda.srdf
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Viewer.BrowserPlanar Viewer.BrowserPanda PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
