# rig: the bridge to a real stand: the files hbird exchanges with it (rig
# logs, input files) and the state `hbird learn` keeps between trials.
add_library(hbird_rig STATIC
  law_replay.cc
  learning_state.cc
  rig_files.cc
  state_lock.cc
)
target_link_libraries(hbird_rig PUBLIC hbird_base hbird_laws Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(hbird_rig PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::rig (hbirdConfig.cmake).
hbird_install_part(rig HEADERS
  law_replay.h
  learning_state.h
  rig_files.h
  state_lock.h
)
