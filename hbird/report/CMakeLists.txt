# report: report.html of a run or sweep directory, a self-contained page read
# from the directory's files (no MuJoCo: it only reads what was written).
add_library(hbird_report STATIC
  html_text.cc
  ratio_chart.cc
  replay_data.cc
  replay_section.cc
  report_directory.cc
  report_page.cc
  run_report.cc
  sweep_columns.cc
  sweep_report.cc
  sweep_table_file.cc
  ${HBIRD_GENERATED_DIR}/hbird/report/replay_assets.inc
)

# The 3D replay's JavaScript, carried by the binary: three.js from npm
# (scripts/setup.sh installs the pinned version into third_party/replay/
# node_modules, never committed) and hbird's replay_app.js. Without three.js
# the report says how to get the replay.
set(HBIRD_THREE_JS_DIR "${PROJECT_SOURCE_DIR}/third_party/replay/node_modules/three"
    CACHE PATH "three.js package (npm) inlined into report.html")
set(three_js "${HBIRD_THREE_JS_DIR}/build/three.module.min.js")
set(three_depends "")
if(EXISTS "${three_js}")
  set(three_depends "${three_js}")
else()
  message(WARNING "three.js not found at ${three_js}: report.html will have "
                  "no 3D replay (run scripts/setup.sh, then configure again)")
endif()
add_custom_command(
  OUTPUT ${HBIRD_GENERATED_DIR}/hbird/report/replay_assets.inc
  COMMAND ${CMAKE_COMMAND} -DOUT=${HBIRD_GENERATED_DIR}/hbird/report/replay_assets.inc
          -DTHREE=${three_js} -DLICENCE=${HBIRD_THREE_JS_DIR}/LICENSE
          -DAPP=${CMAKE_CURRENT_SOURCE_DIR}/replay_app.js
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_replay_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay_app.js
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_replay_assets.cmake ${three_depends}
  COMMENT "Embedding the replay's JavaScript")
set_source_files_properties(${HBIRD_GENERATED_DIR}/hbird/report/replay_assets.inc
                            PROPERTIES HEADER_FILE_ONLY TRUE)
target_link_libraries(hbird_report PUBLIC hbird_base nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp)
target_compile_options(hbird_report PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::report (hbirdConfig.cmake).
hbird_install_part(report HEADERS
  html_text.h
  paper_reference.h
  ratio_chart.h
  replay_data.h
  replay_section.h
  report_directory.h
  report_page.h
  run_report.h
  sweep_columns.h
  sweep_report.h
  sweep_table_file.h
)
